#!/usr/bin/env bash
# cli.signal_removes_temporaries: bvhsim BVHSIM OUT_DIR. Starts a traced run
# long enough to be caught mid-simulation, sends SIGTERM (then, in later runs,
# SIGINT and SIGHUP, a closed terminal) once its temporary trace files exist, and checks that the run
# died of that signal and left no temporary file behind.
set -u
set -m  # job control: a background job must not start with SIGINT ignored
bvhsim=$1
dir=$2
for sig in TERM INT HUP; do
    rm -rf "$dir"
    mkdir -p "$dir"
    # The detailed level of the cloth with a large traversal takes seconds.
    "$bvhsim" cloth --fidelity detailed --camera-rays 128 --trace "$dir/trace" --json "$dir/out.json" \
        >"$dir/stdout" 2>"$dir/stderr" &
    pid=$!
    for _ in $(seq 1 300); do
        compgen -G "$dir/trace/*.tmp*" >/dev/null && break
        sleep 0.05
    done
    if ! compgen -G "$dir/trace/*.tmp*" >/dev/null; then
        echo "no temporary trace file appeared"; kill "$pid" 2>/dev/null; exit 1
    fi
    kill -s "$sig" "$pid"
    wait "$pid"
    rc=$?
    expected=$((128 + $(kill -l "$sig")))
    if [ "$rc" -ne "$expected" ]; then
        echo "SIG$sig: expected exit $expected (killed by the signal), got $rc"; cat "$dir/stderr"; exit 1
    fi
    left=$(find "$dir" -name '*.tmp*')
    if [ -n "$left" ]; then
        echo "SIG$sig left temporaries behind:"; echo "$left"; exit 1
    fi
    if [ -e "$dir/out.json" ] || [ -e "$dir/trace/activity.json" ]; then
        echo "SIG$sig: a killed run wrote an output"; exit 1
    fi
    echo "SIG$sig: exit $rc, no temporary left"
done
rm -rf "$dir"
