#include "behavior/gait_executor.hpp"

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
  if (log_) log_("state " + std::to_string(s));
  const auto& st = table_.states[static_cast<std::size_t>(s)];
  for (int k = 1; k <= plant_.robots(); ++k)
    plant_.command_lift(k, st.lifts[static_cast<std::size_t>(k - 1)] ? 1 : -1);
  plant_.command_drive(st.forward);
  else_mark_ = -1;
  plant_.mark_odometry(-1);
  if (lift_armed_) sim_.cancel(lift_watchdog_);
  if (state_armed_) sim_.cancel(state_watchdog_);
  lift_armed_ = false;
  if (!settled()) {
    lift_watchdog_ = sim_.schedule(des::Time::from_seconds(p_.lift_timeout_s), [this] {
      lift_armed_ = false;
      if (!settled()) stop(Stop::lift_timeout);
    });
    lift_armed_ = true;
  }
  state_watchdog_ = sim_.schedule(des::Time::from_seconds(p_.state_timeout_s), [this] {
    state_armed_ = false;
    stop(Stop::state_timeout);
  });
  state_armed_ = true;
  evaluate();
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
