#!/usr/bin/env bash
# Plots the figures (and the tables printed beside them) from results that already exist:
# a results folder written by scripts/run_study.sh, or one sweep folder, trace or result
# document of your own. It runs no simulation unless --run is given, and it writes into
# docs/figures (the committed figures) only with --update-docs.
#
#   bash scripts/figures.sh [NAME...] [--from RESULTS] [--out DIR]
#       plot each NAME (no NAME: all) from RESULTS (default out/studies) into DIR
#       (default out/figures). RESULTS is the folder run_study.sh writes; with one NAME it
#       may instead be that NAME's own input: a sweep folder (observers, tau-mac,
#       impatience, tasks, phold, ishigami, ishigami-morris, takeover-sobol, mission-sobol,
#       impatience-scale, climb-length, election-scale, detection-scale), a trace (alliance,
#       climb-lifts, mission) or a result document
#       (climb-times, docking). The alliance table needs the result document too, so it is
#       left out when --from is a trace.
#   bash scripts/figures.sh --run NAME... [--from RESULTS] [--out DIR]
#       run the studies first (bash scripts/run_study.sh NAME... --out RESULTS), then plot
#   bash scripts/figures.sh --quick [--run] [NAME...]
#       the same with out/studies-quick and out/figures-quick (run_study.sh --quick)
#   bash scripts/figures.sh --update-docs [--run] [NAME...] [--from RESULTS]
#       plot into docs/figures, then copy each table into its blocks in README.md and
#       docs/*.md (--sync) and --check; refused with --quick or a single input
#   bash scripts/figures.sh --sync     copy each docs/figures/NAME.md into its blocks
#   bash scripts/figures.sh --check    no runs, no binary: exit 1 unless every block equals
#                                      its file, docs/figures holds exactly the files below
#                                      and every image the documents show exists
#                                      (ctest: figures_check)
#   bash scripts/figures.sh --list     each NAME, what it reads and the files it writes
#   bash scripts/figures.sh --help
#
# The numbers: scripts/figure_tables.py writes NAME.md (a markdown table and a line or two)
# from the same results as the picture, and README.md and docs/*.md show the committed
# docs/figures/NAME.md verbatim between the marker lines
#     <!-- figures.sh: NAME begin -->
#     <!-- figures.sh: NAME end -->
# which --sync (part of --update-docs) rewrites. Never edit a block by hand: change the
# experiment or scripts/figure_tables.py, rerun the study and --update-docs. Prose next to
# a block should not repeat its numbers. Matplotlib from Debian's /usr/bin/python3; the
# replay screenshots need chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
G=${GREMLINS_BIN:-build/apps/gremlins}
PY=/usr/bin/python3

# NAMES and RESULTS (what each NAME reads from a results folder): scripts/studies.sh.
source scripts/studies.sh
# NAME -> the files it writes in DIR (the order is the order of no NAME).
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
  [climb-length]="climb-length.png climb-length.json"
  [replay-scale]="replay-robots-3.png replay-robots-30.png replay-robots-100.png"
  [election-scale]="election-scale-formation.png election-scale-members.png election-scale.md"
  [detection-scale]="detection-scale-tradeoff.png detection-scale-latency.png detection-scale.md"
  [impatience-scale]="impatience-scale-chain-formed.png impatience-scale-chain-time-s.png impatience-scale-failed-class-activations.png impatience-scale-takeovers.png impatience-scale-redundant-activations.png impatience-scale-docking-overlap-s.png impatience-scale-charge-ah.png impatience-scale.md"
)

all_outputs() { for n in "${NAMES[@]}"; do echo ${OUTPUTS[$n]}; done; }
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "figures.sh: $*" >&2; exit 2; }

