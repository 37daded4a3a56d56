#pragma once
// A continuous-time plant as the ODE solver sees it: dy/dt = f(t, y), with optional root
// functions g_i(t, y) whose zero crossings are events (a limit switch reached, a bumper
// touching, the bus voltage falling through the brown-out threshold). Time here is in
// seconds as a double: this is the CVODE boundary, the one place where kernel time
// (des::Time, int64 ns) is converted.

#include <cstddef>
#include <span>

namespace gremlins::robot {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  // dydt = f(t, y). Must not throw.
  virtual void derivatives(double t, std::span<const double> y, std::span<double> dydt) = 0;
  virtual std::size_t root_count() const { return 0; }
  // g[i] = g_i(t, y) for i < root_count(). Must not throw.
  virtual void roots(double /*t*/, std::span<const double> /*y*/, std::span<double> /*g*/) {}
};

}  // namespace gremlins::robot
