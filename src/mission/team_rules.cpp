#include "mission/team_rules.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::mission {

namespace {
constexpr double kPackQAh = 0.377;      // the default pack's capacity (350 mAh cells)
constexpr double kPackB = 42.86;        // its exponential-zone rate [1/Ah]
constexpr double kPackR = 0.0854;       // its internal resistance per cell [ohm]
constexpr double kElectronicsA = 0.12;  // drawn whenever a robot is on
}  // namespace

TeamSettings team_settings(std::int64_t robots) {
  const double n = static_cast<double>(robots);
  TeamSettings t;
  t.duration_per_robot_s = 150.0 + 3.0 * n;
  const double q = 4 * kElectronicsA * n * t.duration_per_robot_s / 3600.0;
  t.pack_multiple = std::max(1, static_cast<int>(std::ceil(q / kPackQAh)));
  t.capacity_ah = kPackQAh * t.pack_multiple;
  t.exp_rate_per_ah = kPackB / t.pack_multiple;
  t.resistance_ohm = kPackR / t.pack_multiple;
  if (robots > 5) {
    t.initial_dod = 0.0;
    t.gait = "wave-" + std::to_string(robots);
    t.climb_max_time_s = 100000.0;
  }
  if (robots >= 10) t.wait_lane_m = 0.5;
  if (robots >= 30) t.prediction_horizon_s = 0.5;
  return t;
}

}  // namespace gremlins::mission
