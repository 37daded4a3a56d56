#include "robot/dc_motor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "robot/ode_solver.hpp"

namespace gremlins::robot {
namespace {

class Motor : public OdeSystem {
 public:
  Motor(MotorParams m, double v, double tau) : m_(m), v_(v), tau_(tau) {}
  std::size_t size() const override { return 2; }
  void derivatives(double, std::span<const double> y, std::span<double> d) override {
    const auto r = motor_derivatives(m_, v_, tau_, y[0], y[1]);
    d[0] = r[0];
    d[1] = r[1];
  }
  MotorParams m_;
  double v_, tau_;
};

constexpr double kRpm = 60.0 / (2 * std::numbers::pi);

TEST(DcMotor, DefaultsReproduceTheDatasheetNoLoadPoint) {
  const MotorParams m;
  const MotorStepResponse r(m, 6.0, 0.0);
  EXPECT_NEAR(r.steady_state()[0], 0.040, 0.001);                      // 40 mA
  EXPECT_NEAR(r.steady_state()[1] * kRpm / m.gear_ratio, 100.0, 1.0);  // 100 rpm
  const MotorStepResponse stall(m, 6.0, 0.0, 0.0, 0.0);
  EXPECT_NEAR(stall.at(1e-3)[0], 6.0 / m.resistance_ohm, 0.05);  // inrush towards stall current
}

TEST(DcMotor, StepResponseMatchesClosedFormWithLoad) {
  const MotorParams m;
  const double tau = 0.03;  // N m on the output shaft
  Motor sys(m, 6.0, tau);
  const std::vector<double> y0{0.0, 0.0};
  OdeSolver s(sys, 0.0, y0, {.relative_tolerance = 1e-8, .absolute_tolerance = 1e-10});
  const MotorStepResponse exact(m, 6.0, tau);
  const auto ss = exact.steady_state();
  for (double t : {1e-5, 1e-4, 1e-3, 0.01, 0.05, 0.1, 0.3}) {
    s.advance_to(t);
    const auto e = exact.at(t);
    EXPECT_NEAR(s.state()[0], e[0], 1e-5 * std::abs(ss[0]) + 1e-6) << "t=" << t;
    EXPECT_NEAR(s.state()[1], e[1], 1e-5 * std::abs(ss[1])) << "t=" << t;
  }
  EXPECT_LT(ss[1], MotorStepResponse(m, 6.0, 0.0).steady_state()[1]);  // load slows it
  EXPECT_GT(ss[0], 0.040);                                             // and draws current
}

TEST(DcMotor, SteadySpeedIsTheStepResponsesEndPoint) {
  const MotorParams m;
  for (double tau : {0.0, 0.01, 0.03}) {
    const double tau_rotor = tau / (m.gear_ratio * m.gear_efficiency);
    EXPECT_NEAR(steady_speed(m, 6.0, tau_rotor), MotorStepResponse(m, 6.0, tau).steady_state()[1],
                1e-9)
        << tau;
  }
  // At the stall torque K v / R (without friction) the rotor stops.
  EXPECT_NEAR(steady_speed(m, 6.0, m.torque_constant * 6.0 / m.resistance_ohm), 0.0, 1e-9);
}

TEST(DcMotor, ClosedFormHandlesComplexEigenvalues) {
  MotorParams m;
  m.inductance_h = 1.0;  // slow electrical mode: underdamped
  const MotorStepResponse exact(m, 6.0, 0.0);
  Motor sys(m, 6.0, 0.0);
  const std::vector<double> y0{0.0, 0.0};
  OdeSolver s(sys, 0.0, y0, {.relative_tolerance = 1e-9, .absolute_tolerance = 1e-12});
  for (double t : {0.01, 0.1, 0.5, 2.0}) {
    s.advance_to(t);
    EXPECT_NEAR(s.state()[1], exact.at(t)[1], 1e-5 * exact.steady_state()[1]) << "t=" << t;
  }
}

}  // namespace
}  // namespace gremlins::robot
