#include "world/centre_cone.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::world {

ConeShape::ConeShape(double half, double ring)
    : half_angle(half), ring_radius(ring), q(ring * std::sin(half)) {}

double centre_half_angle(double dist, const ConeShape& cone) {
  return cone.half_angle - std::asin(cone.q / dist);
}

CentreCone centre_cone(const Pose& body, double axis, const ConeShape& cone, Vec2 p) {
  const Vec2 d = p - body.p;
  const double dist = norm(d);
  if (!(dist > cone.ring_radius)) {
    const Vec2 e = body.to_world(unit(axis) * cone.ring_radius);
    const Vec2 de = p - e;
    const double off = wrap_angle(std::atan2(de.y, de.x) - body.theta - axis);
    return {cone.half_angle - std::abs(off), dist, false};
  }
  const double beta = wrap_angle(std::atan2(d.y, d.x) - body.theta - axis);
  return {centre_half_angle(dist, cone) - std::abs(beta), dist, true};
}

double centre_cone_safe_time(const CentreCone& c, const ConeShape& cone, double turn_rate,
                             double rel_speed) {
  if (!c.regular) return 0;
  const double a = std::abs(c.margin);
  if (rel_speed <= 0)
    return turn_rate > 0 ? a / turn_rate : std::numeric_limits<double>::infinity();
  const double lo = 0.5 * (c.dist + cone.ring_radius);
  const double rate =
      turn_rate +
      rel_speed * (1 / lo + cone.q / (lo * std::sqrt(std::max(lo * lo - cone.q * cone.q, 0.0))));
  return std::min(a / rate, (c.dist - lo) / rel_speed);
}

}  // namespace gremlins::world
