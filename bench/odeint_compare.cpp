// CVODE (BDF) against Boost.Odeint (fixed-step RK4, adaptive Dormand-Prince 5(4)) on the
// same nominal climb (table 5.1, three robots, no faults).
//
// The climb is first run with CVODE at a tight tolerance, recording every interval of
// constant plant mode (between two solver re-initialisations: a motor switched, a contact
// made...). Every integrator then replays each interval from the reference's state at its
// start, in the reference's mode, to the reference's end time; the error is the largest
// |y_end - y_ref_end| over all intervals, per state component divided by that component's
// largest |value| over the climb. Event location itself is CVODE's in every row (Odeint
// has no root finding); the wall time is the sum over the intervals.
//
// Usage: odeint_compare [--quick]

#include <boost/numeric/odeint.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "des/simulator.hpp"
#include "mission/climb/climb_trial.hpp"

using namespace gremlins;
using State = std::vector<double>;

namespace {

struct Row {
  std::string method;
  std::string setting;
  double err = 0;
  double wall_s = 0;
  long steps = 0;
  bool failed = false;
};

mission::ClimbResult reference() {
  mission::ClimbParams p;
  p.gait = behavior::table_5_1();
  p.robots = 3;
  p.randomize = false;
  p.record_segments = true;
  p.solver.relative_tolerance = 1e-11;
  p.solver.absolute_tolerance = 1e-13;
  des::Simulator sim;
  return mission::run_climb_trial(sim, p, des::RandomStreams(1, 0));
}

using Stepper = std::function<long(robot::ChainPlant&, State&, double, double)>;

Row replay(const mission::ClimbResult& ref, const std::vector<double>& scale, const std::string& m,
           const std::string& setting, const Stepper& step) {
  robot::ChainPlant plant(ref.bodies, world::Staircase{}, 0.10, 0.015, 0.05, 2.0, 1.0);
  Row row{m, setting};
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& seg : ref.segments) {
    if (seg.t1 <= seg.t0) continue;
    plant.mode() = seg.mode;
    State y = seg.y0;
    row.steps += step(plant, y, seg.t0, seg.t1);
    for (std::size_t c = 0; c < y.size(); ++c) {
      const double e = std::abs(y[c] - seg.y1[c]) / scale[c];
      if (!std::isfinite(e)) row.failed = true;
      row.err = std::max(row.err, std::isfinite(e) ? e : INFINITY);
    }
  }
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const auto ref = reference();
  std::printf(
      "reference: CVODE BDF rtol 1e-11 atol 1e-13: outcome %s, climb %.3f s, %zu "
      "constant-mode intervals, %ld steps\n",
      mission::outcome_name(ref.outcome), ref.time_s, ref.segments.size(), ref.solver.steps);
  const std::size_t n = ref.segments.front().y0.size();
  std::vector<double> scale(n, 1e-300);
  for (const auto& s : ref.segments)
    for (std::size_t c = 0; c < n; ++c)
      scale[c] = std::max({scale[c], std::abs(s.y0[c]), std::abs(s.y1[c])});

  std::vector<Row> rows;
  for (const auto& [rtol, atol] : std::vector<std::pair<double, double>>{
           {1e-3, 1e-5}, {1e-4, 1e-6}, {1e-6, 1e-8}, {1e-8, 1e-10}}) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "rtol %.0e atol %.0e", rtol, atol);
    rows.push_back(replay(ref, scale, "CVODE BDF (dense)", buf,
                          [rtol, atol](robot::ChainPlant& p, State& y, double a, double b) {
                            robot::OdeSolver s(p, a, y, {rtol, atol, 10'000'000});
                            s.advance_to(b);
                            const auto st = s.state();
                            y.assign(st.begin(), st.end());
                            return s.counters().steps;
                          }));
  }
  namespace odeint = boost::numeric::odeint;
  auto rhs = [](robot::ChainPlant& p) {
    return [&p](const State& x, State& dxdt, double t) { p.derivatives(t, x, dxdt); };
  };
  std::vector<double> hs = {2e-4, 1.5e-4, 1e-4, 5e-5};
  if (quick) hs = {1e-4};
  for (double h : hs) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "h = %.1e s", h);
    rows.push_back(replay(ref, scale, "Odeint RK4 (fixed)", buf,
                          [h, &rhs](robot::ChainPlant& p, State& y, double a, double b) {
                            odeint::runge_kutta4<State> rk;
                            const long k = static_cast<long>(std::ceil((b - a) / h));
                            const double dt = (b - a) / static_cast<double>(k);
                            auto f = rhs(p);
                            double t = a;
                            for (long i = 0; i < k; ++i, t += dt) rk.do_step(f, y, t, dt);
                            return k;
                          }));
  }
  std::vector<std::pair<double, double>> tols = {{1e-4, 1e-6}, {1e-6, 1e-8}, {1e-8, 1e-10}};
  if (quick) tols = {{1e-4, 1e-6}};
  for (const auto& [rtol, atol] : tols) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "rtol %.0e atol %.0e", rtol, atol);
    rows.push_back(replay(
        ref, scale, "Odeint Dormand-Prince 5(4)", buf,
        [rtol, atol, &rhs](robot::ChainPlant& p, State& y, double a, double b) {
          auto stepper = odeint::make_controlled(atol, rtol, odeint::runge_kutta_dopri5<State>());
          return static_cast<long>(odeint::integrate_adaptive(stepper, rhs(p), y, a, b, 1e-6));
        }));
  }
  std::printf("\n| integrator | setting | max rel. error | steps | wall time [s] |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& r : rows)
    std::printf("| %s | %s | %s | %ld | %.3f |\n", r.method.c_str(), r.setting.c_str(),
                r.failed ? "diverged"
                         : (std::to_string(r.err).substr(0, 0) +
                            [&] {
                              char b[32];
                              std::snprintf(b, sizeof b, "%.2e", r.err);
                              return std::string(b);
                            }())
                               .c_str(),
                r.steps, r.wall_s);
  return 0;
}
