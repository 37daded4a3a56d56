#pragma once
// A uniform grid over the arena for neighbour queries (DESIGN.md: "a spatial grid keeps
// line-of-sight and beam queries local"). Each id sits in the cell of its anchor point;
// points outside the grid are clamped into the border cells. A query returns every id
// whose anchor lies within a radius of a centre, in increasing id order, exactly as a
// brute-force scan would (tests/world/spatial_grid_test.cpp).

#include <vector>

#include "world/geometry.hpp"

namespace gremlins::world {

class SpatialGrid {
 public:
  // A grid covering [0, side]^2 with square cells of about `cell` metres.
  SpatialGrid(double side, double cell, int ids);
  void set(int id, Vec2 anchor);
  Vec2 anchor(int id) const { return anchor_[id]; }
  // Ids with |anchor - c| <= r, ascending; `out` is cleared first.
  void query(Vec2 c, double r, std::vector<int>& out) const;
  // Whether query(c, r) would return `id` (the same tests, for one id).
  bool returns(int id, Vec2 c, double r) const;
  int cells_per_side() const { return n_; }

 private:
  int cell_of(double x) const;
  int n_;
  double cell_;
  std::vector<std::vector<int>> cells_;
  std::vector<Vec2> anchor_;
  std::vector<int> cell_index_;
};

}  // namespace gremlins::world
