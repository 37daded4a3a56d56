#include "world/spatial_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace gremlins::world {

SpatialGrid::SpatialGrid(double side, double cell, int ids)
    : n_(std::max(1, static_cast<int>(std::ceil(side / cell)))),
      cell_(side / n_),
      cells_(static_cast<std::size_t>(n_) * n_),
      anchor_(ids),
      cell_index_(ids, -1) {
  assert(side > 0 && cell > 0 && ids >= 0);
}

int SpatialGrid::cell_of(double x) const {
  const double c = std::floor(x / cell_);
  return c < 0 ? 0 : (c >= n_ ? n_ - 1 : static_cast<int>(c));
}

void SpatialGrid::set(int id, Vec2 a) {
  const int ci = cell_of(a.y) * n_ + cell_of(a.x);
  anchor_[id] = a;
  if (ci == cell_index_[id]) return;
  if (cell_index_[id] >= 0) {
    auto& old = cells_[cell_index_[id]];
    old.erase(std::find(old.begin(), old.end(), id));
  }
  cells_[ci].push_back(id);
  cell_index_[id] = ci;
}

void SpatialGrid::query(Vec2 c, double r, std::vector<int>& out) const {
  out.clear();
  const int x0 = cell_of(c.x - r), x1 = cell_of(c.x + r);
  const int y0 = cell_of(c.y - r), y1 = cell_of(c.y + r);
  const double r2 = r * r;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int id : cells_[y * n_ + x]) {
        const Vec2 d = anchor_[id] - c;
        if (dot(d, d) <= r2) out.push_back(id);
      }
  std::sort(out.begin(), out.end());
}

bool SpatialGrid::returns(int id, Vec2 c, double r) const {
  const int ci = cell_index_[id];
  if (ci < 0) return false;
  const int x = ci % n_, y = ci / n_;
  if (x < cell_of(c.x - r) || x > cell_of(c.x + r) || y < cell_of(c.y - r) || y > cell_of(c.y + r))
    return false;
  const Vec2 d = anchor_[id] - c;
  return dot(d, d) <= r * r;
}

}  // namespace gremlins::world
