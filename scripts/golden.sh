#!/usr/bin/env bash
# The golden-output corpus (tests/golden/README.md).
#   bash scripts/golden.sh                  check every case against tests/golden/expected
#   bash scripts/golden.sh CASE...          check some cases
#   bash scripts/golden.sh --rebaseline [CASE...]
#                                           rewrite the expected outputs (all, or some)
# Uses build/apps/gremlins, or $GREMLINS_BIN. A re-baseline goes in a commit of its own
# whose message says why the numbers moved.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${GREMLINS_BIN:-build/apps/gremlins}
[ -x "$bin" ] || { echo "golden.sh: no binary at $bin (build first, or set GREMLINS_BIN)" >&2; exit 2; }
exec /usr/bin/python3 tests/golden/golden.py --bin "$bin" --root tests/golden "$@"
