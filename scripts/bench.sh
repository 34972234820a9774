#!/usr/bin/env bash
# Builds and runs the benchmarks on ../shared/scenes (or the folder given).
# It first brings build/ up to date (scripts/build.sh: the Debian packages, a
# Release configure and build) and says so on stderr: whether it rebuilt
# anything, with the build's output in build/bench_build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build
log=build/bench_build.log
echo "bench.sh: bringing build/ up to date first (scripts/build.sh; output in $log) ..." >&2
if ! bash scripts/build.sh > "$log" 2>&1; then
  echo "bench.sh: the build failed; the end of $log:" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
rebuilt=$(grep -cE '^\[ *[0-9]+%\] (Building|Linking)' "$log" || true)
if [ "$rebuilt" -gt 0 ]; then
  echo "bench.sh: rebuilt $rebuilt target file(s) before benchmarking (see $log)" >&2
else
  echo "bench.sh: build/ was up to date, nothing rebuilt" >&2
fi
scenes="${1:-$(pwd)/../shared/scenes}"
echo "## Reference and sweep builders"
./build/tests/bench/bench_builders "$scenes" 3
echo
echo "## Subtree-builder simulation speed"
./build/tests/bench/bench_subtree "$scenes" 3
echo
echo "## Simulator speed against Embree (the Dragon)"
/usr/bin/python3 scripts/bench_speed.py "$scenes/stanford_dragon_871k.glb"
