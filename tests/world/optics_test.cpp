#include "world/optics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gremlins::world {
namespace {

TEST(Optics, SixteenLedsInFourQuadrantsOfFour) {
  int count[4] = {0, 0, 0, 0};
  const OpticalArray a;
  for (int j = 0; j < kLeds; ++j) {
    const Quadrant q = OpticalArray::quadrant_of(j);
    ++count[int(q)];
    const double axis = a.led(j).axis;
    const double centre[4] = {0, std::numbers::pi, std::numbers::pi / 2, -std::numbers::pi / 2};
    EXPECT_LT(std::abs(wrap_angle(axis - centre[int(q)])), std::numbers::pi / 4) << j;
  }
  for (int c : count) EXPECT_EQ(c, 4);
  EXPECT_NEAR(a.fine_led().axis, std::numbers::pi, 1e-15);
}

TEST(Optics, ConeMarginWorkedByHand) {
  // Emitter at the origin facing +x with a 15 degree cone and 1 m range; receiver facing
  // -x with a 45 degree cone. On the axis at 0.5 m the binding limit is the emission cone:
  // distance 0.5 sin 15 deg = 0.1294 from each edge, against 0.5 of range.
  const OpticalElement led = element({0, 0}, 0, 15 * std::numbers::pi / 180, 1.0);
  const OpticalElement rec = element({0, 0}, std::numbers::pi, std::numbers::pi / 4);
  const Pose e{{0, 0}, 0}, r{{0.5, 0}, 0};
  EXPECT_NEAR(OpticalArray::cone_margin(led, e, rec, r),
              0.5 * std::sin(15 * std::numbers::pi / 180), 1e-12);
  // 20 degrees off the LED's axis: outside by 0.5 sin 5 deg.
  const Pose r2{unit(20 * std::numbers::pi / 180) * 0.5, 0};
  EXPECT_NEAR(OpticalArray::cone_margin(led, e, rec, r2),
              -0.5 * std::sin(5 * std::numbers::pi / 180), 1e-12);
  // Out of range.
  const Pose r3{{1.2, 0}, 0};
  EXPECT_NEAR(OpticalArray::cone_margin(led, e, rec, r3), -0.2, 1e-12);
  // Receiver turned away by 50 degrees: outside its 45 degree cone.
  const Pose r4{{0.5, 0}, 50 * std::numbers::pi / 180};
  EXPECT_LT(OpticalArray::cone_margin(led, e, rec, r4), 0);
}

}  // namespace
}  // namespace gremlins::world
