#include "world/footprint.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gremlins::world {
namespace {

// Brute-force distance between two quads' outlines by dense sampling (for disjoint quads).
double sampled_distance(const Quad& a, const Quad& b) {
  double d = 1e9;
  const int n = 400;
  for (int i = 0; i < 4; ++i)
    for (int s = 0; s <= n; ++s) {
      const Vec2 p = a.v[i] + (a.v[(i + 1) % 4] - a.v[i]) * (double(s) / n);
      for (int j = 0; j < 4; ++j)
        d = std::min(d, point_segment_distance(p, b.v[j], b.v[(j + 1) % 4]));
    }
  return d;
}

TEST(Footprint, QuadCornersAndSwitchPoints) {
  const Footprint fp;
  const Quad q = fp.quad({{1, 1}, 0});
  EXPECT_DOUBLE_EQ(q.v[1].x, 1.06);  // front-right
  EXPECT_DOUBLE_EQ(q.v[1].y, 0.95);
  EXPECT_DOUBLE_EQ(fp.front_left_switch().y, 0.03);
  EXPECT_DOUBLE_EQ(fp.params().pitch_m(), 0.10);
}

TEST(Footprint, SignedDistanceOfSeparatedQuadsIsEuclidean) {
  const Footprint fp;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3), a(-3.2, 3.2);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    const Quad qa = fp.quad({{0, 0}, a(rng)}), qb = fp.quad({{u(rng), u(rng)}, a(rng)});
    const double d = signed_distance(qa, qb);
    if (d <= 0) continue;
    EXPECT_NEAR(d, sampled_distance(qa, qb), 2e-4);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Footprint, OverlapIsNegativeAndSymmetric) {
  const Footprint fp;
  const Quad qa = fp.quad({{0, 0}, 0}), qb = fp.quad({{0.11, 0}, 0});
  EXPECT_NEAR(signed_distance(qa, qb), -0.01, 1e-12);
  EXPECT_NEAR(signed_distance(qb, qa), -0.01, 1e-12);
  EXPECT_NEAR(signed_distance(fp.quad({{0.125, 0}, 0}), qa), 0.005, 1e-12);
}

TEST(Footprint, PointAndSegmentDistances) {
  const Footprint fp;
  const Quad q = fp.quad({{0, 0}, 0});
  EXPECT_NEAR(signed_distance(Vec2{0.10, 0}, q), 0.04, 1e-12);
  EXPECT_NEAR(signed_distance(Vec2{0.05, 0}, q), -0.01, 1e-12);
  EXPECT_NEAR(signed_distance(Vec2{-1, 0.08}, Vec2{1, 0.08}, q), 0.03, 1e-12);
  EXPECT_LT(signed_distance(Vec2{-1, 0.0}, Vec2{1, 0.0}, q), 0);  // a beam through the body
  EXPECT_LT(signed_distance(Vec2{-1, -1}, Vec2{1, 1}, q), 0);     // diagonally through it
}

}  // namespace
}  // namespace gremlins::world
