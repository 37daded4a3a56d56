#pragma once
// Kind "motor-step": the DC gear motor model (robot/dc_motor.hpp) integrated by CVODE
// against its closed-form step response. A voltage step `voltage_v` with a constant output
// load torque is applied at t = 0 to a motor at rest; the response is sampled at
// `samples` geometrically spaced times from 10 us to `duration_s` (so both the electrical
// and the mechanical transient are seen). metrics.max_rel_error is the largest
// |numerical - exact| over all samples, per component divided by that component's largest
// |exact| value over the run.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_motor_step_experiment();

}  // namespace gremlins::sim
