#pragma once
// Kind "climb": one stair-climbing trial (mission/climb/climb_trial.hpp) with a trace of
// the lift heights, currents, bus voltages and gait state, and the list of plant and gait
// events.
// With randomize = false (the default) every robot has the distributions' mean constants
// and no hazard fires: the nominal climb. With randomize = true the trial is drawn from
// (seed, run) exactly like trial 0 of "climb-trials".

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_climb_experiment();

}  // namespace gremlins::sim
