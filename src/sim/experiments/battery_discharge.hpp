#pragma once
// Kind "battery-discharge": the NiMH pack model (robot/nimh_battery.hpp) discharged at a
// constant current, integrated by CVODE (charge drawn as the state, the cut-off voltage as
// a root function) against the closed form. metrics.max_rel_error is the largest of the
// relative terminal-voltage errors over the samples and the relative error of the time at
// which the terminal voltage reaches `cutoff_v`.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_battery_discharge_experiment();

}  // namespace gremlins::sim
