#include "world/motion_segment.hpp"

#include <cmath>

namespace gremlins::world {

Pose MotionSegment::pose_at(double t) const {
  if (!moving()) return {start.p, wrap_angle(start.theta)};  // at rest: no trigonometry
  const double s = t - t0;
  const double th0 = start.theta;
  const double dth = omega * s;
  // The chord of the arc, 2 (v / omega) sin(dth / 2) along th0 + dth / 2, written with
  // sinc so that it is exact and well-conditioned for every omega, 0 included.
  const double x = dth / 2;
  const double sinc = std::abs(x) < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x;
  return {start.p + unit(th0 + x) * (v * s * sinc), wrap_angle(th0 + dth)};
}

Vec2 MotionSegment::point_velocity(double t, Vec2 local) const {
  const Pose q = pose_at(t);
  const Vec2 r = rotate(local, q.theta);
  return unit(q.theta) * v + Vec2{-r.y, r.x} * omega;
}

double MotionSegment::speed_bound(double radius) const {
  return std::abs(v) + std::abs(omega) * radius;
}

}  // namespace gremlins::world
