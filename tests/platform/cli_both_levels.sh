#!/usr/bin/env bash
# cli.both_levels_*: bvhsim BVHSIM OUT_DIR MODE.
# MODE same: `--fidelity both` (its two levels in two processes) reports what
#   the two levels report when run one at a time: the same cycles and every
#   other figure of each level (host seconds apart), the same summary lines,
#   the same tree file.
# MODE killed: the detailed level's process killed mid-run gives a named error,
#   a non-zero exit and no output file.
set -u
bvhsim=$1
dir=$2
mode=$3
rm -rf "$dir"
mkdir -p "$dir"
if [ "$mode" = same ]; then
    for f in both transaction detailed; do
        # The summary alone (stdout): a sanitizer's notes on stderr come once per process, so twice with "both".
        "$bvhsim" default --fidelity "$f" --no-sweep --json "$dir/$f.json" --tree-out "$dir/$f.tree.json" \
            >"$dir/$f.txt" 2>"$dir/$f.err" || { echo "--fidelity $f failed:"; cat "$dir/$f.txt" "$dir/$f.err"; exit 1; }
    done
    cmp "$dir/both.tree.json" "$dir/transaction.tree.json" || { echo "the trees differ"; exit 1; }
    python3 - "$dir" <<'PY' || exit 1
import json, sys
d = sys.argv[1]
both, tx, det = (json.load(open(f"{d}/{f}.json")) for f in ("both", "transaction", "detailed"))
def strip(level):
    level = dict(level)
    level["dram"] = {k: v for k, v in level["dram"].items() if k != "platform_initiators"}  # the first level's only
    for k in ("host_seconds", "error_percent_vs_detailed"):
        level.pop(k, None)
    # each frame's error against the detailed level is there only when both ran
    level["frames"] = [{k: v for k, v in f.items() if not k.startswith(("detailed_", "error_"))} for f in level.get("frames", [])]
    return level
hb = both["hardware"]
assert len(hb) == 2 and hb[0]["fidelity"] == "transaction" and hb[1]["fidelity"] == "detailed", [h["fidelity"] for h in hb]
assert strip(hb[0]) == strip(tx["hardware"][0]), "the transaction level differs"
assert strip(hb[1]) == strip(det["hardware"][0]), "the detailed level differs"
assert hb[0]["cycles"] == tx["hardware"][0]["cycles"] and hb[1]["cycles"] == det["hardware"][0]["cycles"]
err = 100.0 * (hb[0]["cycles"] - hb[1]["cycles"]) / hb[1]["cycles"]
assert abs(hb[0]["error_percent_vs_detailed"] - err) < 1e-9, (hb[0]["error_percent_vs_detailed"], err)
for j in (both, tx):
    j["traversal"].pop("host_seconds")
for k in ("tree", "traversal", "host"):
    assert both.get(k) == tx.get(k), k
print("both levels:", hb[0]["cycles"], hb[1]["cycles"], "cycles, as run one at a time")
PY
    # The summary without its host-time figures is the transaction run's plus the detailed line.
    strip_host() { sed -E 's/host [0-9.e+-]+ s/host T s/; s/\(sweep [0-9.e+-]+ ms\)//; s/host build time .*//' "$1"; }
    diff <(strip_host "$dir/both.txt" | grep -v '^ *detailed ' | sed -E 's/, error [-+0-9.]+ % vs detailed//') \
         <(strip_host "$dir/transaction.txt") || { echo "the summaries differ"; exit 1; }
    grep -Eq "^ +detailed +$(python3 -c "import json;print(json.load(open('$dir/detailed.json'))['hardware'][0]['cycles'])") cycles" "$dir/both.txt" \
        || { echo "no detailed line with the detailed run's cycles"; cat "$dir/both.txt"; exit 1; }
    echo "summary and JSON as the two runs one at a time"
elif [ "$mode" = killed ]; then
    # The cloth's detailed level takes seconds: long enough to find its process.
    "$bvhsim" cloth --no-sweep --no-traversal --json "$dir/out.json" --tree-out "$dir/tree.json" \
        >"$dir/stdout" 2>"$dir/stderr" &
    pid=$!
    child=
    for _ in $(seq 1 400); do
        child=$(cat "/proc/$pid/task/$pid/children" 2>/dev/null | awk '{print $1}')
        [ -n "$child" ] && break
        sleep 0.025
    done
    [ -n "$child" ] || { echo "no child process appeared"; kill "$pid" 2>/dev/null; exit 1; }
    kill -s KILL "$child"
    wait "$pid"
    rc=$?
    [ "$rc" -eq 3 ] || { echo "expected exit 3, got $rc"; cat "$dir/stderr"; exit 1; }
    grep -q "bvhsim: error: the detailed level was killed by signal 9 (Killed)" "$dir/stderr" \
        || { echo "no named error:"; cat "$dir/stderr"; exit 1; }
    [ ! -s "$dir/stdout" ] || { echo "a failed run printed a summary:"; cat "$dir/stdout"; exit 1; }
    left=$(find "$dir" -name 'out.json*' -o -name 'tree.json*')
    [ -z "$left" ] || { echo "a failed run left outputs: $left"; exit 1; }
    echo "killed child: exit $rc, $(cat "$dir/stderr")"
fi
rm -rf "$dir"
