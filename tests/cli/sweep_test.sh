#!/usr/bin/env bash
# Whole-program tests of `gremlins sweep`: results independent of --jobs and of MPI,
# resume after kill -9, refusal to overwrite. Usage: sweep_test.sh GREMLINS_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
sweep=$src/tests/cli/sweep-small.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# results.jsonl without the run-to-run "timing" objects
strip() {
  python3 -c '
import json, sys
for line in open(sys.argv[1]):
    d = json.loads(line); d.pop("timing", None); print(json.dumps(d, sort_keys=True))' "$1"
}
same_results() {  # same_results DIR_A DIR_B NAME
  if [ "$(strip "$1/results.jsonl")" = "$(strip "$2/results.jsonl")" ] &&
     cmp -s "$1/summary.json" "$2/summary.json"; then ok; else bad "$3: results differ"; fi
}

"$bin" sweep "$sweep" --jobs 1 --out "$work/one" --quiet 2>/dev/null && ok || bad "jobs 1 failed"
"$bin" sweep "$sweep" --jobs 2 --out "$work/two" 2>"$work/progress" && ok || bad "jobs 2 failed"
same_results "$work/one" "$work/two" "--jobs 1 vs 2"
[ "$(wc -l <"$work/one/results.jsonl")" -eq 32 ] && ok || bad "expected 32 lines"
grep -q "32/32 runs" "$work/progress" && ok || bad "no progress line on stderr"
for f in summary.json summary.csv sweep.json; do [ -s "$work/one/$f" ] && ok || bad "missing $f"; done

# refuses to overwrite a finished sweep
"$bin" sweep "$sweep" --out "$work/one" --quiet 2>"$work/err"
[ $? -eq 2 ] && grep -q "pass --resume" "$work/err" && ok || bad "overwrote an existing sweep"

# kill -9 part-way, then --resume gives the uninterrupted results
"$bin" sweep "$sweep" --jobs 2 --out "$work/killed" --quiet 2>/dev/null &
pid=$!
sleep 0.3
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
echo "killed after $(wc -l <"$work/killed/results.jsonl") of 32 runs"
"$bin" sweep "$sweep" --jobs 2 --out "$work/killed" --resume --quiet 2>/dev/null && ok || bad "resume failed"
same_results "$work/one" "$work/killed" "resume after kill -9"

# the plotting script turns the summary into PNGs (Debian's python3 has matplotlib)
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$src/scripts/plot_sweep.py" "$work/one/summary.json" --x lookahead_s \
    --lines lps --metric events --out "$work/fig" >/dev/null && [ -s "$work/fig/sweep-small_events.png" ] \
    && ok || bad "plot_sweep.py made no figure"
else
  echo "matplotlib not found: plot script not tested"
fi

# designs: the same results with 1 and 2 jobs, after a resume, and under MPI (below)
design=$src/tests/cli/sweep-design.json
"$bin" sweep "$design" --jobs 1 --out "$work/d1" --quiet 2>/dev/null && ok || bad "design sweep failed"
"$bin" sweep "$design" --jobs 2 --out "$work/d2" --quiet 2>/dev/null && ok || bad "design sweep --jobs 2 failed"
same_results "$work/d1" "$work/d2" "design --jobs 1 vs 2"
[ "$(wc -l <"$work/d1/results.jsonl")" -eq 320 ] && ok || bad "design: expected 2 x 16 x 5 x 2 lines"
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); b=s["sensitivity_by_point"]; sys.exit(0 if len(b) == 2 and "x3" in b[1]["sensitivity"]["y"] else 1)' \
  "$work/d1/summary.json" && ok || bad "design: no sensitivity_by_point"
mkdir -p "$work/dr" && cp "$work/d1/sweep.json" "$work/dr/" && head -c 30000 "$work/d1/results.jsonl" >"$work/dr/results.jsonl"
"$bin" sweep "$design" --jobs 2 --out "$work/dr" --resume --quiet 2>/dev/null && ok || bad "design resume failed"
same_results "$work/d1" "$work/dr" "design resume"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$src/scripts/plot_sensitivity.py" "$work/d1/summary.json" --out "$work/sfig" >/dev/null &&
    [ -s "$work/sfig/sweep-design_sobol_y_g1.png" ] && ok || bad "plot_sensitivity.py made no figure"
