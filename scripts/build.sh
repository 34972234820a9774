#!/usr/bin/env bash
# Installs the Debian packages, then configures and builds bvhsim (Release) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
