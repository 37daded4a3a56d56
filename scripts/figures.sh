#!/usr/bin/env bash
# The single source of every file in docs/figures: each picture, and each table of the
# numbers printed beside a picture in README.md and docs/*.md, comes from one run of the
# current tree's binary (build/apps/gremlins, or $GREMLINS_BIN) made here.
#
#   bash scripts/figures.sh [NAME...]          run and plot into docs/figures (no NAME: all;
#                                              about 10 minutes on 2 cores, the two Sobol'
#                                              studies and the impatience study most of it),
#                                              then --sync
#   bash scripts/figures.sh --quick [NAME...]  the same runs made small (fewer trials,
#                                              replications and Sobol' samples) into
#                                              out/figures-quick; docs untouched (a smoke test)
#   bash scripts/figures.sh --sync             copy each docs/figures/NAME.md into its blocks
#   bash scripts/figures.sh --check            no runs, no binary: exit 1 unless every block
#                                              equals its file, docs/figures holds exactly
#                                              the files below and every image the documents
#                                              show exists (ctest: figures_check)
#   bash scripts/figures.sh --list             each NAME and the files it writes
#
# The numbers: scripts/figure_tables.py writes docs/figures/NAME.md (a markdown table and
# a line or two) from the same run as the picture, and README.md and docs/*.md show that
# file verbatim between the marker lines
#     <!-- figures.sh: NAME begin -->
#     <!-- figures.sh: NAME end -->
# which --sync (run after every full run) rewrites. Never edit a block by hand: change the
# experiment or scripts/figure_tables.py and rerun the NAME. Prose next to a block should
# not repeat its numbers.
#
# Runs go to out/figures (out/figures-quick/runs with --quick); sweeps use
# --jobs ${GREMLINS_JOBS:-2}. Matplotlib from Debian's /usr/bin/python3; the replay
# screenshots need chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
G=${GREMLINS_BIN:-build/apps/gremlins}
PY=/usr/bin/python3
JOBS=${GREMLINS_JOBS:-2}

# NAME -> the files it writes in docs/figures (the order is the run order of no NAME).
NAMES=(alliance observers tau-mac impatience tasks phold ishigami ishigami-morris takeover-sobol mission-sobol
       climb-times climb-lifts mac docking mission replay impatience-scale replay-scale)
declare -A OUTPUTS=(
  [alliance]="alliance-takeover-active.png alliance-takeover-motivation.png alliance-takeover.md"
  [observers]="sweep-alliance-observers_class_activations.png sweep-alliance-observers.md"
  [tau-mac]="sweep-alliance-tau-mac_class_activations.png sweep-alliance-tau-mac.md"
  [impatience]="sweep-alliance-impatience_class_activations.png sweep-alliance-impatience_takeover_time_s_map.png sweep-alliance-impatience.md"
  [tasks]="sweep-alliance-tasks_ratio_to_optimal.png sweep-alliance-tasks.md"
  [phold]="sweep-phold_events_per_simulated_s.png"
  [ishigami]="ishigami-sobol_sobol_y.png ishigami-sobol.md"
  [ishigami-morris]="ishigami-morris_morris_y.png ishigami-morris.md"
  [takeover-sobol]="alliance-takeover-sobol_sobol_takeover_time_s_g1.png alliance-takeover-sobol_sobol_overlap_s_g1.png alliance-takeover-sobol.md"
  [mission-sobol]="mission-sobol_sobol_chain_time_s.png mission-sobol.md"
  [climb-times]="climb-times.png"
  [climb-lifts]="climb-lifts.png"
  [mac]="mac-vs-n.png"
  [docking]="docking-fig79.png docking-fig79.md"
  [mission]="mission-active.png mission-motivation.png replay-mission.png"
  [replay]="replay-synthetic.png replay-climb.png"
  [replay-scale]="replay-robots-3.png replay-robots-30.png replay-robots-100.png"
  [impatience-scale]="impatience-scale-chain-formed.png impatience-scale-chain-time-s.png impatience-scale-failed-class-activations.png impatience-scale-takeovers.png impatience-scale-redundant-activations.png impatience-scale-docking-overlap-s.png impatience-scale-charge-ah.png impatience-scale.md"
)

all_outputs() { for n in "${NAMES[@]}"; do echo ${OUTPUTS[$n]}; done; }

QUICK=0
case "${1:-}" in
  --list) for n in "${NAMES[@]}"; do echo "$n: ${OUTPUTS[$n]}"; done; exit 0 ;;
  --check) exec $PY scripts/figure_tables.py check --expect $(all_outputs) ;;
  --sync) exec $PY scripts/figure_tables.py sync ;;
  --quick) QUICK=1; shift ;;
  -*) echo "figures.sh: unknown option '$1' (see the header of scripts/figures.sh)" >&2; exit 2 ;;
