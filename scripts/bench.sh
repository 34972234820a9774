#!/usr/bin/env bash
# Builds and runs the benchmarks on ../shared/scenes (or the folder given).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
scenes="${1:-$(pwd)/../shared/scenes}"
echo "## Reference and sweep builders"
./build/tests/bench/bench_builders "$scenes" 3
echo
echo "## Subtree-builder simulation speed"
./build/tests/bench/bench_subtree "$scenes" 3
echo
echo "## Simulator speed against Embree (the Dragon)"
python3 scripts/bench_speed.py "$scenes/stanford_dragon_871k.glb"
