#!/usr/bin/env bash
# Runs the studies behind the figures: each NAME's experiments or sweeps, with the current
# tree's binary (build/apps/gremlins, or $GREMLINS_BIN), into a results folder that
# scripts/figures.sh then plots from. Nothing here draws or touches docs/.
#
#   bash scripts/run_study.sh [--quick] [--out RESULTS] NAME...   (or --all)
#   bash scripts/run_study.sh --list | --help
#
#   --out RESULTS  the results folder (default out/studies; with --quick out/studies-quick).
#                  Each NAME writes its own entries (listed by --list) and replaces them
#                  if they exist; other entries are left alone.
#   --quick        the same runs made small (fewer trials, at most 2 replications, at most
#                  32 Sobol' samples): a smoke test whose numbers are not the documents'.
#   --all          every NAME (about 10 minutes on 2 cores; the two Sobol' studies and the
#                  impatience study most of it), except that election-scale and
#                  detection-scale run their full files, hours of CPU (docs/mac.md): use
#                  --quick, or name the others.
#
# Sweeps use --jobs ${GREMLINS_JOBS:-2}. Each NAME's runs are also the plain commands in
# its function below: run them by hand with your own --out and point figures.sh --from at
# the result.
set -euo pipefail
cd "$(dirname "$0")/.."
G=${GREMLINS_BIN:-build/apps/gremlins}
PY=/usr/bin/python3
JOBS=${GREMLINS_JOBS:-2}

source scripts/studies.sh

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }

QUICK=0
OUT=
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --list) for n in "${NAMES[@]}"; do echo "$n: ${RESULTS[$n]}"; done; exit 0 ;;
    --quick) QUICK=1 ;;
    --all) names+=("${NAMES[@]}") ;;
    --out) [ $# -ge 2 ] || { echo "run_study.sh: --out needs a folder" >&2; exit 2; }; OUT=$2; shift ;;
    --out=*) OUT=${1#--out=} ;;
    -*) echo "run_study.sh: unknown option '$1' (bash scripts/run_study.sh --help)" >&2; exit 2 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ ${#names[@]} -gt 0 ] || { echo "run_study.sh: name a study (bash scripts/run_study.sh --list) or --all" >&2; exit 2; }
for n in "${names[@]}"; do
  [ -n "${RESULTS[$n]:-}" ] || { echo "run_study.sh: unknown study '$n' (bash scripts/run_study.sh --list)" >&2; exit 2; }
done
[ -n "$OUT" ] || { if [ $QUICK = 1 ]; then OUT=out/studies-quick; else OUT=out/studies; fi; }
[ -x "$G" ] || { echo "run_study.sh: no gremlins binary at $G (build first, or set GREMLINS_BIN)" >&2; exit 2; }
O=$OUT
mkdir -p "$O"

# In quick mode: N instead of the full count (trials of a run).
small() { if [ $QUICK = 1 ]; then echo "$2"; else echo "$1"; fi; }

# sweep EXPERIMENT.json OUT_DIR: the sweep into OUT_DIR (fresh); in quick mode a copy with at
# most 2 replications (also per arm) and 32 Sobol' samples, its base file resolved.
sweep() {
  local file=$1 out=$2
  if [ $QUICK = 1 ]; then
    local q="$O/.quick/$(basename "$file")"
    mkdir -p "$O/.quick"
    $PY - "$file" "$q" <<'PY'
import json, os, sys
src, dst = sys.argv[1:]
d = json.load(open(src))
if isinstance(d.get("base"), str):
    d["base"] = os.path.abspath(os.path.join(os.path.dirname(src), d["base"]))
d["replications"] = min(d.get("replications", 1), 2)
for arm in d.get("arms", []):
    if "replications" in arm:
        arm["replications"] = min(arm["replications"], 2)
if "design" in d and d["design"].get("method") != "morris":
    d["design"]["samples"] = min(d["design"].get("samples", 32), 32)
json.dump(d, open(dst, "w"), indent=1)
PY
    file=$q
  fi
  rm -rf "$out"
  "$G" sweep "$file" --jobs "$JOBS" --out "$out" --quiet
}

run_alliance() {
  "$G" run experiments/alliance-takeover.json --trace "$O/alliance-takeover.trace" --out "$O/alliance-takeover.json"
}
run_observers() { sweep experiments/sweep-alliance-observers.json "$O/sweep-alliance-observers"; }
run_tau_mac() { sweep experiments/sweep-alliance-tau-mac.json "$O/sweep-alliance-tau-mac"; }
run_impatience() { sweep experiments/sweep-alliance-impatience.json "$O/sweep-alliance-impatience"; }
run_tasks() { sweep experiments/sweep-alliance-tasks.json "$O/sweep-alliance-tasks"; }
run_phold() { sweep experiments/sweep-phold.json "$O/sweep-phold"; }
run_ishigami() { sweep experiments/sweep-ishigami.json "$O/ishigami-sobol"; }
run_ishigami_morris() { sweep experiments/sweep-ishigami-morris.json "$O/ishigami-morris"; }
run_takeover_sobol() { sweep experiments/sweep-alliance-takeover-sobol.json "$O/alliance-takeover-sobol"; }
run_mission_sobol() { sweep experiments/sweep-mission-sobol.json "$O/mission-sobol"; }
run_climb_times() {
  "$G" run experiments/climb-trials.json --set trials="$(small 340 40)" --out "$O/climb-trials.json"
}
run_climb_lifts() { "$G" run experiments/climb.json --trace "$O/climb.trace" --out "$O/climb.json"; }
run_mac() {
  sweep experiments/sweep-mac-frame-n.json "$O/sweep-mac-frame-n"
  sweep experiments/sweep-mac-detection-n.json "$O/sweep-mac-detection-n"
}
run_docking() {
  "$G" run experiments/docking-trials.json --set trials="$(small 200 40)" --seed 7 --out "$O/docking-trials.json"
}
run_mission() { "$G" run experiments/mission.json --trace "$O/mission.trace" --out "$O/mission.json"; }
run_replay() {
  $PY tests/replay/make_trace.py "$O/synthetic.trace" --robots 4 --duration 600
  run_climb_lifts
}
# The impatience study's quick file (robots up to 30, 5 replications: about 2 minutes on 2
# cores; --quick: 2 replications). The full file (50 and 100 robots, the frame and MAC-role
# arms; docs/behavior.md gives its cost) is run by hand: see docs/behavior.md.
run_impatience_scale() { sweep experiments/study-impatience-scale-quick.json "$O/study-impatience-scale-quick"; }
# The chain-length climbing study (docs/robot.md, "Climbing at scale"): the full file
# (about 6 minutes on 2 free cores), --quick its quick file (under 3 minutes). Either goes to
# study-climb-length/, which figures.sh reads.
run_climb_length() {
  local f=experiments/study-climb-length.json
  [ $QUICK = 0 ] || f=experiments/study-climb-length-quick.json
  rm -rf "$O/study-climb-length"
  "$G" sweep "$f" --jobs "$JOBS" --out "$O/study-climb-length" --quiet
}
# Replay screenshots at 3, 30 and 100 robots (scripts/replay_figures.py runs the missions,
# packs them and shoots the pages; the 100-robot trace is several hundred MB and takes a
# few minutes to pack). The PNGs land in replay-scale/, which figures.sh copies.
run_replay_scale() {
  rm -rf "$O/replay-scale"
  mkdir -p "$O/replay-scale"
  $PY scripts/replay_figures.py "$O/replay-scale" --gremlins "$G"
  rm -rf "$O/replay-scale/runs"
}

# Election and failure detection at scale (docs/mac.md, "Election and detection at scale:
# the studies"): --quick runs the quick files (about 1 and 3 minutes on 2 cores); the full
# files (hours of CPU: docs/mac.md gives the estimate and the mpirun line) only without
# --quick. Either goes to study-{election,detection}-scale/, which figures.sh reads.
mac_scale() {
  local f=experiments/study-$1-scale.json
  [ $QUICK = 0 ] || f=experiments/study-$1-scale-quick.json
  rm -rf "$O/study-$1-scale"
  "$G" sweep "$f" --jobs "$JOBS" --out "$O/study-$1-scale" --quiet
}
run_election_scale() { mac_scale election; }
run_detection_scale() { mac_scale detection; }

for n in "${names[@]}"; do
  echo "== $n" >&2
  t0=$(date +%s)
  "run_${n//-/_}" >/dev/null
  for f in ${RESULTS[$n]}; do [ -e "$O/$f" ] || { echo "run_study.sh: $n did not write $O/$f" >&2; exit 1; }; done
  echo "   $(( $(date +%s) - t0 )) s: $O/{${RESULTS[$n]// /,}}" >&2
done
echo "results in $O (plot them: bash scripts/figures.sh ${names[*]} --from $O --out DIR)" >&2
