#!/usr/bin/env bash
# Regenerates the pictures in docs/figures, each from its own run (after a build):
#   bash scripts/figures.sh [NAME...]     (no NAME: all of them)
# NAME: alliance (7.7/7.8 from alliance-takeover), climb-times (7.11), climb-lifts,
# mac (frame period and detection latency against N), sweep-map, replay (screenshots),
# docking (7.9; needs the docking-trials kind), mission (7.4/7.5 and the replay; needs
# the mission kind), mission-sobol (Sobol' indices of the mission's chain_time_s: 8192
# runs, about 5 minutes on 2 cores). Matplotlib from Debian's /usr/bin/python3; runs go
# to out/figures.
set -euo pipefail
cd "$(dirname "$0")/.."
G=${GREMLINS_BIN:-build/apps/gremlins}
PY=/usr/bin/python3
F=docs/figures
O=out/figures
mkdir -p "$F" "$O"
[ -x "$G" ] || { echo "no gremlins binary at $G (build first, or set GREMLINS_BIN)" >&2; exit 2; }
has_kind() { "$G" describe "$1" >/dev/null 2>&1; }
exp_of_kind() {
  $PY - "$1" <<'PY'
import json, pathlib, sys
for p in sorted(pathlib.Path("experiments").glob("*.json")):
    try: d = json.loads(p.read_text())
    except ValueError: continue
    if isinstance(d, dict) and d.get("kind") == sys.argv[1]: print(p); break
PY
}

fig_alliance() {
  "$G" run experiments/alliance-takeover.json --trace "$O/takeover.trace" >/dev/null
  $PY scripts/plot_alliance.py "$O/takeover.trace" --out "$F"
}
fig_climb_times() {
  "$G" run experiments/climb-trials.json --out "$O/climb-trials.json"
  $PY scripts/plot_climb.py times "$O/climb-trials.json" --out "$F"
}
fig_climb_lifts() {
  "$G" run experiments/climb.json --trace "$O/climb.trace" >/dev/null
  $PY scripts/plot_climb.py lifts "$O/climb.trace" --out "$F"
}
fig_mac() {
  rm -rf "$O/sweep-mac-frame-n"
  "$G" sweep experiments/sweep-mac-frame-n.json --out "$O/sweep-mac-frame-n" --quiet
  rm -rf "$O/sweep-mac-detection-n"
  "$G" sweep experiments/sweep-mac-detection-n.json --out "$O/sweep-mac-detection-n" --quiet
  $PY scripts/plot_mac.py --frame "$O/sweep-mac-frame-n/results.jsonl" \
    --detection "$O/sweep-mac-detection-n/results.jsonl" --out "$F"
}
fig_sweep_map() {
  rm -rf "$O/sweep-alliance-impatience"
  "$G" sweep experiments/sweep-alliance-impatience.json --out "$O/sweep-alliance-impatience" --quiet
  $PY scripts/plot_sweep_map.py "$O/sweep-alliance-impatience/results.jsonl" \
    --x alliance.delta_slow_per_s --y alliance.phi_s --where alliance.psi_s=10 \
    --metric takeover_time_s --out "$F"
}
fig_replay() {
  $PY tests/replay/make_trace.py "$O/synthetic.trace" --robots 4 --duration 600
  "$G" replay "$O/synthetic.trace" -o "$O/synthetic.html"
  $PY scripts/replay_shot.py "$O/synthetic.html" "$F/replay-synthetic.png" --t 500
  "$G" run experiments/climb.json --trace "$O/climb.trace" >/dev/null
  "$G" replay "$O/climb.trace" -o "$O/climb.html"
  $PY scripts/replay_shot.py "$O/climb.html" "$F/replay-climb.png" --t 120
}
fig_docking() {
  has_kind docking-trials || { echo "docking: no docking-trials kind in this build; skipped" >&2; return 0; }
  "$G" run "$(exp_of_kind docking-trials)" --set trials=200 --seed 7 --out "$O/docking-trials.json"
  $PY scripts/plot_docking.py "$O/docking-trials.json" --out "$F"
}
fig_mission() {
  has_kind mission || { echo "mission: no mission kind in this build; skipped" >&2; return 0; }
  "$G" run "$(exp_of_kind mission)" --trace "$O/mission.trace" >/dev/null
  $PY scripts/plot_alliance.py "$O/mission.trace" --out "$F"
  "$G" replay "$O/mission.trace" -o "$O/mission.html"
  $PY scripts/replay_shot.py "$O/mission.html" "$F/replay-mission.png"
}

fig_mission_sobol() {
  rm -rf "$O/mission-sobol"
  "$G" sweep experiments/sweep-mission-sobol.json --jobs "${GREMLINS_JOBS:-2}" --out "$O/mission-sobol" --quiet
  $PY scripts/plot_sensitivity.py "$O/mission-sobol/summary.json" --metric chain_time_s --out "$F"
}

names=("$@")
[ ${#names[@]} -gt 0 ] || names=(alliance climb-times climb-lifts mac sweep-map replay docking mission mission-sobol)
for n in "${names[@]}"; do
  f="fig_${n//-/_}"
  declare -F "$f" >/dev/null || { echo "unknown figure '$n' (see the header of scripts/figures.sh)" >&2; exit 2; }
  echo "== $n" >&2
  "$f"
done