fi

# bad designs: exit 2 with the key path, before anything runs
printf '{"base": {"kind": "ishigami"}, "design": {"method": "lhs", "samples": 8}, "ranges": {"x1": {"lo": 0, "hi": 1}}, "analysis": {"sensitivity": true}}' >"$work/bad.json"
"$bin" validate "$work/bad.json" >/dev/null 2>"$work/err"
[ $? -eq 2 ] && grep -q "key 'analysis.sensitivity': expected design.method \"sobol\"" "$work/err" && ok ||
  bad "sensitivity with lhs not rejected: $(cat "$work/err")"
printf '{"base": {"kind": "ishigami"}, "design": {"method": "sobol", "samples": 8}, "ranges": {"x1": {"lo": 0, "hi": 10, "log": true}}}' >"$work/bad.json"
"$bin" sweep "$work/bad.json" --out "$work/badout" --quiet 2>"$work/err"
[ $? -eq 2 ] && grep -q "key 'ranges.x1.lo'" "$work/err" && [ ! -e "$work/badout" ] && ok ||
  bad "log range from 0 not rejected: $(cat "$work/err")"

# max_events: a stopped run is failed with the reason, the sweep goes on, exit 1
printf '{"base": {"kind": "phold", "lps": 10, "end_time_s": 5}, "grid": {"end_time_s": [1, 50]}, "max_events": 1000}' >"$work/budget.json"
"$bin" sweep "$work/budget.json" --out "$work/budget" --quiet 2>/dev/null
rc=$?
python3 -c '
import json, sys
l = [json.loads(x) for x in open(sys.argv[1])]
ok = l[0]["status"] == "ok" and l[1]["status"] == "failed" and l[1]["stopped"] == "max_events" \
    and "after 1000 events" in l[1]["error"]
sys.exit(0 if ok else 1)' "$work/budget/results.jsonl" && [ $rc -eq 1 ] && ok || bad "max_events did not stop the long run (rc $rc)"

# --set and base_overrides change the base of every run; a key the sweep varies is refused
printf '{"base": {"kind": "ishigami"}, "grid": {"x1": [0.5, 1.0]}, "base_overrides": {"b": 0}}' >"$work/set.json"
"$bin" sweep "$work/set.json" --set a=3 --out "$work/set" --quiet 2>/dev/null && python3 -c '
import json, math, sys
rows = [json.loads(l) for l in open(sys.argv[1] + "/results.jsonl")]
ys = [r["metrics"]["y"] for r in rows]
want = [math.sin(x) + 3 * math.sin(0.0) ** 2 for x in (0.5, 1.0)]
ok = all(abs(u - v) < 1e-12 for u, v in zip(ys, want)) and len(ys) == 2
ok = ok and json.load(open(sys.argv[1] + "/sweep.json"))["base_overrides"] == {"b": 0, "a": 3}
ok = ok and json.load(open(sys.argv[1] + "/summary.json"))["base_overrides"] == {"b": 0, "a": 3}
sys.exit(0 if ok else 1)' "$work/set" && ok || bad "sweep --set a=3 did not run a = 3 or was not recorded"
"$bin" sweep "$work/set.json" --set x1=2 --out "$work/setbad" --quiet 2>"$work/err"
[ $? -eq 2 ] && grep -q -- "--set x1: expected a key the sweep does not vary, but 'grid.x1' varies it" "$work/err" &&
  [ ! -e "$work/setbad" ] && ok || bad "--set on a grid key not refused: $(cat "$work/err")"
"$bin" validate "$work/set.json" --set a=3 >/dev/null 2>&1 && ok || bad "validate SWEEP --set refused"

abs_src=$(cd "$src" && pwd)
# the MAC scale studies validate with the planned sizes (arms, replications_by, linked ids)
for spec in "election-scale:604 runs: 80 points in 14 arms" "election-scale-quick:112 runs: 40 points in 4 arms" \
            "detection-scale:333 runs: 119 points in 7 arms" "detection-scale-quick:152 runs: 76 points in 2 arms"; do
  "$bin" validate "$src/experiments/study-${spec%%:*}.json" 2>&1 | grep -q "(sweep of ${spec#*:})" \
    && ok || bad "validate study-${spec%%:*}.json: expected ${spec#*:}"
