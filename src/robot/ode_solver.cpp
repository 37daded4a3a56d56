#include "robot/ode_solver.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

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

int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* sys = static_cast<OdeSystem*>(user);
  const auto n = static_cast<std::size_t>(N_VGetLength(y));
  sys->derivatives(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(ydot), n});
  return 0;
}

int root_trampoline(realtype t, N_Vector y, realtype* g, void* user) {
  auto* sys = static_cast<OdeSystem*>(user);
  const auto n = static_cast<std::size_t>(N_VGetLength(y));
  sys->roots(t, {N_VGetArrayPointer(y), n}, {g, sys->root_count()});
  return 0;
}

}  // namespace

struct OdeSolver::Handles {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  std::string last_error;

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
    : system_(system), h_(std::make_unique<Handles>()), t_(t0) {
  const auto n = static_cast<sunindextype>(system.size());
  if (y0.size() != system.size()) throw SolverError("initial state has the wrong size");
  check(SUNContext_Create(nullptr, &h_->ctx), "SUNContext_Create");
  h_->y = check_ptr(N_VNew_Serial(n, h_->ctx), "N_VNew_Serial");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(h_->y));
  h_->mem = check_ptr(CVodeCreate(CV_BDF, h_->ctx), "CVodeCreate");
  check(CVodeSetErrHandlerFn(h_->mem, error_handler, &h_->last_error), "CVodeSetErrHandlerFn");
  check(CVodeInit(h_->mem, rhs_trampoline, t0, h_->y), "CVodeInit");
  check(CVodeSetUserData(h_->mem, &system_), "CVodeSetUserData");
  check(CVodeSStolerances(h_->mem, options.relative_tolerance, options.absolute_tolerance),
        "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(h_->mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step_s > 0)
    check(CVodeSetMaxStep(h_->mem, options.max_step_s), "CVodeSetMaxStep");
  if (options.banded()) {
    h_->a = check_ptr(SUNBandMatrix(n, static_cast<sunindextype>(options.upper_bandwidth),
                                    static_cast<sunindextype>(options.lower_bandwidth), h_->ctx),
                      "SUNBandMatrix");
    h_->ls = check_ptr(SUNLinSol_Band(h_->y, h_->a, h_->ctx), "SUNLinSol_Band");
  } else {
    h_->a = check_ptr(SUNDenseMatrix(n, n, h_->ctx), "SUNDenseMatrix");
    h_->ls = check_ptr(SUNLinSol_Dense(h_->y, h_->a, h_->ctx), "SUNLinSol_Dense");
  }
  check(CVodeSetLinearSolver(h_->mem, h_->ls, h_->a), "CVodeSetLinearSolver");
  if (system.root_count() > 0) {
    check(CVodeRootInit(h_->mem, static_cast<int>(system.root_count()), root_trampoline),
          "CVodeRootInit");
  }
}

OdeSolver::~OdeSolver() = default;

AdvanceResult OdeSolver::advance_to(double t_target) {
  AdvanceResult r;
  if (t_target <= t_) {
    r.t = t_;
    return r;
  }
  check(CVodeSetStopTime(h_->mem, t_target), "CVodeSetStopTime");
  realtype t_reached = t_;
  const int flag = CVode(h_->mem, t_target, h_->y, &t_reached, CV_NORMAL);
  if (flag < 0)
    throw SolverError("CVODE failed (flag " + std::to_string(flag) + "): " + h_->last_error);
  t_ = t_reached;
  r.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    r.root = true;
    r.crossed.assign(system_.root_count(), 0);
    check(CVodeGetRootInfo(h_->mem, r.crossed.data()), "CVodeGetRootInfo");
  }
  return r;
}

void OdeSolver::reinitialize(double t0, std::span<const double> y0) {
  if (y0.size() != system_.size()) throw SolverError("state has the wrong size");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(h_->y));
  check(CVodeReInit(h_->mem, t0, h_->y), "CVodeReInit");
  t_ = t0;
  ++reinits_;
}

std::span<const double> OdeSolver::state() const {
  return {N_VGetArrayPointer(h_->y), system_.size()};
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
