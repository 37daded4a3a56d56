#include "robot/ode_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace gremlins::robot {
namespace {

// y' = -k y, with a root where y falls through `level`.
class Decay : public OdeSystem {
 public:
  Decay(double k, double level) : k_(k), level_(level) {}
  std::size_t size() const override { return 1; }
  void derivatives(double, std::span<const double> y, std::span<double> dydt) override {
    dydt[0] = -k_ * y[0];
  }
  std::size_t root_count() const override { return 1; }
  void roots(double, std::span<const double> y, std::span<double> g) override {
    g[0] = y[0] - level_;
  }

 private:
  double k_, level_;
};

// Damped oscillator x'' + 2 z w x' + w^2 x = 0 as a 2-state system (tridiagonal Jacobian).
class Oscillator : public OdeSystem {
 public:
  std::size_t size() const override { return 2; }
  void derivatives(double, std::span<const double> y, std::span<double> dydt) override {
    dydt[0] = y[1];
    dydt[1] = -2 * zeta * omega * y[1] - omega * omega * y[0];
  }
  double zeta = 0.1, omega = 3.0;
};

// Throws from the right-hand side (or the root functions) once t passes `at`.
class Throwing : public OdeSystem {
 public:
  Throwing(double at, bool in_roots) : at_(at), in_roots_(in_roots) {}
  std::size_t size() const override { return 1; }
  void derivatives(double t, std::span<const double>, std::span<double> dydt) override {
    if (!in_roots_ && t > at_) throw std::domain_error("rhs outside its domain");
    dydt[0] = 1.0;
  }
  std::size_t root_count() const override { return 1; }
  void roots(double t, std::span<const double> y, std::span<double> g) override {
    if (in_roots_ && t > at_) throw std::domain_error("root function outside its domain");
    g[0] = y[0] + 1.0;
  }

