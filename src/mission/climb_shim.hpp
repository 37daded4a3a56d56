#pragma once
// Temporary: the climbing trial until it moves into this layer.
#include "sim/climb_trial.hpp"
namespace gremlins::mission {
using sim::ClimbParams;
using sim::ClimbResult;
using sim::ClimbTrial;
using sim::TraceSample;
}  // namespace gremlins::mission
