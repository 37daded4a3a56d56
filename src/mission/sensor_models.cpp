#include "mission/sensor_models.hpp"

#include <algorithm>
#include <random>

namespace gremlins::mission {

std::uint8_t latch_receivers(std::uint8_t seen, double window, const robot::IrNoiseParams& np,
                             des::Engine& rng) {
  const double intervals = std::max(1.0, std::floor(window / np.detection_interval_s));
  const double p_all_missed = std::pow(np.miss_probability, intervals);
  const double p_false = 1 - std::exp(-np.false_rate_per_s * window);
  std::uniform_real_distribution<double> u(0, 1);
  std::uint8_t v = 0;
  for (int r = 0; r < robot::IrLatch::kReceivers; ++r) {
    const double miss = u(rng), fake = u(rng);  // two draws per receiver and read
    const bool detected = ((seen >> r) & 1) && miss >= p_all_missed;
    if (detected || fake < p_false) v = static_cast<std::uint8_t>(v | (1u << r));
  }
  return v;
}

behavior::RelativePose estimate_leader(const world::Pose& me, const world::Pose& lp,
                                       double position_sd_m, double heading_sd_rad,
                                       des::Engine& rng) {
  const double dx = lp.p.x - me.p.x, dy = lp.p.y - me.p.y;
  const double c = std::cos(me.theta), s = std::sin(me.theta);
  std::normal_distribution<double> pos(0, position_sd_m), head(0, heading_sd_rad);
  behavior::RelativePose r;
  r.x = c * dx + s * dy + pos(rng);
  r.y = -s * dx + c * dy + pos(rng);
  r.theta = wrap_angle(lp.theta - me.theta + head(rng));
  return r;
}

}  // namespace gremlins::mission
