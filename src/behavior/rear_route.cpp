#include "behavior/rear_route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace gremlins::behavior {

std::vector<RouteLeg> rear_route(const RelativePose& est, double standoff_m, double clearance_m,
                                 int side) {
  // Leader frame L: origin at the leader's centre, x along its heading.
  const double c = std::cos(est.theta), s = std::sin(est.theta);
  auto to_robot = [&](double lx, double ly) {
    return std::pair{est.x + c * lx - s * ly, est.y + s * lx + c * ly};
  };
  auto wrap = [](double a) { return std::remainder(a, 2 * std::numbers::pi); };
  // The robot in L.
  const double rx = -(c * est.x + s * est.y), ry = -(-s * est.x + c * est.y);
  const double back = -standoff_m;
  const double k = side > 0 ? 1.0 : side < 0 ? -1.0 : (ry >= 0 ? 1.0 : -1.0);
  std::vector<std::pair<double, double>> pts;
  if (rx > back + 0.05) {
    if (std::abs(ry) < clearance_m) pts.push_back(to_robot(std::max(rx, back), k * clearance_m));
    pts.push_back(to_robot(back, k * clearance_m));
  }
  pts.push_back(to_robot(back, 0));
  std::vector<RouteLeg> legs;
  double px = 0, py = 0, heading = 0;
  for (const auto& [wx, wy] : pts) {
    const double dx = wx - px, dy = wy - py, d = std::hypot(dx, dy);
    if (d < 1e-3) continue;
    const double bearing = std::atan2(dy, dx);
    legs.push_back({true, wrap(bearing - heading)});
    legs.push_back({false, d});
    heading = bearing;
    px = wx;
    py = wy;
  }
  legs.push_back({true, wrap(est.theta - heading)});
  return legs;
}

}  // namespace gremlins::behavior
