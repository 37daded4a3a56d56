#include "world/spatial_grid.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gremlins::world {
namespace {

TEST(SpatialGrid, QueriesEqualBruteForceOnRandomScenes) {
  std::mt19937_64 rng(11);
  for (int scene = 0; scene < 20; ++scene) {
    const double side = 1 + 30 * std::uniform_real_distribution<double>(0, 1)(rng);
    const int n = 1 + scene * 50;
    SpatialGrid g(side, 0.5, n);
    std::uniform_real_distribution<double> u(-0.2, side + 0.2);  // some anchors outside
    std::vector<Vec2> pts(n);
    for (int i = 0; i < n; ++i) g.set(i, pts[i] = {u(rng), u(rng)});
    // Move a third of them again (exercises cell changes).
    for (int i = 0; i < n; i += 3) g.set(i, pts[i] = {u(rng), u(rng)});
    std::vector<int> got;
    for (int q = 0; q < 50; ++q) {
      const Vec2 c{u(rng), u(rng)};
      const double r = std::uniform_real_distribution<double>(0, side / 3)(rng);
      g.query(c, r, got);
      std::vector<int> want;
      for (int i = 0; i < n; ++i)
        if (dot(pts[i] - c, pts[i] - c) <= r * r) want.push_back(i);
      ASSERT_EQ(got, want) << "scene " << scene << " query " << q;
    }
  }
}

}  // namespace
}  // namespace gremlins::world
