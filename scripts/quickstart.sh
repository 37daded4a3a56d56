#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (as root), builds the simulator in build/ and runs
# the default experiment, printing its result document.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
build/apps/gremlins run
