#pragma once
// The climbing trial's types under the names sim has always used for them: the trial
// itself is in the mission layer (mission/climb/climb_trial.hpp), the robot body in the
// robot layer (robot/body.hpp). Kept so the schemas and experiments read as before; new
// code names the layers.

#include "mission/climb/climb_trial.hpp"
#include "robot/body.hpp"

namespace gremlins::sim {

using mission::ClimbParams;
using mission::ClimbResult;
using mission::ClimbTrial;
using mission::FaultParams;
using mission::GaitStep;
using mission::PlantEvent;
using mission::PlantSegment;
using mission::run_climb_trial;
using mission::TraceSample;
using robot::BodyParams;
using robot::VariationParams;

}  // namespace gremlins::sim
