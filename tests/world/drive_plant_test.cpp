#include "robot/drive_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace gremlins::robot {
namespace {

des::Engine rng(const std::string& name) {
  return des::RandomStreams(7, 0).stream(name);
}

DriveParams no_slip() {
  DriveParams p;
  p.slip_sd = 0;
  return p;
}

double rolling_load(const DriveParams& p) {
  return p.rolling_coefficient * p.mass_kg * 9.81 * p.wheel_radius_m / 2;
}

TEST(DrivePlant, SteadyStateSpeedMatchesTheMotorModelAndTheLagIsTheTimeConstant) {
  DrivePlant d(no_slip(), rng("a"));
  const BodyMotion m = d.command(0, 1, 1);
  const DriveParams& p = d.params();
  const double v_motor = d.bus_voltage() - p.hbridge_drop_v;
  const MotorStepResponse s(p.motor, v_motor, rolling_load(p));
  const double w_ss = s.steady_state()[1];
  EXPECT_NEAR(m.v, w_ss / p.motor.gear_ratio * p.wheel_radius_m, 1e-12);
  EXPECT_NEAR(m.omega, 0, 1e-12);
  EXPECT_GT(m.v, 0.12);  // ~100 rpm at 15 mm radius
  // Displacement deficit of the real transient: integral of (w_ss - w) dt = w_ss * lag.
  double deficit = 0;
  const double h = 1e-6;
  for (double t = 0; t < 1.0; t += h) deficit += (w_ss - s.at(t + h / 2)[1]) * h;
  const double lag = deficit / w_ss;
  // tau_m, plus a 0.1% share of the electrical time constant L / R.
  EXPECT_NEAR(lag, d.time_constant_s(), 2e-3 * lag);
  EXPECT_NEAR(lag, 0.051, 0.001);
  // The bound stated in the header: at most 9 mm behind at full speed.
  EXPECT_LT(m.v * lag, 0.0091);
  EXPECT_NEAR(s.at(1.0)[1], w_ss, 1e-6 * w_ss);  // settled
}

TEST(DrivePlant, BatteryDrainEqualsIntegratedMotorCurrent) {
  DrivePlant d(no_slip(), rng("b"), 0.05);
  const DriveParams& p = d.params();
  struct Cmd {
    double t, l, r;
  };
  const std::vector<Cmd> cmds = {{0, 1, 1}, {3, -0.5, 0.5}, {5, 0.8, 0.2}, {9, 0, 0}};
  const double t_end = 10;
  // The motor model's transients from each command's state, integrated numerically.
  double i0[2] = {0, 0}, w0[2] = {0, 0}, charge_as = 0;
  for (std::size_t k = 0; k < cmds.size(); ++k) {
    d.command(cmds[k].t, cmds[k].l, cmds[k].r);
    const double t1 = k + 1 < cmds.size() ? cmds[k + 1].t : t_end;
    const double duty[2] = {cmds[k].l, cmds[k].r};
    charge_as += p.electronics_current_a * (t1 - cmds[k].t);
    for (int w = 0; w < 2; ++w) {
      const double v = duty[w] * (d.bus_voltage() - p.hbridge_drop_v);
      const double tau = v == 0 ? 0 : std::copysign(rolling_load(p), v);
      const MotorStepResponse s(p.motor, v, tau, i0[w], w0[w]);
      const double T = t1 - cmds[k].t;
      // The bridge draws sign(V) i while driving, nothing while braking (V = 0). Fine
      // steps over the transient (20 time constants), the steady state after it.
      const double h = 1e-5, tt = std::min(T, 1.2);
      if (v != 0) {
        const double sgn = v > 0 ? 1 : -1;
        for (double t = 0; t < tt; t += h) charge_as += sgn * s.at(t + h / 2)[0] * h;
        charge_as += sgn * s.at(tt)[0] * (T - tt);
      }
      i0[w] = s.at(T)[0];
      w0[w] = s.at(T)[1];
    }
  }
  const double plant = (d.charge_drawn_ah(t_end) - 0.05) * 3600;
  // The closed-form transient charge makes them agree to the quadrature's error.
  EXPECT_NEAR(plant, charge_as, 1e-4 * charge_as);
  EXPECT_GT(plant, p.electronics_current_a * t_end * 1.1);
}

TEST(DrivePlant, StalledWheelsDrawStallCurrentAndDoNotCount) {
  DrivePlant d(no_slip(), rng("c"));
  d.command(0, 1, 1);
  const double running = d.current_a();
  d.set_stalled(1, true);
  const DriveParams& p = d.params();
  EXPECT_NEAR(d.motor_current_a(0), (d.bus_voltage() - p.hbridge_drop_v) / p.motor.resistance_ohm,
              1e-12);
  EXPECT_GT(d.current_a(), running + 0.4);  // two motors at ~0.33 A stall current
  EXPECT_EQ(d.motion().v, 0);
  const double revs = d.wheel_revs(0, 1);
  EXPECT_DOUBLE_EQ(d.wheel_revs(0, 5), revs);
}

TEST(DrivePlant, TurnInPlaceAndEncoderCountTimes) {
  DrivePlant d(no_slip(), rng("d"));
  const BodyMotion m = d.command(0, -1, 1);
  EXPECT_NEAR(m.v, 0, 1e-12);
  EXPECT_GT(m.omega, 2.0);
  const std::int64_t target = 40;
  const double t = d.time_of_count(0, target, 0);
  EXPECT_EQ(d.encoder_count(0, t + 1e-9), target);
  EXPECT_EQ(d.encoder_count(0, t - 1e-9), target - 1);
  EXPECT_EQ(d.encoder_count(1, t + 1e-9), target);  // both wheels count, either direction
}

TEST(DrivePlant, OdometryDriftsLikeARandomWalkOfSlip) {
  // 400 robots drive 50 one-second straight segments each; the encoders say
  // 50 * rim distance, the ground distance differs by sum(rim * s_i), s_i ~ N(0, 0.02).
  const int robots = 400, segs = 50;
  std::vector<double> err;
  double rim_seg = 0;
  for (int k = 0; k < robots; ++k) {
    DrivePlant d(DriveParams{}, rng("drift/" + std::to_string(k)));
    double ground = 0;
    for (int s = 0; s < segs; ++s) ground += d.command(s, 1, 1).v * 1.0;
    const double t = segs;
    const double rim = d.wheel_revs(0, t) * 2 * std::numbers::pi * d.params().wheel_radius_m;
    rim_seg = rim / segs;
    err.push_back(ground - rim);
  }
  double mean = 0, var = 0;
  for (double e : err) mean += e / robots;
  for (double e : err) var += (e - mean) * (e - mean) / (robots - 1);
  // The body moves with the mean of the two wheels' slips, whose sd is 0.02 / sqrt 2.
  const double sd_expected = rim_seg * 0.02 / std::sqrt(2.0) * std::sqrt(double(segs));
  EXPECT_NEAR(mean, 0, 4 * sd_expected / std::sqrt(double(robots)));
  EXPECT_NEAR(std::sqrt(var), sd_expected, 0.15 * sd_expected);
  EXPECT_GT(std::sqrt(var), 0.01);  // centimetres of drift over 6 m
}

TEST(DrivePlant, BusVoltageCrossingIsPredicted) {
  DrivePlant d(no_slip(), rng("e"), 0.30);
  d.command(0, 1, 1);
  const double v = d.bus_voltage() - 0.2;
  const double t = d.time_of_bus_voltage(v, 0);
  ASSERT_TRUE(std::isfinite(t));
  NimhBattery b(d.params().battery);
  EXPECT_NEAR(b.terminal_v(d.charge_drawn_ah(t), d.current_a()), v, 1e-6);
}

}  // namespace
}  // namespace gremlins::robot
