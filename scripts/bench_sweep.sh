#!/usr/bin/env bash
# Measures the sweep machinery: the throughput of 2 jobs against 1 on runs of about
# 0.1 s, and the overhead per run (dispatch, result document, line writing) on runs that
# do almost nothing. Uses build/ (or $GREMLINS_BUILD). Prints a markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${GREMLINS_BUILD:-build}/apps/gremlins
[ -x "$bin" ] || { echo "bench_sweep: build first (bash scripts/test.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
runs=${RUNS:-40}
tiny_runs=${TINY_RUNS:-2000}

cat >"$work/medium.json" <<JSON
{"sweep": "medium", "base": {"kind": "phold", "lps": 1000, "end_time_s": 80},
 "replications": $runs}
JSON
cat >"$work/tiny.json" <<JSON
{"sweep": "tiny", "base": {"kind": "phold", "lps": 1, "events_per_lp": 1, "end_time_s": 0.001},
 "replications": $tiny_runs}
JSON

# wall time of a sweep, and the sum of its runs' own wall times
measure() {  # measure FILE JOBS NAME
  local t0 t1
  t0=$(date +%s.%N)
  "$bin" sweep "$1" --jobs "$2" --out "$work/$3" --quiet 2>/dev/null
  t1=$(date +%s.%N)
  python3 - "$work/$3/results.jsonl" "$t0" "$t1" <<'PY'
import json, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
inside = sum(r["timing"]["wall_s"] for r in runs)
print(len(runs), float(sys.argv[3]) - float(sys.argv[2]), inside)
PY
}

read -r n1 wall1 in1 < <(measure "$work/medium.json" 1 m1)
read -r n2 wall2 in2 < <(measure "$work/medium.json" 2 m2)
read -r nt wallt int < <(measure "$work/tiny.json" 1 t1)
python3 - "$n1" "$wall1" "$in1" "$n2" "$wall2" "$nt" "$wallt" "$int" <<'PY'
import sys
n1, w1, i1, n2, w2, nt, wt, it = map(float, sys.argv[1:])
print("| measurement | value |")
print("| --- | --- |")
print(f"| mean run time (1 job) | {i1 / n1 * 1e3:.1f} ms |")
print(f"| throughput, 1 job | {n1 / w1:.2f} runs/s |")
print(f"| throughput, 2 jobs | {n2 / w2:.2f} runs/s |")
print(f"| speed-up 2 jobs / 1 job | {(n2 / w2) / (n1 / w1):.2f}x |")
print(f"| overhead per run (tiny runs, 1 job, incl. process start) | {(wt - it) / nt * 1e3:.3f} ms |")
PY