esac
if [ $QUICK = 1 ]; then F=out/figures-quick; O=out/figures-quick/runs; else F=docs/figures; O=out/figures; fi
mkdir -p "$F" "$O"
[ -x "$G" ] || { echo "no gremlins binary at $G (build first, or set GREMLINS_BIN)" >&2; exit 2; }

# In quick mode: N instead of the full count (trials of a run).
small() { if [ $QUICK = 1 ]; then echo "$2"; else echo "$1"; fi; }

# sweep EXPERIMENT.json OUT_DIR: the sweep into OUT_DIR (fresh); in quick mode a copy with at
# most 2 replications (also per arm), 32 Sobol' samples and 10 Morris trajectories, its base
# file resolved.
sweep() {
  local file=$1 out=$2
  if [ $QUICK = 1 ]; then
    local q="$O/quick/$(basename "$file")"
    mkdir -p "$O/quick"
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
if "samples" in d.get("design", {}):
    d["design"]["samples"] = min(d["design"]["samples"], 32)
if "trajectories" in d.get("design", {}):
    d["design"]["trajectories"] = min(d["design"]["trajectories"], 10)
json.dump(d, open(dst, "w"), indent=1)
PY
    file=$q
  fi
  rm -rf "$out"
  "$G" sweep "$file" --jobs "$JOBS" --out "$out" --quiet
}
tables() { $PY scripts/figure_tables.py "$@"; }

