#include "world/crossing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gremlins::world {
namespace {

TEST(Crossing, FindsTheFirstRootOfSeveralFunctions) {
  std::vector<double> a, b, c, d;
  auto eval = [](double t, std::vector<double>& out, std::vector<double>& safe) {
    out = {std::sin(3 * t) + 0.5, 2.0 - t};  // first: sin(3t) = -0.5 at t = 7 pi / 18
    safe = {safe_time(out[0], 3.0), safe_time(out[1], 1.0)};
  };
  const Crossing x = first_crossing(eval, 0.0, 5.0, 1e-6, 1e-10, a, b, c, d);
  ASSERT_TRUE(x.found());
  EXPECT_EQ(x.index, 0);
  EXPECT_NEAR(x.t, 7 * std::numbers::pi / 18, 1e-9);
  EXPECT_LE(x.before, x.t);
}

TEST(Crossing, NoneWithinTheWindow) {
  std::vector<double> a, b, c, d;
  auto eval = [](double t, std::vector<double>& out, std::vector<double>& safe) {
    out = {1.0 + t};
    safe = {safe_time(out[0], 1.0)};
  };
  EXPECT_FALSE(first_crossing(eval, 0.0, 5.0, 1e-4, 1e-9, a, b, c, d).found());
}

TEST(Crossing, SafeMinAndMaxBoundTheSignChange) {
  SafeMin m;
  m.add(0.5, 1.0);
  m.add(0.2, 4.0);
  EXPECT_DOUBLE_EQ(m.value, 0.2);
  EXPECT_DOUBLE_EQ(m.safe(), 1.0);  // the first term to reach 0
  m.add(-0.1, 0.3);
  m.add(-0.4, 2.0);
  EXPECT_DOUBLE_EQ(m.safe(), 2.0);  // every negative term must turn
  SafeMax x;
  x.add(-0.3, 0.7);
  x.add(-0.1, 0.2);
  EXPECT_DOUBLE_EQ(x.safe(), 0.2);  // the first to turn positive
  x.add(0.4, 1.5);
  x.add(0.1, 0.5);
  x.add_dominated(0.01);
  EXPECT_DOUBLE_EQ(x.safe(), 1.5);  // every positive term must fall
}

}  // namespace
}  // namespace gremlins::world
