#include "world/arena.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::world {

double arena_side_m(const ArenaParams& p, int robots, double chain_pitch_m) {
  const double density = std::max(p.side_m, std::sqrt(robots * p.area_per_robot_m2));
  if (p.chain_margin_m < 0) return density;
  return std::max(density, robots * chain_pitch_m + p.chain_margin_m);
}

Arena::Arena(ArenaParams p, int robots, double chain_pitch_m)
    : p_(p), side_(arena_side_m(p, robots, chain_pitch_m)) {}

double Arena::wall_distance(Vec2 p) const {
  return std::min({p.x, side_ - p.x, p.y, side_ - p.y});
}

double Arena::wall_distance(const Quad& q) const {
  double d = wall_distance(q.v[0]);
  for (int i = 1; i < 4; ++i) d = std::min(d, wall_distance(q.v[i]));
  return d;
}

double Arena::riser_distance(Vec2 p) const {
  const Vec2 a = riser_a(), b = riser_b();
  if (p.y >= a.y && p.y <= b.y) return side_ - p.x;
  const double d = point_segment_distance(p, a, b);
  return p.x > side_ ? -d : d;
}

bool Arena::on_riser(Vec2 p) const {
  const double dx = side_ - p.x;
  const double others = std::min({p.x, p.y, side_ - p.y});
  return dx <= others && p.y >= riser_a().y && p.y <= riser_b().y;
}

}  // namespace gremlins::world
