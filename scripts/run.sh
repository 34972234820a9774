#!/usr/bin/env bash
# Installs, builds and runs bvhsim; extra arguments go to bvhsim
# (no arguments: the embedded default scene).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/platform/bvhsim "$@"