 private:
  double at_;
  bool in_roots_;
};

TEST(OdeSolver, ExceptionsFromCallbacksAreRethrownAfterCvodeReturns) {
  for (const bool in_roots : {false, true}) {
    Throwing sys(0.5, in_roots);
    const std::vector<double> y0{0.0};
    OdeSolver solver(sys, 0.0, y0);
    // The system's own exception type and message arrive, not a SolverError.
    try {
      solver.advance_to(2.0);
      ADD_FAILURE() << "no exception (in_roots " << in_roots << ")";
    } catch (const std::domain_error& e) {
      EXPECT_NE(std::string(e.what()).find("domain"), std::string::npos);
    }
    // The solver stays usable: re-initialised before the throwing region, it integrates.
    solver.reinitialize(0.0, y0);
    const auto r = solver.advance_to(0.25);
    EXPECT_DOUBLE_EQ(r.t, 0.25);
    EXPECT_NEAR(solver.state()[0], 0.25, 1e-6);
  }
}

TEST(OdeSolver, ExponentialDecayMatchesClosedForm) {
  Decay sys(2.0, -1.0);  // root never crosses
  const std::vector<double> y0{1.0};
  OdeSolver solver(sys, 0.0, y0, {.relative_tolerance = 1e-9, .absolute_tolerance = 1e-12});
  for (double t = 0.25; t <= 2.0; t += 0.25) {
    const auto r = solver.advance_to(t);
    EXPECT_FALSE(r.root);
    EXPECT_DOUBLE_EQ(r.t, t);
    EXPECT_NEAR(solver.state()[0], std::exp(-2.0 * t), 1e-7 * std::exp(-2.0 * t) + 1e-11);
  }
  EXPECT_GT(solver.counters().steps, 0);
}

TEST(OdeSolver, OutputsBeforeTheStopTimeLeaveTheStepsAlone) {
  // The same first call (CVODE sizes its first step from it), then one call to the stop
  // time against many outputs on the way: the same steps, so the same final state.
  Decay a(2.0, -1.0), b(2.0, -1.0);
  const std::vector<double> y0{1.0};
  const SolverOptions o{.relative_tolerance = 1e-6, .absolute_tolerance = 1e-9};
  OdeSolver direct(a, 0.0, y0, o), sampled(b, 0.0, y0, o);
  direct.advance_to(0.1, 3.0);
  sampled.advance_to(0.1, 3.0);
  direct.advance_to(3.0, 3.0);
  for (double t = 0.2; t < 3.0; t += 0.1) {
    const auto r = sampled.advance_to(t, 3.0);
    EXPECT_DOUBLE_EQ(r.t, t);  // interpolated at t, not a step ending there
    EXPECT_NEAR(sampled.state()[0], std::exp(-2.0 * t), 1e-4 * std::exp(-2.0 * t));
  }
  sampled.advance_to(3.0, 3.0);
  EXPECT_EQ(sampled.counters().steps, direct.counters().steps);
  EXPECT_EQ(sampled.state()[0], direct.state()[0]);
  // Stopping at every output instead takes more steps.
  Decay c(2.0, -1.0);
  OdeSolver stopping(c, 0.0, y0, o);
  stopping.advance_to(0.1, 3.0);
  for (double t = 0.2; t < 3.0; t += 0.1) stopping.advance_to(t);
  stopping.advance_to(3.0);
  EXPECT_GT(stopping.counters().steps, direct.counters().steps);
  EXPECT_THROW(direct.advance_to(4.0, 3.5), SolverError);
}
TEST(OdeSolver, StopsAtRootCrossingWithDirection) {
  Decay sys(1.0, 0.5);
  const std::vector<double> y0{1.0};
  OdeSolver solver(sys, 0.0, y0, {.relative_tolerance = 1e-9, .absolute_tolerance = 1e-12});
  const auto r = solver.advance_to(5.0);
  ASSERT_TRUE(r.root);
  EXPECT_NEAR(r.t, std::log(2.0), 1e-6);
  ASSERT_EQ(r.crossed.size(), 1u);
  EXPECT_EQ(r.crossed[0], -1);
  EXPECT_NEAR(solver.time(), r.t, 0.0);
  // Continuing past the root reaches the target.
  const auto r2 = solver.advance_to(5.0);
  EXPECT_FALSE(r2.root);
  EXPECT_DOUBLE_EQ(r2.t, 5.0);
  EXPECT_NEAR(solver.state()[0], std::exp(-5.0), 1e-7);
}

TEST(OdeSolver, ReinitializeRestartsFromNewState) {
  Decay sys(1.0, -1.0);
  const std::vector<double> y0{1.0};
  OdeSolver solver(sys, 0.0, y0);
  solver.advance_to(1.0);
  const std::vector<double> jump{3.0};  // a discontinuity in the state
  solver.reinitialize(1.0, jump);
  solver.advance_to(2.0);
  EXPECT_NEAR(solver.state()[0], 3.0 * std::exp(-1.0), 1e-5);
  EXPECT_EQ(solver.counters().reinitializations, 1);
}

TEST(OdeSolver, BandedSolverAgreesWithDense) {
  Oscillator a, b;
  const std::vector<double> y0{1.0, 0.0};
  SolverOptions tight{.relative_tolerance = 1e-10, .absolute_tolerance = 1e-12};
  OdeSolver dense(a, 0.0, y0, tight);
  SolverOptions band = tight;
  band.upper_bandwidth = 1;
  band.lower_bandwidth = 1;
  OdeSolver banded(b, 0.0, y0, band);
  dense.advance_to(4.0);
  banded.advance_to(4.0);
  const double wd = 3.0 * std::sqrt(1 - 0.01);
  const double exact = std::exp(-0.3 * 4.0) * (std::cos(wd * 4.0) + 0.3 / wd * std::sin(wd * 4.0));
  EXPECT_NEAR(dense.state()[0], exact, 1e-7);
  EXPECT_NEAR(banded.state()[0], exact, 1e-7);
}

TEST(OdeSolver, TooFewStepsIsASolverError) {
  Oscillator sys;
  const std::vector<double> y0{1.0, 0.0};
  OdeSolver solver(sys, 0.0, y0, {.max_steps = 3});
  try {
    solver.advance_to(100.0);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("mxstep"), std::string::npos) << e.what();
  }
}

TEST(OdeSolver, WrongInitialSizeIsRejected) {
  Oscillator sys;
  const std::vector<double> y0{1.0};
  EXPECT_THROW(OdeSolver(sys, 0.0, y0), SolverError);
}

}  // namespace
}  // namespace gremlins::robot