fig_alliance() {
  "$G" run experiments/alliance-takeover.json --trace "$O/takeover.trace" --out "$O/alliance-takeover.json"
  $PY scripts/plot_alliance.py "$O/takeover.trace" --out "$F"
  tables alliance "$O/alliance-takeover.json" --out "$F/alliance-takeover.md"
}
fig_observers() {
  sweep experiments/sweep-alliance-observers.json "$O/sweep-alliance-observers"
  $PY scripts/plot_sweep.py "$O/sweep-alliance-observers/summary.json" --x observers --lines alliance.rho_s \
    --metric class_activations --logx --logy --out "$F"
  tables observers "$O/sweep-alliance-observers/summary.json" --out "$F/sweep-alliance-observers.md"
}
fig_tau_mac() {
  sweep experiments/sweep-alliance-tau-mac.json "$O/sweep-alliance-tau-mac"
  $PY scripts/plot_sweep.py "$O/sweep-alliance-tau-mac/summary.json" --x observers --lines alliance.tau_s \
    --metric class_activations --logx --logy --out "$F"
  tables tau-mac "$O/sweep-alliance-tau-mac/summary.json" --out "$F/sweep-alliance-tau-mac.md"
}
fig_impatience() {
  local o="$O/sweep-alliance-impatience"
  sweep experiments/sweep-alliance-impatience.json "$o"
  $PY scripts/plot_sweep.py "$o/summary.json" --x alliance.delta_slow_per_s --lines alliance.phi_s \
    --where alliance.psi_s=10 --metric class_activations --out "$F"
  $PY scripts/plot_sweep_map.py "$o/results.jsonl" --x alliance.delta_slow_per_s --y alliance.phi_s \
    --where alliance.psi_s=10 --metric takeover_time_s --out "$F"
  tables impatience "$o/summary.json" --out "$F/sweep-alliance-impatience.md"
}
fig_tasks() {
  sweep experiments/sweep-alliance-tasks.json "$O/sweep-alliance-tasks"
  $PY scripts/plot_sweep.py "$O/sweep-alliance-tasks/summary.json" --x fast_wait_s --lines failures \
    --where alliance.tau_s=5 --metric ratio_to_optimal --out "$F"
  tables tasks "$O/sweep-alliance-tasks/summary.json" --out "$F/sweep-alliance-tasks.md"
}
fig_phold() {
  sweep experiments/sweep-phold.json "$O/sweep-phold"
  $PY scripts/plot_sweep.py "$O/sweep-phold/summary.json" --x lookahead_s --lines lps \
    --metric events_per_simulated_s --logy --out "$F"
}
fig_ishigami() {
  sweep experiments/sweep-ishigami.json "$O/ishigami-sobol"
  $PY scripts/plot_sensitivity.py "$O/ishigami-sobol/summary.json" --out "$F"
  tables ishigami "$O/ishigami-sobol/summary.json" "$O/ishigami-sobol/results.jsonl" --out "$F/ishigami-sobol.md"
}
fig_ishigami_morris() {
  sweep experiments/sweep-ishigami-morris.json "$O/ishigami-morris"
  $PY scripts/plot_sensitivity.py "$O/ishigami-morris/summary.json" --out "$F"
  tables ishigami-morris "$O/ishigami-morris/summary.json" --out "$F/ishigami-morris.md"
}
fig_takeover_sobol() {
  local o="$O/alliance-takeover-sobol"
  sweep experiments/sweep-alliance-takeover-sobol.json "$o"
  $PY scripts/plot_sensitivity.py "$o/summary.json" --metric takeover_time_s --metric overlap_s --out "$O/sobol-plots"
  # The documents show the 50-observer grid point (g1).
  cp "$O/sobol-plots"/alliance-takeover-sobol_sobol_{takeover_time_s,overlap_s}_g1.png "$F/"
  tables takeover-sobol "$o/summary.json" "$o/results.jsonl" --out "$F/alliance-takeover-sobol.md"
}
fig_mission_sobol() {
  local o="$O/mission-sobol"
  sweep experiments/sweep-mission-sobol.json "$o"
  $PY scripts/plot_sensitivity.py "$o/summary.json" --metric chain_time_s --out "$F"
  tables mission-sobol "$o/summary.json" "$o/results.jsonl" --out "$F/mission-sobol.md"
}
fig_climb_times() {
  "$G" run experiments/climb-trials.json --set trials="$(small 340 40)" --out "$O/climb-trials.json"
  $PY scripts/plot_climb.py times "$O/climb-trials.json" --out "$F"
}
fig_climb_lifts() {
  "$G" run experiments/climb.json --trace "$O/climb.trace" >/dev/null
  $PY scripts/plot_climb.py lifts "$O/climb.trace" --out "$F"
}
fig_mac() {
  sweep experiments/sweep-mac-frame-n.json "$O/sweep-mac-frame-n"
  sweep experiments/sweep-mac-detection-n.json "$O/sweep-mac-detection-n"
  $PY scripts/plot_mac.py --frame "$O/sweep-mac-frame-n/results.jsonl" \
    --detection "$O/sweep-mac-detection-n/results.jsonl" --out "$F"
}
fig_docking() {
  "$G" run experiments/docking-trials.json --set trials="$(small 200 40)" --seed 7 --out "$O/docking-trials.json"
  $PY scripts/plot_docking.py "$O/docking-trials.json" --out "$F"
  tables docking "$O/docking-trials.json" --out "$F/docking-fig79.md"
}
fig_mission() {
  "$G" run experiments/mission.json --trace "$O/mission.trace" >/dev/null
  $PY scripts/plot_alliance.py "$O/mission.trace" --out "$F"
  "$G" replay "$O/mission.trace" -o "$O/mission.html"
  $PY scripts/replay_shot.py "$O/mission.html" "$F/replay-mission.png"
}
# The impatience study, its quick file (robots up to 30, 5 replications: about 2 minutes on
# 2 cores; --quick: 2 replications). The full file (50 and 100 robots, the frame and MAC-role
# arms; docs/behavior.md gives its cost) is a separate run: see "Impatience at scale".
fig_impatience_scale() {
  local o="$O/study-impatience-scale-quick"
  sweep experiments/study-impatience-scale-quick.json "$o"
  $PY scripts/study_impatience.py "$o" --figures "$F" --name impatience-scale >"$F/impatience-scale.md"
}
fig_replay() {
  $PY tests/replay/make_trace.py "$O/synthetic.trace" --robots 4 --duration 600
  "$G" replay "$O/synthetic.trace" -o "$O/synthetic.html"
  $PY scripts/replay_shot.py "$O/synthetic.html" "$F/replay-synthetic.png" --t 500
  "$G" run experiments/climb.json --trace "$O/climb.trace" >/dev/null
  "$G" replay "$O/climb.trace" -o "$O/climb.html"
  $PY scripts/replay_shot.py "$O/climb.html" "$F/replay-climb.png" --t 120
}
# The replay at 3, 30 and 100 robots (the 100-robot mission: one to two minutes of CPU).
fig_replay_scale() { $PY scripts/replay_figures.py "$F" --runs "$O/replay-scale"; }

names=("$@")
[ ${#names[@]} -gt 0 ] || names=("${NAMES[@]}")
for n in "${names[@]}"; do
  declare -F "fig_${n//-/_}" >/dev/null && [ -n "${OUTPUTS[$n]:-}" ] ||
    { echo "unknown figure '$n' (bash scripts/figures.sh --list)" >&2; exit 2; }
done
for n in "${names[@]}"; do
  echo "== $n" >&2
  t0=$(date +%s)
  "fig_${n//-/_}" >/dev/null
  for f in ${OUTPUTS[$n]}; do [ -s "$F/$f" ] || { echo "figures.sh: $n did not write $F/$f" >&2; exit 1; }; done
  echo "   $(( $(date +%s) - t0 )) s: ${OUTPUTS[$n]}" >&2
done
if [ $QUICK = 1 ]; then
  echo "quick figures and tables in $F (docs/figures untouched)" >&2
else
  $PY scripts/figure_tables.py sync
  $PY scripts/figure_tables.py check --expect $(all_outputs)
fi
