#!/usr/bin/env bash
# Runs the example mission sweep (delta_slow x robots) and plots docking time, failed
# attempts and takeovers against delta_slow, one line per team size.
#   bash scripts/plot_mission_sweep.sh [OUT_DIR]   (default out/sweep-mission-delta-slow)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sweep-mission-delta-slow}
./build/apps/gremlins sweep experiments/sweep-mission-delta-slow.json --out "$out"
/usr/bin/python3 scripts/plot_sweep.py "$out/summary.json" --x alliance.delta_slow_per_s \
  --lines robots --metric docking_time_s --metric failed_attempts --metric takeovers \
  --metric chain_time_s --out "$out/figures"
ls "$out/figures"
