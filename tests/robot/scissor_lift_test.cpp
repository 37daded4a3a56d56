#include "robot/scissor_lift.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::robot {
namespace {

TEST(ScissorLift, StrokeClearsA20cmRiser) {
  const ScissorLift l;
  EXPECT_DOUBLE_EQ(l.extension(0), 0.0);
  EXPECT_GT(l.stroke(), 0.20);
  EXPECT_LT(l.stroke(), 0.25);
  EXPECT_NEAR(l.theta(l.travel()) * 180 / M_PI, 65.0, 1e-9);
}

TEST(ScissorLift, MechanicalAdvantageIsTheHeightDerivative) {
  const ScissorLift l;
  for (double f : {0.05, 0.3, 0.6, 0.95}) {
    const double u = f * l.travel(), h = 1e-7;
    const double numeric = (l.extension(u + h) - l.extension(u - h)) / (2 * h);
    EXPECT_NEAR(l.mechanical_advantage(u), numeric, 1e-5 * numeric) << f;
  }
  // Flat arms need the largest force: the scissor jack's hard start.
  EXPECT_GT(l.mechanical_advantage(0), 5 * l.mechanical_advantage(l.travel()));
}

TEST(ScissorLift, VirtualWorkGivesTheGravityTorque) {
  const ScissorLift l;
  const double w = 10.0, u = 0.3 * l.travel();
  // One rod turn raises the load by lead * dh/du.
  EXPECT_NEAR(l.gravity_torque(u, w) * 2 * M_PI, w * l.params().lead_m * l.mechanical_advantage(u),
              1e-12);
}

TEST(ScissorLift, SelfLockingScrewOpposesLoweringToo) {
  const ScissorLift l;
  const double u = 0.5 * l.travel(), w = 5.0, eps = 1e-3;
  const double tg = l.gravity_torque(u, w);
  const double eta = l.params().screw_efficiency;
  EXPECT_NEAR(l.load_torque(u, w, 10.0, eps), tg / eta, 1e-9);             // raising
  EXPECT_NEAR(l.load_torque(u, w, -10.0, eps), tg * (2 - 1 / eta), 1e-9);  // lowering
  EXPECT_LT(l.load_torque(u, w, -10.0, eps), 0.0);  // the motor must drive it down
}

TEST(ScissorLift, StaticTorqueIsTheSaturatedLoadTorqueAlongTheMotion) {
  const ScissorLift l;
  const double u = 0.4 * l.travel(), w = 5.0, eps = 1e-3, fast = 1e3;
  EXPECT_NEAR(l.static_torque(u, w, 1), l.load_torque(u, w, fast, eps), 1e-12);
  EXPECT_NEAR(l.static_torque(u, w, -1), -l.load_torque(u, w, -fast, eps), 1e-12);
  EXPECT_GT(l.static_torque(u, w, -1), 0.0);  // self-locking: lowering needs the motor too
}

}  // namespace
}  // namespace gremlins::robot
