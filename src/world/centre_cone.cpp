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
    return {cone.half_angle - std::abs(off), dist, false, off};
  }
  const double beta = wrap_angle(std::atan2(d.y, d.x) - body.theta - axis);
  return {centre_half_angle(dist, cone) - std::abs(beta), dist, true, beta};
}

double centre_cone_safe_time(const CentreCone& c, const ConeShape& cone, double turn_rate,
                             double rel_speed, double beta_rate) {
  if (!c.regular) return 0;
  const double a = std::abs(c.margin);
  if (rel_speed <= 0 && beta_rate != 0 && !std::isnan(beta_rate)) {
    const double w = std::abs(beta_rate), b = std::abs(c.beta);
    const bool growing = c.beta * beta_rate > 0;
    if (c.margin > 0) return growing ? a / w : (2 * b + c.margin) / w;
    return growing ? (2 * std::numbers::pi - b - (b - a)) / w : a / w;
  }
  if (rel_speed <= 0)
    return turn_rate > 0 ? a / turn_rate : std::numeric_limits<double>::infinity();
  const double lo = 0.5 * (c.dist + cone.ring_radius);
  const double rate =
      turn_rate +
      rel_speed * (1 / lo + cone.q / (lo * std::sqrt(std::max(lo * lo - cone.q * cone.q, 0.0))));
  double t = a / rate;
  // Turning dominates the line of sight's own rotation: beta keeps the sign of its rate for
  // the whole step, and a margin moving away from 0 has to go round before it returns.
  const double w = std::isnan(beta_rate) ? 0 : std::abs(beta_rate);
  if (w > rel_speed / lo) {
    const double wmax = w + rel_speed / lo, b = std::abs(c.beta);
    const bool growing = c.beta * beta_rate > 0;
    if (c.margin > 0 && !growing) t = std::max(t, (b + centre_half_angle(lo, cone)) / wmax);
    if (c.margin <= 0 && growing)
      t = std::max(t, (2 * std::numbers::pi - b - cone.half_angle) / wmax);
  }
  return std::min(t, (c.dist - lo) / rel_speed);
}

}  // namespace gremlins::world
