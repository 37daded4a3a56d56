#include "robot/chain_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gremlins::robot {
namespace {

using Field = ChainPlant::Field;

ChainPlant make_plant(int n) {
  std::vector<RobotBody> bodies;
  for (int k = 0; k < n; ++k)
    bodies.push_back(RobotBody{MotorParams{}, MotorParams{}, ScissorLift{}, NimhBattery{}, 0.25,
                               0.35, 0.12, 1.5, 5.5});
  return ChainPlant(std::move(bodies), world::Staircase{}, 0.1, 0.015, 0.05, 2.0, 1.0);
}

TEST(ChainPlant, SparseJacobianMatchesDenseDifferencesWithFightsAndDrive) {
  // Four robots, lifts moving in opposite directions (fights active), driving forward:
  // every coupling the pattern claims is exercised, and none it leaves out may appear.
  std::vector<RobotBody> bodies;
  for (int k = 0; k < 4; ++k) {
    MotorParams lm;
    lm.torque_constant *= 1 + 0.05 * k;
    bodies.push_back(
        RobotBody{lm, MotorParams{}, ScissorLift{}, NimhBattery{}, 0.25, 0.35, 0.12, 1.5, 5.5});
  }
  ChainPlant p(std::move(bodies), world::Staircase{}, 0.1, 0.015, 0.05, 2.0, 1.0, 3000.0, 50.0);
  const int cmd[4] = {1, -1, 1, -1};
  std::vector<double> y(p.size(), 0.0);
  for (std::size_t k = 0; k < 4; ++k) {
    p.mode().robots[k].lift_cmd = cmd[k];
    p.mode().robots[k].grounded = cmd[k] < 0;
    y[ChainPlant::at(k, Field::lift_current)] = 0.1 + 0.02 * static_cast<double>(k);
    y[ChainPlant::at(k, Field::lift_speed)] = 1500.0 * cmd[k];
    y[ChainPlant::at(k, Field::nut_travel)] = 0.03 + 0.01 * static_cast<double>(k);
    y[ChainPlant::at(k, Field::drive_current)] = 0.15;
    y[ChainPlant::at(k, Field::charge_drawn)] = 0.1;
  }
  y[p.drive_speed_index()] = 800.0;
  p.mode().forward = true;
  p.refresh(y);
  // Make the fights bite: move the nuts on from where the oppositions began.
  for (std::size_t k = 0; k < 4; ++k)
    y[ChainPlant::at(k, Field::nut_travel)] += 0.004 * (k % 2 ? 1 : 2);
  const auto pat = p.sparse_pattern();
  ASSERT_EQ(pat.col_start.size(), p.size() + 1);
  std::vector<double> fy(p.size()), values(pat.rows.size());
  p.derivatives(0, y, fy);
  p.sparse_jacobian(0, y, fy, values);
  // Dense central differences, one column at a time.
  const std::size_t n = p.size();
  std::vector<double> yp = y, fp(n), fm(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(y[c]));
    yp[c] = y[c] + h;
    p.derivatives(0, yp, fp);
    yp[c] = y[c] - h;
    p.derivatives(0, yp, fm);
    yp[c] = y[c];
    std::vector<double> col(n, 0.0);
    for (auto i = pat.col_start[c]; i < pat.col_start[c + 1]; ++i)
      col[static_cast<std::size_t>(pat.rows[static_cast<std::size_t>(i)])] =
          values[static_cast<std::size_t>(i)];
    for (std::size_t r = 0; r < n; ++r) {
      const double dense = (fp[r] - fm[r]) / (2 * h);
      EXPECT_NEAR(col[r], dense, 1e-4 * std::max(1.0, std::abs(dense)))
          << "row " << r << " column " << c;
    }
  }
}

TEST(ChainPlant, IdleChainOnlyDrawsTheElectronicsCurrent) {
  auto p = make_plant(3);
  std::vector<double> y(p.size(), 0.0), d(p.size(), 1.0);
  p.derivatives(0, y, d);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(d[ChainPlant::at(k, Field::nut_travel)], 0.0);
    EXPECT_NEAR(d[ChainPlant::at(k, Field::charge_drawn)], 0.12 / 3600, 1e-15);
  }
  EXPECT_EQ(d[p.x_index()], 0.0);
}

TEST(ChainPlant, ExtendingLiftDrawsCurrentAndRaisesTheBase) {
  auto p = make_plant(2);
  p.mode().robots[0].lift_cmd = 1;
  p.mode().robots[0].grounded = false;
  std::vector<double> y(p.size(), 0.0), d(p.size(), 0.0);
  y[ChainPlant::at(0, Field::lift_current)] = 0.2;   // amps
  y[ChainPlant::at(0, Field::lift_speed)] = 2000.0;  // rad/s
  y[ChainPlant::at(0, Field::nut_travel)] = 0.02;    // m of nut travel
  p.derivatives(0, y, d);
  EXPECT_GT(d[ChainPlant::at(0, Field::nut_travel)], 0.0);
  EXPECT_GT(p.battery_current(y, 0), 0.3);
  EXPECT_LT(p.bus_v(y, 0), p.bus_v(y, 1));  // its bus sags, the neighbour's does not
  EXPECT_GT(p.base_z(y, 0), 0.05);
  EXPECT_EQ(p.base_z(y, 1), 0.0);
}

TEST(ChainPlant, BlockedChainDoesNotMove) {
  auto p = make_plant(3);
  p.mode().forward = true;
  std::vector<double> y(p.size(), 0.0), d(p.size(), 0.0);
  y[ChainPlant::at(0, Field::drive_current)] = 0.3;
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
