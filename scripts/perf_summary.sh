#!/usr/bin/env bash
# Where the time goes: samples one command with `perf record` and prints the functions
# with the largest self time, and the same grouped by layer (the namespace of each
# symbol: gremlins::phy, ::world, ::behavior, ::des, ...; libraries by file name).
#
#   bash scripts/perf_summary.sh [--top N] -- COMMAND [ARGS...]
#   e.g. bash scripts/perf_summary.sh -- build/apps/gremlins run experiments/mission.json --set robots=100
#
# Needs perf (Debian: linux-perf) and a build with symbols (Release builds keep them).
# The command's stdout is discarded. Sampling at 999 Hz: short commands give few samples.
set -euo pipefail
TOP=25
while [ $# -gt 0 ]; do
  case "$1" in
    --top) TOP=${2:?--top: expected a number}; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "perf_summary.sh: $1: expected --top N or -- COMMAND" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] || { echo "perf_summary.sh: expected -- COMMAND" >&2; exit 2; }
command -v perf >/dev/null || { echo "perf_summary.sh: perf not found (apt-get install linux-perf)" >&2; exit 2; }
data=$(mktemp /tmp/perf_summary.XXXXXX)
trap 'rm -f "$data" "$data.txt"' EXIT
perf record -q -F 999 -o "$data" -- "$@" >/dev/null 2>"$data.txt" || { cat "$data.txt" >&2; exit 1; }
perf report -i "$data" --no-children --sort dso,symbol --stdio 2>/dev/null | grep -E '^ +[0-9]' >"$data.txt" || true
echo "Top $TOP functions by self time:"
head -n "$TOP" "$data.txt" | awk '{pct=$1; $1=""; sub(/^ +/, ""); sub(/( -)+$/, ""); printf "  %7s  %s\n", pct, substr($0, 1, 110)}'
echo
echo "By layer:"
/usr/bin/python3 - "$data.txt" <<'PY'
import re, sys
shares = {}
for line in open(sys.argv[1]):
    m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[.\]\s+(.*)", line)
    if not m:
        continue
    pct, dso, sym = float(m.group(1)), m.group(2), m.group(3)
    g = re.search(r"gremlins::(\w+)::", sym)
    if g:
        key = "gremlins::" + g.group(1)
    elif "gremlins" in dso:
        key = "gremlins (other: std templates, lambdas)"
    else:
        key = dso
    shares[key] = shares.get(key, 0) + pct
for k, v in sorted(shares.items(), key=lambda kv: -kv[1])[:12]:
    print(f"  {v:6.1f}%  {k}")
PY
