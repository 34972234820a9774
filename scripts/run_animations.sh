#!/bin/bash
# Every frame of the first animation of every shared animated scene (and the
# built-in cloth) at 30 fps on the platform, transaction level: each frame's
# tree checked against the reference builder's, each frame's traversal against
# brute force (bvhsim exits 3 otherwise). Prints each run's per-frame summary
# and its wall time; the JSON of each run goes to OUT (default build/animations).
# Usage: scripts/run_animations.sh [SCENES_DIR] [OUT]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
scenes=${1:-$here/../shared/scenes}/animated
out=${2:-$here/build/animations}
bvhsim=$here/build/platform/bvhsim
[ -x "$bvhsim" ] || { echo "run_animations.sh: $bvhsim not built (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
run() {
    local name=$1; shift
    local t0=$SECONDS
    "$bvhsim" "$@" --animation 0 --all-frames --fps 30 --fidelity transaction --no-sweep --json "$out/$name.json" \
        | grep -E "^bvhsim:|triangles|frames|per frame|rebuild vs refit|nodes per ray"
    echo "  wall time           $((SECONDS - t0)) s"
}
run cloth cloth
for f in Horse_morph RobotExpressive_skin_morph Soldier_skinned Xbot_skinned BrainStem_skinned; do
    run "$f" "$scenes/$f.glb"
done
