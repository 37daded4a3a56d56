#pragma once
// Kind "failure-detection": a steady team (warm start: robot 0 leads, all others are
// members) in which, `trials` times, a victim fails at a random instant: a random
// follower (victim = "follower") or the leader ("leader"). Detection: the leader removes
// the dead follower / a new leader starts running frames. The victim is then revived,
// the team re-forms, and the next trial starts after two frames plus U(0, F).
// Metrics: detection_latency_s and frame_period_s (distributions), the predictions from
// slot airtimes (predicted_*), reform_time_s (leader victim: until formed again),
// false_removals and false_removals_per_robot_hour (members removed while alive, from bit
// errors), false_leader_losses.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_failure_detection_experiment();

}  // namespace gremlins::sim
