#pragma once
// SUNDIALS CVODE (BDF, Newton iteration with a dense, banded or sparse (KLU) direct linear
// solver)
// behind an RAII handle: the context, vector, matrix, linear solver and integrator memory
// are owned by the solver and released in its destructor, in reverse order of creation.
//
// Use: advance_to(t) integrates from the current time towards t and stops early at the
// first root crossing of the system's root functions (reported in the result, so the
// caller can turn it into a kernel event). After a discontinuity (a motor switched on or
// off, a contact made) call reinitialize() so that the BDF history is not carried across
// it. Tolerances and limits are parameters (SolverOptions).

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/ode_system.hpp"

namespace gremlins::robot {

struct SolverOptions {
  double relative_tolerance = 1e-6;  // CVODE reltol
  double absolute_tolerance = 1e-9;  // CVODE abstol, same for every component
  long max_steps = 100'000;          // internal steps allowed per advance_to call
  double max_step_s = 0.0;           // largest internal step; 0 = unlimited
  // 0 = dense Jacobian; otherwise a banded one with these half-bandwidths.
  std::size_t upper_bandwidth = 0;
  std::size_t lower_bandwidth = 0;
  // Sparse Jacobian from the system (OdeSystem::sparse_jacobian) factored by SuiteSparse
  // KLU; takes precedence over the bandwidths. The system must have a sparse Jacobian.
  bool sparse = false;
  // The state vector's and the sparse Jacobian's arithmetic by the project's own compiled
  // loops instead of the SUNDIALS library's (robot/sundials_ops.hpp): the same operations
  // in the same order, so the same results; false = the library's.
  bool own_ops = true;
  bool banded() const { return !sparse && (upper_bandwidth > 0 || lower_bandwidth > 0); }
  bool operator==(const SolverOptions&) const = default;
};

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AdvanceResult {
  double t = 0;              // time reached (== target unless a root stopped the solver)
  bool root = false;         // a root function crossed zero at t
  std::vector<int> crossed;  // per root function: +1 rising, -1 falling, 0 none
};

struct SolverCounters {
  long steps = 0;
  long rhs_evaluations = 0;
  long root_evaluations = 0;
  long reinitializations = 0;
};

class OdeSolver {
 public:
  OdeSolver(OdeSystem& system, double t0, std::span<const double> y0, SolverOptions options = {});
  ~OdeSolver();
  OdeSolver(const OdeSolver&) = delete;
  OdeSolver& operator=(const OdeSolver&) = delete;

  // Integrates to `t_target` (>= time()), stopping early at a root crossing.
  // Throws SolverError if CVODE fails (too much work, convergence failure). An exception
  // thrown by the system's derivatives() or roots() is caught inside the C callback and
  // rethrown here, unchanged, after CVODE has returned.
  AdvanceResult advance_to(double t_target) { return advance_to(t_target, t_target); }
  // The same, with internal steps that may run past `t_target` up to `t_stop`
  // (>= t_target): the state at t_target is then CVODE's interpolant, and the steps do not
  // end at t_target. Output instants placed this way leave the step sequence as it is
  // (except the first step after a (re)initialization, whose size CVODE estimates from
  // the distance to the first t_target); t_stop is a bound no step crosses.
  AdvanceResult advance_to(double t_target, double t_stop);
  // Restarts the integration at (t0, y0), discarding the step history.
  void reinitialize(double t0, std::span<const double> y0);
  // Reuses this solver's CVODE and linear-solver memory for another system of the same
  // shape (size, root count and, for the sparse solver, the same Jacobian pattern;
  // SolverError otherwise) from (t0, y0), with the counters reset: what follows is the
  // integration a new OdeSolver(system, t0, y0, options) would do (CVodeReInit discards
  // every step history, and the linear solver is set up again from scratch on the first
  // step), without allocating. The options are the ones this solver was made with.
  void rebind(OdeSystem& system, double t0, std::span<const double> y0);
  const SolverOptions& options() const { return options_; }
  std::size_t size() const { return n_; }  // the state's size

  double time() const { return t_; }
  std::span<const double> state() const;
  SolverCounters counters() const;

 private:
  struct Handles;
  OdeSystem* system_;
  SolverOptions options_;
  std::size_t n_, root_count_;
  std::unique_ptr<Handles> h_;
  double t_;
  long reinits_ = 0;
};

}  // namespace gremlins::robot
