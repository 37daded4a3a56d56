#!/usr/bin/env bash
# Builds (in build/, or $GREMLINS_BUILD) and runs the whole test suite with CTest.
# Extra arguments are passed to cmake's configure step (e.g. -DGREMLINS_SANITIZE=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${GREMLINS_BUILD:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE="${GREMLINS_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
