#pragma once
// Plane geometry of the docking world: vectors, poses and the few primitives every world
// model uses. Units: metres and radians; angles counter-clockwise from the +x axis.
// The world frame has +x pointing at the staircase (the first riser is the arena's +x
// wall) and +y to the left of a robot facing the stairs (see docs/world.md).

#include <cmath>
#include <numbers>

namespace gremlins::world {

struct Vec2 {
  double x = 0;
  double y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2 operator-() const { return {-x, -y}; }
};

inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
inline Vec2 rotate(Vec2 a, double th) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
inline Vec2 unit(double th) {
  return {std::cos(th), std::sin(th)};
}

// Angle wrapped into (-pi, pi]. Within (-3 pi, 3 pi) one exact addition (Sterbenz) gives
// the same result as the remainder.
inline double wrap_angle(double a) {
  constexpr double pi = std::numbers::pi, two_pi = 2 * std::numbers::pi;
  if (a > -3 * pi && a < 3 * pi) {
    if (a > pi) return a - two_pi;
    if (a <= -pi) return a + two_pi;
    return a;
  }
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

// Position and heading of a body frame (x forward, y to the left) in the world frame.
struct Pose {
  Vec2 p{};
  double theta = 0;
  // A point given in this body's frame, in the world frame.
  Vec2 to_world(Vec2 local) const { return p + rotate(local, theta); }
  // A world point in this body's frame.
  Vec2 to_local(Vec2 world) const { return rotate(world - p, -theta); }
  // A direction given in this body's frame, in the world frame.
  Vec2 dir_world(double local_angle) const { return unit(theta + local_angle); }
};

// A pose with its rotation evaluated once, for transforming many points.
struct Frame {
  Vec2 p{};
  double c = 1, s = 0;
  explicit Frame(const Pose& q) : p(q.p), c(std::cos(q.theta)), s(std::sin(q.theta)) {}
  Frame() = default;
  Vec2 rot(Vec2 a) const { return {c * a.x - s * a.y, s * a.x + c * a.y}; }
  Vec2 to_world(Vec2 local) const { return p + rot(local); }
};

// `child` given in `parent`'s frame, in the world frame.
inline Pose compose(const Pose& parent, const Pose& child) {
  return {parent.to_world(child.p), wrap_angle(parent.theta + child.theta)};
}
// `world_pose` expressed in `parent`'s frame (inverse of compose).
inline Pose relative(const Pose& parent, const Pose& world_pose) {
  return {parent.to_local(world_pose.p), wrap_angle(world_pose.theta - parent.theta)};
}

// Distance from point p to the segment [a, b].
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double s = len2 > 0 ? dot(p - a, ab) / len2 : 0;
  s = s < 0 ? 0 : (s > 1 ? 1 : s);
  return norm(p - (a + ab * s));
}

// Whether the closed segments [a, b] and [c, d] intersect.
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// Distance between the segments [a, b] and [c, d] (0 if they intersect).
double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

}  // namespace gremlins::world
