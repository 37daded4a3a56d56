#pragma once
// The mission's sensor noise, as pure functions of the geometry and a random engine.
//
// IR receivers (latch_receivers): the CPLD latch over the window since the last read
// (robot::IrLatch's noise, world group "ir_noise"), with the geometry sampled at the read
// standing for the whole window: a receiver that sees an LED is latched unless every
// detection interval of the window missed (miss_probability per interval); any receiver
// may be latched by a false detection (Poisson, false_rate_per_s). Two draws per
// receiver and read, in receiver order. Simplification: a beam that appears and vanishes
// between two reads is not seen, one seen at the read counts for the window.
//
// Leader estimate (estimate_leader): the leader's pose in the robot's frame from the true
// poses, with Gaussian noise on each coordinate (position_sd_m on x and y, heading_sd_rad
// on the heading), drawn x, y, heading.

#include <cmath>
#include <cstdint>
#include <numbers>

#include "behavior/mission_sensors.hpp"
#include "des/random_streams.hpp"
#include "robot/ir_latch.hpp"
#include "world/geometry.hpp"

namespace gremlins::mission {

// The angle in (-pi, pi].
inline double wrap_angle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// The latched receivers (bit r: receiver r) for `seen`, the receivers that see an LED at
// the read, over a window of window_s seconds.
std::uint8_t latch_receivers(std::uint8_t seen, double window_s, const robot::IrNoiseParams& np,
                             des::Engine& rng);

behavior::RelativePose estimate_leader(const world::Pose& me, const world::Pose& leader,
                                       double position_sd_m, double heading_sd_rad,
                                       des::Engine& rng);

}  // namespace gremlins::mission
