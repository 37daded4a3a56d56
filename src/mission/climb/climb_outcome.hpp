#pragma once
// The classification of a climbing trial that the gait executor stopped (the outcome
// classes and mechanisms listed in climb_trial.hpp), from the causes present in the
// model, never by elimination. Used by the trial (climb_trial.cpp) only.

#include <span>
#include <string>
#include <vector>

#include "behavior/gait_executor.hpp"
#include "mission/climb/climb_trial.hpp"
#include "robot/chain_plant.hpp"

namespace gremlins::mission::climb_detail {

// As ClimbResult's fields of the same names.
struct Outcome {
  ClimbOutcome outcome;
  std::string mechanism;
  std::string cause;
  int robot = 0;  // the robot (1-based) where the cause is, 0 for the chain as a whole
};

// What the classification reads of the chain when it stopped.
struct StoppedChain {
  const robot::ChainPlant& plant;  // its mode: commands, levels, contacts
  std::span<const double> y;       // the plant state, synchronised
  // Per robot (0-based), the injected faults that struck: jammed 1 = lift jam, 2 = shaft
  // coupling (0: none); opto_missed the direction (+1, -1) of the move whose opto missed;
  // stuck 1 = the stair switch is stuck.
  const std::vector<int>& jammed;
  const std::vector<int>& opto_missed;
  const std::vector<int>& stuck;
  double lift_timeout_s;  // the lift watchdog of the state that stopped (as armed)
};

Outcome classify_stop(behavior::GaitExecutor::Stop why, const StoppedChain& c);

// v with two decimals, as the causes print numbers.
std::string fixed2(double v);

}  // namespace gremlins::mission::climb_detail
