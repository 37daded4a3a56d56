#include "robot/nimh_battery.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "robot/ode_solver.hpp"

namespace gremlins::robot {
namespace {

TEST(NimhBattery, DischargeCurveHasTheNimhShape) {
  const NimhBattery b;
  const double q = b.params().capacity_ah;
  EXPECT_NEAR(b.open_circuit_v(0) / 6, 1.41, 0.01);        // fully charged cell
  EXPECT_NEAR(b.open_circuit_v(0.5 * q) / 6, 1.25, 0.02);  // plateau
  double prev = b.open_circuit_v(0);
  for (double f = 0.01; f < 0.99; f += 0.01) {
    const double v = b.open_circuit_v(f * q);
    EXPECT_LT(v, prev) << f;
    prev = v;
  }
  // The exponential zone: the first 5 % fall faster than the next 40 %.
  EXPECT_GT(b.open_circuit_v(0) - b.open_circuit_v(0.05 * q),
            b.open_circuit_v(0.05 * q) - b.open_circuit_v(0.45 * q));
  // The knee at the end of capacity.
  EXPECT_LT(b.open_circuit_v(0.97 * q), 5.5);
}

TEST(NimhBattery, TerminalVoltageSagsWithCurrent) {
  const NimhBattery b;
  EXPECT_NEAR(b.open_circuit_v(0.1) - b.terminal_v(0.1, 1.0), b.pack_resistance_ohm(), 1e-12);
}

class Discharge : public OdeSystem {
 public:
  Discharge(const NimhBattery& b, double i, double cut) : b_(b), i_(i), cut_(cut) {}
  std::size_t size() const override { return 1; }
  void derivatives(double, std::span<const double>, std::span<double> d) override {
    d[0] = i_ / 3600;
  }
  std::size_t root_count() const override { return 1; }
  void roots(double, std::span<const double> y, std::span<double> g) override {
    g[0] = b_.terminal_v(y[0], i_) - cut_;
  }
  const NimhBattery& b_;
  double i_, cut_;
};

TEST(NimhBattery, IntegratedDischargeMatchesClosedFormAndCutOff) {
  const NimhBattery b;
  const double i = 0.35;
  Discharge sys(b, i, 6.0);
  const std::vector<double> y0{0.0};
  OdeSolver s(sys, 0.0, y0);
  for (double t = 300; t < 3000; t += 300) {
    ASSERT_FALSE(s.advance_to(t).root);
    EXPECT_NEAR(b.terminal_v(s.state()[0], i), b.constant_current_v(0.0, i, t), 1e-6);
  }
  const auto r = s.advance_to(10000);
  ASSERT_TRUE(r.root);
  EXPECT_NEAR(b.constant_current_v(0.0, i, r.t), 6.0, 1e-4);
  EXPECT_GT(r.t, 3000);  // about an hour at 1C
  EXPECT_LT(r.t, 4000);
}

TEST(NimhBattery, ClosedFormDischargeAgreesWithHandComputedPoints) {
  // Reference values from the Tremblay equations with the defaults, by hand: a full pack
  // at rest is 6 (E0 - K + A); after 0.2 Ah drawn at 0.35 A (2057.14 s) it is
  // 6 (1.2848 - 0.01875 x 0.377 / 0.177 + 0.144 exp(-42.86 x 0.2) - 0.0854 x 0.35).
  const NimhBattery b;
  EXPECT_NEAR(b.constant_current_v(0.0, 0.0, 0.0), 6 * (1.2848 - 0.01875 + 0.144), 1e-9);
  const double expected =
      6 * (1.2848 - 0.01875 * 0.377 / 0.177 + 0.144 * std::exp(-42.86 * 0.2) - 0.0854 * 0.35);
  EXPECT_NEAR(b.constant_current_v(0.0, 0.35, 0.2 * 3600 / 0.35), expected, 1e-9);
  // Starting part-way gives the same curve shifted in time.
  EXPECT_NEAR(b.constant_current_v(0.1, 0.35, 0.1 * 3600 / 0.35), expected, 1e-9);
  // And the state-based model agrees with it at the same charge.
  EXPECT_NEAR(b.terminal_v(0.2, 0.35), expected, 1e-9);
}

}  // namespace
}  // namespace gremlins::robot