QUICK=0 RUN=0 DOCS=0 FROM= OUT=
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --list) for n in "${NAMES[@]}"; do echo "$n: reads ${RESULTS[$n]}; writes ${OUTPUTS[$n]}"; done; exit 0 ;;
    --check) exec $PY scripts/figure_tables.py check --expect $(all_outputs) ;;
    --sync) exec $PY scripts/figure_tables.py sync ;;
    --quick) QUICK=1 ;;
    --run) RUN=1 ;;
    --update-docs) DOCS=1 ;;
    --from|--out) [ $# -ge 2 ] || die "$1 needs a path"; if [ "$1" = --from ]; then FROM=$2; else OUT=$2; fi; shift ;;
    --from=*) FROM=${1#--from=} ;;
    --out=*) OUT=${1#--out=} ;;
    -*) die "unknown option '$1' (bash scripts/figures.sh --help)" ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ ${#names[@]} -gt 0 ] || names=("${NAMES[@]}")
for n in "${names[@]}"; do
  [ -n "${OUTPUTS[$n]:-}" ] || die "unknown figure '$n' (bash scripts/figures.sh --list)"
done
if [ $DOCS = 1 ]; then
  [ $QUICK = 0 ] || die "--update-docs plots the full studies, not --quick ones"
  [ -z "$OUT" ] || [ "$(realpath -m "$OUT")" = "$(realpath -m docs/figures)" ] || die "--update-docs writes docs/figures; drop --out"
  OUT=docs/figures
fi
[ -n "$FROM" ] || { if [ $QUICK = 1 ]; then FROM=out/studies-quick; else FROM=out/studies; fi; }
[ -n "$OUT" ] || { if [ $QUICK = 1 ]; then OUT=out/figures-quick; else OUT=out/figures; fi; }
[ $DOCS = 1 ] || [ "$(realpath -m "$OUT")" != "$(realpath -m docs/figures)" ] ||
  die "writing into docs/figures needs --update-docs"

# One input instead of a results folder: a sweep folder, a trace or a result document.
DIRECT=0
if [ -f "$FROM" ] || { [ -d "$FROM" ] && [ -f "$FROM/results.jsonl" ]; }; then
  [ $RUN = 0 ] || die "--run writes a results folder; --from $FROM is a single input"
  [ ${#names[@]} = 1 ] || die "--from $FROM is one input: name the one figure it is for"
  case "${names[0]}" in mac|replay) die "${names[0]} reads ${RESULTS[${names[0]}]}: give --from the results folder holding them" ;; esac
  [ $DOCS = 0 ] || die "--update-docs plots from a whole results folder (bash scripts/run_study.sh)"
  DIRECT=1
fi

if [ $RUN = 1 ]; then
  q=(); [ $QUICK = 0 ] || q=(--quick)
  bash scripts/run_study.sh "${q[@]}" --out "$FROM" "${names[@]}"
fi

# input NAME ENTRY: the path of one of NAME's inputs (the direct input when there is one).
input() {
  local p
  if [ $DIRECT = 1 ]; then p=$FROM; else p="$FROM/$2"; fi
  [ -e "$p" ] || die "$1: no $p (run it first: bash scripts/run_study.sh $1 --out $FROM)"
  echo "${p%/}"
}
F=$OUT
mkdir -p "$F"
tables() { $PY scripts/figure_tables.py "$@"; }

fig_alliance() {
  local tr r
  tr=$(input alliance alliance-takeover.trace)
  $PY scripts/plot_alliance.py "$tr" --out "$F"
  if [ $DIRECT = 0 ]; then
    r=$(input alliance alliance-takeover.json)
    tables alliance "$r" --out "$F/alliance-takeover.md"
  else
    echo "figures.sh: alliance: no result document with a single trace: the table alliance-takeover.md is not written" >&2
  fi
}
fig_observers() {
  local s; s=$(input observers sweep-alliance-observers)
  $PY scripts/plot_sweep.py "$s/summary.json" --x observers --lines alliance.rho_s \
    --metric class_activations --logx --logy --out "$F" --name sweep-alliance-observers_class_activations
  tables observers "$s/summary.json" --out "$F/sweep-alliance-observers.md"
}
fig_tau_mac() {
  local s; s=$(input tau-mac sweep-alliance-tau-mac)
  $PY scripts/plot_sweep.py "$s/summary.json" --x observers --lines alliance.tau_s \
    --metric class_activations --logx --logy --out "$F" --name sweep-alliance-tau-mac_class_activations
  tables tau-mac "$s/summary.json" --out "$F/sweep-alliance-tau-mac.md"
}
fig_impatience() {
  local s; s=$(input impatience sweep-alliance-impatience)
  $PY scripts/plot_sweep.py "$s/summary.json" --x alliance.delta_slow_per_s --lines alliance.phi_s \
    --where alliance.psi_s=10 --metric class_activations --out "$F" --name sweep-alliance-impatience_class_activations
  $PY scripts/plot_sweep_map.py "$s/results.jsonl" --x alliance.delta_slow_per_s --y alliance.phi_s \
    --where alliance.psi_s=10 --metric takeover_time_s --out "$F" --name sweep-alliance-impatience_takeover_time_s_map
  tables impatience "$s/summary.json" --out "$F/sweep-alliance-impatience.md"
}
fig_tasks() {
  local s; s=$(input tasks sweep-alliance-tasks)
  $PY scripts/plot_sweep.py "$s/summary.json" --x fast_wait_s --lines failures \
    --where alliance.tau_s=5 --metric ratio_to_optimal --out "$F" --name sweep-alliance-tasks_ratio_to_optimal
  tables tasks "$s/summary.json" --out "$F/sweep-alliance-tasks.md"
}
fig_phold() {
  local s; s=$(input phold sweep-phold)
  $PY scripts/plot_sweep.py "$s/summary.json" --x lookahead_s --lines lps \
    --metric events_per_simulated_s --logy --out "$F" --name sweep-phold_events_per_simulated_s
}
fig_ishigami() {
  local s; s=$(input ishigami ishigami-sobol)
  $PY scripts/plot_sensitivity.py "$s/summary.json" --out "$F"
  tables ishigami "$s/summary.json" "$s/results.jsonl" --out "$F/ishigami-sobol.md"
}
fig_takeover_sobol() {
  local s tmp; s=$(input takeover-sobol alliance-takeover-sobol)
  tmp=$(mktemp -d)
  $PY scripts/plot_sensitivity.py "$s/summary.json" --metric takeover_time_s --metric overlap_s --out "$tmp"
  # The documents show the 50-observer grid point (g1).
  cp "$tmp"/alliance-takeover-sobol_sobol_{takeover_time_s,overlap_s}_g1.png "$F/"
  rm -rf "$tmp"
  tables takeover-sobol "$s/summary.json" "$s/results.jsonl" --out "$F/alliance-takeover-sobol.md"
}
fig_mission_sobol() {
  local s; s=$(input mission-sobol mission-sobol)
  $PY scripts/plot_sensitivity.py "$s/summary.json" --metric chain_time_s --out "$F"
  tables mission-sobol "$s/summary.json" "$s/results.jsonl" --out "$F/mission-sobol.md"
}
fig_climb_times() { local r; r=$(input climb-times climb-trials.json); $PY scripts/plot_climb.py times "$r" --out "$F"; }
fig_climb_lifts() { local t; t=$(input climb-lifts climb.trace); $PY scripts/plot_climb.py lifts "$t" --out "$F"; }
fig_mac() {
  local fr fd; fr=$(input mac sweep-mac-frame-n); fd=$(input mac sweep-mac-detection-n)
  $PY scripts/plot_mac.py --frame "$fr/results.jsonl" --detection "$fd/results.jsonl" --out "$F"
}
fig_docking() {
  local r; r=$(input docking docking-trials.json)
  $PY scripts/plot_docking.py "$r" --out "$F"
  tables docking "$r" --out "$F/docking-fig79.md"
}
# replay_page TRACE: the replay page of TRACE in a scratch folder (echoes its path).
replay_page() {
  [ -x "$G" ] || die "no gremlins binary at $G (gremlins replay draws the page; build first, or set GREMLINS_BIN)"
  local page; page="$(mktemp -d)/replay.html"
  "$G" replay "$1" -o "$page" >&2
  echo "$page"
}
fig_mission() {
  local tr page; tr=$(input mission mission.trace)
  $PY scripts/plot_alliance.py "$tr" --out "$F" --name mission
  page=$(replay_page "$tr")
  $PY scripts/replay_shot.py "$page" "$F/replay-mission.png"
  rm -rf "$(dirname "$page")"
}
fig_impatience_scale() {
  local s; s=$(input impatience-scale study-impatience-scale-quick)
  $PY scripts/study_impatience.py "$s" --figures "$F" --name impatience-scale >"$F/impatience-scale.md"
}
fig_ishigami_morris() {
  local s; s=$(input ishigami-morris ishigami-morris)
  $PY scripts/plot_sensitivity.py "$s/summary.json" --out "$F"
  tables ishigami-morris "$s/summary.json" --out "$F/ishigami-morris.md"
}
fig_climb_length() {
  local s; s=$(input climb-length study-climb-length)
  $PY scripts/plot_climb_length.py "$s" "$F"
}
fig_replay_scale() {
  local d; d=$(input replay-scale replay-scale)
  for n in 3 30 100; do cp "$d/replay-robots-$n.png" "$F/"; done
}
fig_election_scale() {
  local s; s=$(input election-scale study-election-scale)
  $PY scripts/plot_mac_scale.py "$s" "$F"
}
fig_detection_scale() {
  local s; s=$(input detection-scale study-detection-scale)
  $PY scripts/plot_mac_scale.py "$s" "$F"
}
fig_replay() {
  local page syn cl; syn=$(input replay synthetic.trace); cl=$(input replay climb.trace)
  page=$(replay_page "$syn")
  $PY scripts/replay_shot.py "$page" "$F/replay-synthetic.png" --t 500
  rm -rf "$(dirname "$page")"
  page=$(replay_page "$cl")
  $PY scripts/replay_shot.py "$page" "$F/replay-climb.png" --t 120
  rm -rf "$(dirname "$page")"
}

for n in "${names[@]}"; do
  echo "== $n" >&2
  "fig_${n//-/_}" >/dev/null
  for f in ${OUTPUTS[$n]}; do
    [ $DIRECT = 1 ] && [ "$n" = alliance ] && [ "$f" = alliance-takeover.md ] && continue
    [ -s "$F/$f" ] || { echo "figures.sh: $n did not write $F/$f" >&2; exit 1; }
  done
  echo "   $F/{${OUTPUTS[$n]// /,}}" >&2
done
if [ $DOCS = 1 ]; then
  $PY scripts/figure_tables.py sync
  $PY scripts/figure_tables.py check --expect $(all_outputs)
else
  echo "figures in $F (docs/figures untouched; --update-docs writes there)" >&2
fi
