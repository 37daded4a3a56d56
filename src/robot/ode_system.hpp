#pragma once
// A continuous-time plant as the ODE solver sees it: dy/dt = f(t, y), with optional root
// functions g_i(t, y) whose zero crossings are events (a limit switch reached, a bumper
// touching, the bus voltage falling through the brown-out threshold). Time here is in
// seconds as a double: this is the CVODE boundary, the one place where kernel time
// (des::Time, int64 ns) is converted.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gremlins::robot {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  // dydt = f(t, y). An exception thrown here never crosses CVODE's C code: OdeSolver
  // catches it in the callback, stops the integration and rethrows it from advance_to.
  virtual void derivatives(double t, std::span<const double> y, std::span<double> dydt) = 0;
  virtual std::size_t root_count() const { return 0; }
  // g[i] = g_i(t, y) for i < root_count(). Exceptions are handled as for derivatives().
  virtual void roots(double /*t*/, std::span<const double> /*y*/, std::span<double> /*g*/) {}

  // Optional sparse Jacobian df/dy, for the sparse (KLU) linear solver. The pattern is
  // compressed sparse column: column c's rows are rows[col_start[c] .. col_start[c+1]),
  // ascending, and must include the diagonal. It may depend on nothing but size().
  struct SparsePattern {
    std::vector<std::int64_t> col_start;  // size() + 1 entries
    std::vector<std::int64_t> rows;
  };
  virtual bool has_sparse_jacobian() const { return false; }
  virtual SparsePattern sparse_pattern() const { return {}; }
  // values[i] = df_{rows[i]}/dy_{column of i} at (t, y), in the pattern's order; fy = f(t, y).
  // Exceptions are handled as for derivatives().
  virtual void sparse_jacobian(double /*t*/, std::span<const double> /*y*/,
                               std::span<const double> /*fy*/, std::span<double> /*values*/) {}
};

}  // namespace gremlins::robot
