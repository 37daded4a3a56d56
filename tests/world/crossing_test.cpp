#include "world/crossing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::world {
namespace {

TEST(Crossing, FindsTheFirstRootOfSeveralFunctions) {
  std::vector<double> a, b, c;
  auto eval = [](double t, std::vector<double>& out) {
    out = {std::sin(3 * t) + 0.5, 2.0 - t};  // first: sin(3t) = -0.5 at t = 7 pi / 18
  };
  const Crossing x = first_crossing(eval, 0.0, 5.0, 3.0, 1e-6, 1e-10, a, b, c);
  ASSERT_TRUE(x.found());
  EXPECT_EQ(x.index, 0);
  EXPECT_NEAR(x.t, 7 * M_PI / 18, 1e-9);
  EXPECT_LE(x.before, x.t);
}

TEST(Crossing, NoneWithinTheWindow) {
  std::vector<double> a, b, c;
  auto eval = [](double t, std::vector<double>& out) { out = {1.0 + t}; };
  EXPECT_FALSE(first_crossing(eval, 0.0, 5.0, 1.0, 1e-4, 1e-9, a, b, c).found());
}

}  // namespace
}  // namespace gremlins::world
