#include "robot/chain_plant.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gremlins::robot {
namespace {

ChainPlant make_plant(int n) {
  std::vector<RobotBody> bodies;
  for (int k = 0; k < n; ++k)
    bodies.push_back(RobotBody{MotorParams{}, MotorParams{}, ScissorLift{}, NimhBattery{}, 0.25,
                               0.35, 0.12, 1.5, 5.5});
  return ChainPlant(std::move(bodies), world::Staircase{}, 0.1, 0.015, 0.05, 2.0, 1.0);
}

TEST(ChainPlant, IdleChainOnlyDrawsTheElectronicsCurrent) {
  auto p = make_plant(3);
  std::vector<double> y(p.size(), 0.0), d(p.size(), 1.0);
  p.derivatives(0, y, d);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(d[ChainPlant::at(k, 2)], 0.0);
    EXPECT_NEAR(d[ChainPlant::at(k, 4)], 0.12 / 3600, 1e-15);
  }
  EXPECT_EQ(d[p.x_index()], 0.0);
}

TEST(ChainPlant, ExtendingLiftDrawsCurrentAndRaisesTheBase) {
  auto p = make_plant(2);
  p.mode().robots[0].lift_cmd = 1;
  p.mode().robots[0].grounded = false;
  std::vector<double> y(p.size(), 0.0), d(p.size(), 0.0);
  y[ChainPlant::at(0, 0)] = 0.2;     // amps
  y[ChainPlant::at(0, 1)] = 2000.0;  // rad/s
  y[ChainPlant::at(0, 2)] = 0.02;    // m of nut travel
  p.derivatives(0, y, d);
  EXPECT_GT(d[ChainPlant::at(0, 2)], 0.0);
  EXPECT_GT(p.battery_current(y, 0), 0.3);
  EXPECT_LT(p.bus_v(y, 0), p.bus_v(y, 1));  // its bus sags, the neighbour's does not
  EXPECT_GT(p.base_z(y, 0), 0.05);
  EXPECT_EQ(p.base_z(y, 1), 0.0);
}

TEST(ChainPlant, BlockedChainDoesNotMove) {
  auto p = make_plant(3);
  p.mode().forward = true;
  std::vector<double> y(p.size(), 0.0), d(p.size(), 0.0);
  y[ChainPlant::at(0, 3)] = 0.3;
  p.derivatives(0, y, d);
  EXPECT_GT(d[p.drive_speed_index()], 0.0);
  p.mode().robots[1].contact = true;
  p.derivatives(0, y, d);
  EXPECT_EQ(d[p.drive_speed_index()], 0.0);
  EXPECT_EQ(d[p.x_index()], 0.0);
}

TEST(ChainPlant, FaceRootIsTheDistanceToTheNextRiser) {
  auto p = make_plant(3);
  p.mode().forward = true;
  std::vector<double> y(p.size(), 0.0), g(p.root_count(), 0.0);
  y[p.x_index()] = 0.05;
  p.roots(0, y, g);
  EXPECT_NEAR(g[ChainPlant::face], 0.05 - 0.10, 1e-12);  // robot 1
  EXPECT_NEAR(g[ChainPlant::kRootsPerRobot * 2 + ChainPlant::face], -0.15 - 0.10, 1e-12);  // 3
}

}  // namespace
}  // namespace gremlins::robot
