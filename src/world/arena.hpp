#pragma once
// The mission area of thesis 7.1 with its walls and the first riser of the staircase
// (src/world/staircase.hpp is the side view of the same flight). Plan view: the arena is
// [0, side] x [0, side]; the +x wall holds the first riser over |y - side/2| <=
// stairs_width/2. All four edges are walls: a footprint that reaches one stops there.

#include "world/footprint.hpp"
#include "world/world_params.hpp"

namespace gremlins::world {

class Arena {
 public:
  // The side: arena_side_m (world_params.hpp), with the footprint's docked pitch.
  Arena(ArenaParams p, int robots, double chain_pitch_m);
  double side() const { return side_; }
  const ArenaParams& params() const { return p_; }
  // Signed distance of a point or footprint from the nearest wall (negative outside).
  double wall_distance(Vec2 p) const;
  double wall_distance(const Quad& q) const;
  // Signed distance of a point from the riser face (x = side within the riser's width;
  // the Euclidean distance to the riser segment otherwise; negative past the face).
  double riser_distance(Vec2 p) const;
  // End points of the riser segment.
  Vec2 riser_a() const { return {side_, (side_ - p_.stairs_width_m) / 2}; }
  Vec2 riser_b() const { return {side_, (side_ + p_.stairs_width_m) / 2}; }
  // Whether the wall point nearest to p lies on the riser.
  bool on_riser(Vec2 p) const;

 private:
  ArenaParams p_;
  double side_;
};

}  // namespace gremlins::world
