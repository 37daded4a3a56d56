#pragma once
// Kind "frame": a steady team (warm start) runs for duration_s. Metrics: frame_period_s
// (distribution) against the prediction from slot airtimes, channel_utilisation (on-air
// time of all packets / duration), board_age_s (at every frame start, for every robot and
// every peer, the age of the robot's copy of the peer's sign-board), board_delivery_ratio
// (copies received / (boards sent x (N - 1))), false_removals. timing.real_time_factor is
// the performance figure of the MAC over the bit-level PHY.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_frame_experiment();

}  // namespace gremlins::sim