done

# a scalar grid value on a per-set key is a broadcast: validate warns with the sets count
printf '{"base": "%s/experiments/mission.json", "grid": {"alliance.lambda_s": [150, 200]}}' "$abs_src" >"$work/bc.json"
"$bin" validate "$work/bc.json" >/dev/null 2>"$work/err" &&
  grep -q "warning: grid.alliance.lambda_s: a scalar on a key with one value per behaviour set (8 sets)" "$work/err" &&
  ok || bad "no broadcast warning: $(cat "$work/err")"
printf '{"base": "%s/experiments/mission.json", "grid": {"alliance.lambda_s": {"values": [150], "sets": [2, 9]}}}' "$abs_src" >"$work/bc.json"
"$bin" validate "$work/bc.json" >/dev/null 2>"$work/err"
[ $? -eq 2 ] && grep -q "key 'grid.alliance.lambda_s.sets': expected set numbers from 1 to 8" "$work/err" && ok ||
  bad "grid sets past the list not rejected: $(cat "$work/err")"

# linked keys and replications by value: run-index order, each point's own count
printf '{"base": {"kind": "phold", "end_time_s": 1}, "grid": {"lps": [3, 300]}, "replications": 3,
  "replications_by": {"lps": {"300": 1}},
  "linked": {"events_per_lp": {"from": "lps", "when": [[">", 255, 2]], "else": 4}}}' >"$work/link.json"
"$bin" sweep "$work/link.json" --jobs 2 --out "$work/link" --quiet 2>/dev/null && python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1] + "/results.jsonl")]
ok = [r["index"] for r in rows] == [0, 1, 2, 3] and [r["point_index"] for r in rows] == [0, 0, 0, 1]
ok = ok and [r["replication"] for r in rows] == [0, 1, 2, 0]
ok = ok and [r["config"]["events_per_lp"] for r in rows] == [4, 4, 4, 2]
ok = ok and rows[3]["point"] == {"lps": 300, "events_per_lp": 2}
sys.exit(0 if ok else 1)' "$work/link" && ok || bad "linked / replications_by runs wrong"

# categorical metrics: counts per value, no mean (ids of robots, outcome strings)
printf '{"base": "%s/experiments/alliance-takeover.json", "grid": {"observers": [2]}, "replications": 3}' "$abs_src" >"$work/cat.json"
"$bin" sweep "$work/cat.json" --out "$work/cat" --quiet 2>/dev/null && python3 -c '
import csv, json, sys
rows = {r["metric"]: r for r in csv.DictReader(open(sys.argv[1] + "/summary.csv"))}
t = rows["taker"]
ok = t["mean"] == "" and t["n"] == "3" and sum(json.loads(t["counts"]).values()) == 3
ok = ok and rows["takeover_time_s"]["mean"] != "" and rows["takeover_time_s"]["counts"] == ""
m = json.load(open(sys.argv[1] + "/summary.json"))["points"][0]["metrics"]
ok = ok and "mean" not in m["taker"] and sum(m["performer_end"]["counts"].values()) == 3
sys.exit(0 if ok else 1)' "$work/cat" && ok || bad "categorical metrics averaged or not counted"

# MPI: the same results across ranks
if command -v mpirun >/dev/null 2>&1; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  # OpenMPI leaks in its own libraries and plug-ins at exit; under LeakSanitizer that
  # would abort the ranks, so leak checking is off for this run only (the local sweeps
  # above still check ours).
  if ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    mpirun -n 2 "$bin" sweep "$sweep" --out "$work/mpi" --quiet 2>"$work/mpierr"; then
    ok
    same_results "$work/one" "$work/mpi" "mpirun -n 2 vs local"
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
      mpirun -n 2 "$bin" sweep "$design" --out "$work/dmpi" --quiet 2>>"$work/mpierr" && ok || bad "design under MPI failed"
    same_results "$work/d1" "$work/dmpi" "design: mpirun -n 2 vs local"
  else
    bad "mpirun -n 2 failed: $(tail -3 "$work/mpierr")"
  fi
else
  echo "mpirun not found: MPI sweep not tested"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
