#include "behavior/gait_executor.hpp"

#include <algorithm>
#include <utility>

namespace gremlins::behavior {

GaitExecutor::GaitExecutor(des::Simulator& sim, const GaitTable& table, const ExecutorParams& p,
                           GaitPlant& plant, StopHandler on_stop, Logger log)
    : sim_(sim),
      table_(table),
      p_(p),
      plant_(plant),
      on_stop_(std::move(on_stop)),
      log_(std::move(log)) {}

GaitExecutor::~GaitExecutor() {
  cancel_watchdogs();
}

void GaitExecutor::start() {
  if (started_) return;
  started_ = true;
  time_limit_ = sim_.schedule(des::Time::from_seconds(p_.max_time_s), [this] {
    time_armed_ = false;
    stop(Stop::time_limit);
  });
  time_armed_ = true;
  enter_state(0);
}

bool GaitExecutor::settled() const {
  const auto& st = table_.states[static_cast<std::size_t>(state_)];
  for (int k = 1; k <= plant_.robots(); ++k)
    if (plant_.lift_limit(k) != (st.lifts[static_cast<std::size_t>(k - 1)] ? 1 : -1)) return false;
  return true;
}

void GaitExecutor::cancel_watchdogs() {
  if (lift_armed_) sim_.cancel(lift_watchdog_);
  if (state_armed_) sim_.cancel(state_watchdog_);
  if (time_armed_) sim_.cancel(time_limit_);
  lift_armed_ = state_armed_ = time_armed_ = false;
}

void GaitExecutor::halt() {
  if (halted_) return;
  halted_ = true;
  cancel_watchdogs();
  plant_.mark_odometry(-1);
}

void GaitExecutor::stop(Stop why) {
  if (halted_) return;
  halt();
  if (on_stop_) on_stop_(why);
}

void GaitExecutor::enter_state(int s) {
  if (halted_) return;
  if (last_instant_ != sim_.now()) {
    last_instant_ = sim_.now();
    transitions_at_instant_ = 0;
  }
  if (++transitions_at_instant_ > 64) return stop(Stop::loop);
  state_ = s;
  ++transitions_;
  const auto& st = table_.states[static_cast<std::size_t>(s)];
  for (int k = 1; k <= plant_.robots(); ++k)
    plant_.command_lift(k, st.lifts[static_cast<std::size_t>(k - 1)] ? 1 : -1);
  plant_.command_drive(st.forward);
  else_mark_ = -1;
  plant_.mark_odometry(-1);
  if (lift_armed_) sim_.cancel(lift_watchdog_);
  if (state_armed_) sim_.cancel(state_watchdog_);
  lift_armed_ = false;
  arm_watchdogs(st);
  if (log_) log_("state " + std::to_string(s));
  state_armed_ = true;
  evaluate();
}

void GaitExecutor::arm_watchdogs(const GaitState& st) {
  // The longest lift move this state makes, and the drive it may need.
  double moves = 0;
  for (int k = 1; k <= plant_.robots(); ++k)
    if (plant_.lift_limit(k) != (st.lifts[static_cast<std::size_t>(k - 1)] ? 1 : -1))
      moves = std::max(moves, plant_.nominal_lift_move_s(k));
  const double drive = plant_.nominal_drive_s(st.else_next >= 0 ? st.else_after_m : 0.0);
  // Beyond the time limit a watchdog means nothing; an impossible move (infinite) too.
  const double cap = p_.max_time_s;
  lift_limit_s_ =
      std::min(cap, p_.lift_timeout_s > 0 ? p_.lift_timeout_s : p_.watchdog_margin * moves);
  state_limit_s_ =
      std::min(cap, p_.state_timeout_s > 0 ? p_.state_timeout_s
                                           : lift_limit_s_ + p_.watchdog_margin * drive);
  if (!settled()) {
    lift_watchdog_ = sim_.schedule(des::Time::from_seconds(lift_limit_s_), [this] {
      lift_armed_ = false;
      if (!settled()) stop(Stop::lift_timeout);
    });
    lift_armed_ = true;
  }
  state_watchdog_ = sim_.schedule(des::Time::from_seconds(state_limit_s_), [this] {
    state_armed_ = false;
    stop(Stop::state_timeout);
  });
}

void GaitExecutor::evaluate() {
  if (halted_ || !started_ || !settled()) return;
  if (lift_armed_) {
    sim_.cancel(lift_watchdog_);
    lift_armed_ = false;
  }
  const auto& st = table_.states[static_cast<std::size_t>(state_)];
  for (const auto& c : st.transitions) {
    if (plant_.read_switch(c.robot, c.sensor) == c.actuated) return enter_state(c.next);
  }
  if (st.done) return stop(Stop::done);
  if (st.else_next >= 0) {
    const double x = plant_.odometry_m();
    const bool moving = st.forward && !plant_.drive_blocked();
    if (!moving || (else_mark_ >= 0 && x >= else_mark_ - 1e-9)) {
      enter_state(st.else_next);
    } else if (else_mark_ < 0) {
      else_mark_ = x + st.else_after_m;
      plant_.mark_odometry(else_mark_);
    }
  }
}

}  // namespace gremlins::behavior
