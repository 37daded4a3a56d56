#pragma once
// The rigid footprint of one Gremlin at a pose, and the signed distances the contact and
// occlusion models need (thesis 6.2; dimensions in world_params.hpp).
//
// Shapes are convex polygons (a rectangle for the body, a segment for a beam, a point for
// a switch). signed_distance is the Euclidean distance between two disjoint shapes, and
// minus the smallest separating-axis overlap when they intersect (so it is continuous
// through 0 and its rate of change is bounded by the shapes' relative point speeds).

#include <array>
#include <span>

#include "world/geometry.hpp"
#include "world/world_params.hpp"

namespace gremlins::world {

struct Quad {
  std::array<Vec2, 4> v;  // counter-clockwise: rear-right, front-right, front-left, rear-left
};

// Signed distance between convex polygons given counter-clockwise (1 vertex = a point,
// 2 vertices = a segment).
double signed_distance(std::span<const Vec2> a, std::span<const Vec2> b);
inline double signed_distance(const Quad& a, const Quad& b) {
  return signed_distance(a.v, b.v);
}
double signed_distance(Vec2 p, const Quad& q);
double signed_distance(Vec2 a, Vec2 b, const Quad& q);

// Body-frame points of the footprint.
class Footprint {
 public:
  explicit Footprint(FootprintParams p = {}) : p_(p) {}
  const FootprintParams& params() const { return p_; }
  Quad quad(const Pose& pose) const;
  // The same corners from the pose's frame (Frame(pose) gives quad(pose) exactly).
  Quad quad(const Frame& f) const;
  // Front-plate bumper switches (port = left, starboard = right) and the base-tier stair
  // switch (centre of the front edge).
  Vec2 front_left_switch() const { return {p_.length_m / 2, p_.front_switch_offset_m}; }
  Vec2 front_right_switch() const { return {p_.length_m / 2, -p_.front_switch_offset_m}; }
  Vec2 stair_switch() const { return {p_.length_m / 2, 0}; }
  Vec2 front_centre() const { return {p_.length_m / 2, 0}; }
  Vec2 rear_centre() const { return {-p_.length_m / 2, 0}; }

 private:
  FootprintParams p_;
};

}  // namespace gremlins::world
