#include "world/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gremlins::world {

double FootprintParams::radius_m() const {
  return std::hypot(length_m / 2, width_m / 2);
}

namespace {

// Largest separation of b from a along a's outward edge normals (-inf if a has no edges).
double max_separation(std::span<const Vec2> a, std::span<const Vec2> b) {
  double best = -std::numeric_limits<double>::infinity();
  const std::size_t n = a.size();
  if (n < 2) return best;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = a[(i + 1) % n] - a[i];
    const double len = norm(e);
    if (len == 0) continue;
    const Vec2 nrm{e.y / len, -e.x / len};
    double s = std::numeric_limits<double>::infinity();
    for (const Vec2& q : b) s = std::min(s, dot(q - a[i], nrm));
    best = std::max(best, s);
    if (n == 2) break;  // a segment: its two edges are the same line; handle the flip below
  }
  if (n == 2) {
    const Vec2 e = a[1] - a[0];
    const double len = norm(e);
    if (len > 0) {
      const Vec2 nrm{-e.y / len, e.x / len};
      double s = std::numeric_limits<double>::infinity();
      for (const Vec2& q : b) s = std::min(s, dot(q - a[0], nrm));
      best = std::max(best, s);
    }
  }
  return best;
}

// The squared length that norm() takes the root of.
inline double norm2(Vec2 v) {
  return v.x * v.x + v.y * v.y;
}

// The smallest point-to-edge distance of the boundaries. It is the minimum of the
// distances of point_segment_distance(), computed as the root of the minimum of their
// squares (the same arithmetic up to the root): sqrt is monotone, so the root of the
// smallest square is exactly the smallest root, with one root instead of one per pair.
double boundary_distance(std::span<const Vec2> a, std::span<const Vec2> b) {
  double d2 = std::numeric_limits<double>::infinity();
  auto edges = [&](std::span<const Vec2> poly, std::span<const Vec2> pts) {
    const std::size_t n = poly.size();
    if (n == 1) {
      for (const Vec2& q : pts) d2 = std::min(d2, norm2(q - poly[0]));
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p0 = poly[i];
      const Vec2 ab = poly[(i + 1) % n] - p0;
      const double len2 = dot(ab, ab);
      for (const Vec2& q : pts) {
        double s = len2 > 0 ? dot(q - p0, ab) / len2 : 0;
        s = s < 0 ? 0 : (s > 1 ? 1 : s);
        d2 = std::min(d2, norm2(q - (p0 + ab * s)));
      }
    }
  };
  edges(a, b);
  edges(b, a);
  return std::sqrt(d2);
}

}  // namespace

double signed_distance(std::span<const Vec2> a, std::span<const Vec2> b) {
  const double sep = std::max(max_separation(a, b), max_separation(b, a));
  return sep > 0 ? boundary_distance(a, b) : sep;
}

double signed_distance(Vec2 p, const Quad& q) {
  const Vec2 pt[1] = {p};
  return signed_distance(std::span<const Vec2>(pt), std::span<const Vec2>(q.v));
}

double signed_distance(Vec2 a, Vec2 b, const Quad& q) {
  const Vec2 seg[2] = {a, b};
  return signed_distance(std::span<const Vec2>(seg), std::span<const Vec2>(q.v));
}

Quad Footprint::quad(const Pose& pose) const {
  return quad(Frame(pose));
}

Quad Footprint::quad(const Frame& f) const {
  const double hl = p_.length_m / 2, hw = p_.width_m / 2;
  return {
      {f.to_world({-hl, -hw}), f.to_world({hl, -hw}), f.to_world({hl, hw}), f.to_world({-hl, hw})}};
}

}  // namespace gremlins::world
