#include "robot/ode_solver.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <exception>
#include <utility>

#include "robot/sundials_ops.hpp"

namespace gremlins::robot {

namespace {

void check(int flag, const char* what) {
  if (flag < 0)
    throw SolverError(std::string("CVODE: ") + what + " failed with flag " + std::to_string(flag));
}

template <class T>
T* check_ptr(T* p, const char* what) {
  if (!p) throw SolverError(std::string("CVODE: ") + what + " returned null");
  return p;
}

// Keeps CVODE's own message for the SolverError instead of printing it to stderr.
void error_handler(int, const char* module, const char* function, char* msg, void* user) {
  *static_cast<std::string*>(user) = std::string(module) + "/" + function + ": " + msg;
}

// What CVODE's user data points to: the system, and the first exception a callback
// caught. No exception may unwind through CVODE's C frames, so each callback catches
// everything, stores it and returns a failure flag; advance_to rethrows it once CVODE
// has returned.
struct CallbackData {
  OdeSystem* system = nullptr;
  std::exception_ptr error;
  OdeSystem::SparsePattern pattern;  // the sparse solver's Jacobian structure
};

int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  try {
    const auto n = static_cast<std::size_t>(N_VGetLength(y));
    d->system->derivatives(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(ydot), n});
    return 0;
  } catch (...) {
    if (!d->error) d->error = std::current_exception();
    return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL
  }
}

int root_trampoline(realtype t, N_Vector y, realtype* g, void* user) {
  auto* d = static_cast<CallbackData*>(user);
  try {
    const auto n = static_cast<std::size_t>(N_VGetLength(y));
    d->system->roots(t, {N_VGetArrayPointer(y), n}, {g, d->system->root_count()});
    return 0;
  } catch (...) {
    if (!d->error) d->error = std::current_exception();
    return -1;  // CVode returns CV_RTFUNC_FAIL
  }
}

int jac_trampoline(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector,
                   N_Vector) {
  auto* d = static_cast<CallbackData*>(user);
  try {
    const auto n = static_cast<std::size_t>(N_VGetLength(y));
    const auto& pat = d->pattern;
    sunindextype* cols = SUNSparseMatrix_IndexPointers(J);
    sunindextype* rows = SUNSparseMatrix_IndexValues(J);
    for (std::size_t c = 0; c < pat.col_start.size(); ++c) cols[c] = pat.col_start[c];
    for (std::size_t i = 0; i < pat.rows.size(); ++i) rows[i] = pat.rows[i];
    d->system->sparse_jacobian(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(fy), n},
                               {SUNSparseMatrix_Data(J), pat.rows.size()});
    return 0;
  } catch (...) {
    if (!d->error) d->error = std::current_exception();
    return -1;
  }
}

}  // namespace

struct OdeSolver::Handles {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  std::string last_error;
  CallbackData callback;

