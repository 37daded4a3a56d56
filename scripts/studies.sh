# The studies behind the figures, shared by scripts/run_study.sh (which runs them) and
# scripts/figures.sh (which plots them): NAMES in their run order, and RESULTS, what each
# NAME's study writes into a results folder (the names figures.sh reads from it).
NAMES=(alliance observers tau-mac impatience tasks phold ishigami ishigami-morris takeover-sobol mission-sobol
       climb-times climb-lifts mac docking mission replay impatience-scale climb-length replay-scale
       election-scale detection-scale)
# NAME -> what its study writes into RESULTS.
declare -A RESULTS=(
  [alliance]="alliance-takeover.trace alliance-takeover.json"
  [observers]="sweep-alliance-observers/"
  [tau-mac]="sweep-alliance-tau-mac/"
  [impatience]="sweep-alliance-impatience/"
  [tasks]="sweep-alliance-tasks/"
  [phold]="sweep-phold/"
  [ishigami]="ishigami-sobol/"
  [ishigami-morris]="ishigami-morris/"
  [takeover-sobol]="alliance-takeover-sobol/"
  [mission-sobol]="mission-sobol/"
  [climb-times]="climb-trials.json"
  [climb-lifts]="climb.trace"
  [mac]="sweep-mac-frame-n/ sweep-mac-detection-n/"
  [docking]="docking-trials.json"
  [mission]="mission.trace"
  [replay]="synthetic.trace climb.trace"
  [impatience-scale]="study-impatience-scale-quick/"
  [climb-length]="study-climb-length/"
  [replay-scale]="replay-scale/"
  [election-scale]="study-election-scale/"
  [detection-scale]="study-detection-scale/"
)