  ~Handles() {
    if (mem) CVodeFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

OdeSolver::OdeSolver(OdeSystem& system, double t0, std::span<const double> y0,
                     SolverOptions options)
    : system_(&system),
      options_(options),
      n_(system.size()),
      root_count_(system.root_count()),
      h_(std::make_unique<Handles>()),
      t_(t0) {
  const auto n = static_cast<sunindextype>(system.size());
  if (y0.size() != system.size()) throw SolverError("initial state has the wrong size");
  check(SUNContext_Create(nullptr, &h_->ctx), "SUNContext_Create");
  h_->y = check_ptr(N_VNew_Serial(n, h_->ctx), "N_VNew_Serial");
  if (options.own_ops) detail::install_own_vector_ops(h_->y);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(h_->y));
  h_->callback.system = system_;
  h_->mem = check_ptr(CVodeCreate(CV_BDF, h_->ctx), "CVodeCreate");
  check(CVodeSetErrHandlerFn(h_->mem, error_handler, &h_->last_error), "CVodeSetErrHandlerFn");
  check(CVodeInit(h_->mem, rhs_trampoline, t0, h_->y), "CVodeInit");
  check(CVodeSetUserData(h_->mem, &h_->callback), "CVodeSetUserData");
  check(CVodeSStolerances(h_->mem, options.relative_tolerance, options.absolute_tolerance),
        "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(h_->mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step_s > 0)
    check(CVodeSetMaxStep(h_->mem, options.max_step_s), "CVodeSetMaxStep");
  if (options.sparse) {
    if (!system.has_sparse_jacobian())
      throw SolverError("the sparse solver needs a system with a sparse Jacobian");
    h_->callback.pattern = system.sparse_pattern();
    const auto& pat = h_->callback.pattern;
    if (pat.col_start.size() != system.size() + 1 ||
        pat.col_start.back() != static_cast<std::int64_t>(pat.rows.size()))
      throw SolverError("the system's sparse pattern does not match its size");
    h_->a = check_ptr(
        SUNSparseMatrix(n, n, static_cast<sunindextype>(pat.rows.size()), CSC_MAT, h_->ctx),
        "SUNSparseMatrix");
    if (options.own_ops) detail::install_own_sparse_ops(h_->a);
    h_->ls = check_ptr(SUNLinSol_KLU(h_->y, h_->a, h_->ctx), "SUNLinSol_KLU");
  } else if (options.banded()) {
    h_->a = check_ptr(SUNBandMatrix(n, static_cast<sunindextype>(options.upper_bandwidth),
                                    static_cast<sunindextype>(options.lower_bandwidth), h_->ctx),
                      "SUNBandMatrix");
    h_->ls = check_ptr(SUNLinSol_Band(h_->y, h_->a, h_->ctx), "SUNLinSol_Band");
  } else {
    h_->a = check_ptr(SUNDenseMatrix(n, n, h_->ctx), "SUNDenseMatrix");
    h_->ls = check_ptr(SUNLinSol_Dense(h_->y, h_->a, h_->ctx), "SUNLinSol_Dense");
  }
  check(CVodeSetLinearSolver(h_->mem, h_->ls, h_->a), "CVodeSetLinearSolver");
  if (options.sparse) check(CVodeSetJacFn(h_->mem, jac_trampoline), "CVodeSetJacFn");
  if (system.root_count() > 0) {
    check(CVodeRootInit(h_->mem, static_cast<int>(system.root_count()), root_trampoline),
          "CVodeRootInit");
  }
}

OdeSolver::~OdeSolver() = default;

AdvanceResult OdeSolver::advance_to(double t_target, double t_stop) {
  AdvanceResult r;
  if (t_target <= t_) {
    r.t = t_;
    return r;
  }
  if (!(t_stop >= t_target)) throw SolverError("advance_to: t_stop is before t_target");
  check(CVodeSetStopTime(h_->mem, t_stop), "CVodeSetStopTime");
  realtype t_reached = t_;
  const int flag = CVode(h_->mem, t_target, h_->y, &t_reached, CV_NORMAL);
  if (h_->callback.error) {
    // A callback threw: CVODE has returned, so the exception can now propagate. The
    // integrator state is left as CVODE left it; reinitialize() before reusing it.
    auto e = std::exchange(h_->callback.error, nullptr);
    std::rethrow_exception(e);
  }
  if (flag < 0)
    throw SolverError("CVODE failed (flag " + std::to_string(flag) + "): " + h_->last_error);
  t_ = t_reached;
  r.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    r.root = true;
    r.crossed.assign(root_count_, 0);
    check(CVodeGetRootInfo(h_->mem, r.crossed.data()), "CVodeGetRootInfo");
  }
  return r;
}

void OdeSolver::reinitialize(double t0, std::span<const double> y0) {
  if (y0.size() != n_) throw SolverError("state has the wrong size");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(h_->y));
  check(CVodeReInit(h_->mem, t0, h_->y), "CVodeReInit");
  t_ = t0;
  ++reinits_;
}

void OdeSolver::rebind(OdeSystem& system, double t0, std::span<const double> y0) {
  if (system.size() != n_ || system.root_count() != root_count_)
    throw SolverError("rebind: the system's size or root count differs");
  if (options_.sparse) {
    const auto pat = system.sparse_pattern();
    if (pat.col_start != h_->callback.pattern.col_start || pat.rows != h_->callback.pattern.rows)
      throw SolverError("rebind: the system's sparse pattern differs");
  }
  system_ = &system;
  h_->callback.system = system_;
  h_->callback.error = nullptr;
  h_->last_error.clear();
  reinitialize(t0, y0);
  reinits_ = 0;
}

std::span<const double> OdeSolver::state() const {
  return {N_VGetArrayPointer(h_->y), n_};
}

SolverCounters OdeSolver::counters() const {
  SolverCounters c;
  check(CVodeGetNumSteps(h_->mem, &c.steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(h_->mem, &c.rhs_evaluations), "CVodeGetNumRhsEvals");
  check(CVodeGetNumGEvals(h_->mem, &c.root_evaluations), "CVodeGetNumGEvals");
  c.reinitializations = reinits_;
  return c;
}

}  // namespace gremlins::robot
