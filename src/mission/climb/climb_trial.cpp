#include "mission/climb/climb_trial.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "mission/climb/climb_outcome.hpp"
#include "mission/climb/climb_watchdog.hpp"
#include "robot/chain_plant.hpp"

namespace gremlins::mission {

using namespace robot;
using namespace behavior;

namespace {

using Mode = ChainPlant::Mode;
using Field = ChainPlant::Field;
using climb_detail::fixed2;

// How far ahead [s] the plant is integrated at most, from a restart or the last horizon.
// A root (a plant event) ends the interval earlier; without one the trial re-plans from
// the horizon, so this bounds only how long an uneventful interval is. Trace samples
// (trace_dt_s > 0) are interpolated inside an interval and do not end it.
constexpr double kHorizonS = 120.0;

}  // namespace

class ClimbTrial::Impl final : private GaitPlant {
 public:
  Impl(des::Simulator& sim, const ClimbParams& p, const des::RandomStreams& streams,
       const std::string& prefix, bool log_events, ClimbWorkspace* workspace)
      : p_(p),
        log_(log_events),
        sim_(sim),
        plant_(make_bodies(p.robots, p.body, p.variation, p.randomize, p.start_dod, streams, prefix,
                           result_.initial_dod),
               world::Staircase(p.stairs), p.pitch_m, p.body.wheel_radius_m,
               p.body.rolling_coefficient, p.opposed_motion_load_n, p.body.speed_epsilon,
               p.coupling_stiffness_n_per_m, p.coupling_slip_force_n),
        faults_(p.faults, p.randomize, plant_.robots(), streams, prefix),
        slowest_lifts_(slowest_lift_motors(p.body.lift_motor, p.variation)),
        executor_(
            sim, p.gait, p.executor, *this, [this](GaitExecutor::Stop why) { on_stop(why); },
            [this](const std::string& what) {
              // Logged after the state's watchdogs are armed.
              if (log_ && !result_.steps.empty() && what.rfind("state ", 0) == 0) {
                result_.steps.back().lift_watchdog_s = executor_.lift_limit_s();
                result_.steps.back().state_watchdog_s = executor_.state_limit_s();
              }
              this->log(what, 0);
            }) {
    const std::size_t n = plant_.robots();
    y_.assign(plant_.size(), 0.0);
    for (std::size_t k = 0; k < n; ++k)
      field(k, Field::charge_drawn) =
          result_.initial_dod[k] * plant_.body(k).battery.params().capacity_ah;
    lift_at_.assign(n, -1);
    jammed_.assign(n, 0);
    opto_missed_.assign(n, 0);
    stuck_.assign(n, 0);
    stuck_f_.assign(n, 0);
    stuck_s_.assign(n, 0);
    // The initial state is the first one seen (a trial can end before its first plant
    // event: a brown-out at the start).
    for (std::size_t k = 0; k < n; ++k) result_.min_bus_v.push_back(plant_.bus_v(y_, k));
    solver_ = make_solver(workspace);
  }

  void start() {
    start_ = sim_.now();
    events_before_ = sim_.stats().executed;
    for (std::size_t k = 0; k < n(); ++k) {
      if (plant_.bus_v(y_, k) < plant_.body(k).brownout_v) {
        brown_out(k, "at the start");
        return;
      }
    }
    executor_.start();
    if (!finished_) plan(true);
  }

  bool finished() const { return finished_; }
  const ClimbResult& result() const { return result_; }

  void fail(ClimbOutcome outcome, const std::string& mechanism, const std::string& cause) {
    finish(outcome, mechanism, cause);
  }

 private:
  Mode& mode() { return plant_.mode(); }
  ChainPlant::RobotMode& rm(std::size_t k) { return plant_.mode().robots[k]; }
  const ChainPlant::RobotMode& rm(std::size_t k) const { return plant_.mode().robots[k]; }
  std::size_t n() const { return plant_.robots(); }
  double& field(std::size_t k, Field f) { return y_[ChainPlant::at(k, f)]; }
  double field(std::size_t k, Field f) const { return y_[ChainPlant::at(k, f)]; }
  const world::Staircase& stairs() const { return plant_.stairs(); }
  double now_s() const { return (sim_.now() - start_).to_seconds(); }

  // The workspace's solver, rebound to this trial's plant, if it has the same shape and
  // options; otherwise a new one (kept in the workspace for the next trial).
  OdeSolver* make_solver(ClimbWorkspace* w) {
    auto& slot = w ? w->solver : own_solver_;
    if (slot && slot->options() == p_.solver && slot->size() == plant_.size()) {
      slot->rebind(plant_, 0.0, y_);
    } else {
      slot = std::make_unique<OdeSolver>(plant_, 0.0, y_, p_.solver);
    }
    return slot.get();
  }

  // Totals, once the trial has ended.
  void finalize() {
    result_.kernel_events = sim_.stats().executed - events_before_;
    const auto c = solver_->counters();
    result_.solver.steps += c.steps;
    result_.solver.rhs_evaluations += c.rhs_evaluations;
    result_.solver.root_evaluations += c.root_evaluations;
    result_.solver.reinitializations = c.reinitializations;
    for (std::size_t k = 0; k < n(); ++k) result_.bodies.push_back(plant_.body(k));
    for (std::size_t k = 0; k < n(); ++k)
      result_.charge_used_ah.push_back(field(k, Field::charge_drawn) -
                                       result_.initial_dod[k] *
                                           plant_.body(k).battery.params().capacity_ah);
  }

  void log(const std::string& what, int robot) {
    if (log_)
      result_.events.push_back({(sim_.now() - start_).count_ns(), t_, what, robot,
                                result_.solver.steps + solver_->counters().steps});
  }

  void sample() {
    if (p_.trace_dt_s <= 0 || !p_.keep_trace) return;
    TraceSample s;
    s.t = t_;
    s.state = executor_.state();
    s.x = y_[plant_.x_index()];
    for (std::size_t k = 0; k < n(); ++k) {
      s.base_z.push_back(plant_.base_z(y_, k));
      s.lift_ext.push_back(plant_.body(k).lift.extension(field(k, Field::nut_travel)));
      s.lift_current.push_back(rm(k).lift_cmd * field(k, Field::lift_current));
      s.drive_current.push_back(mode().forward ? field(k, Field::drive_current) : 0.0);
      s.bus_v.push_back(plant_.bus_v(y_, k));
      s.charge_ah.push_back(field(k, Field::charge_drawn) -
                            result_.initial_dod[k] * plant_.body(k).battery.params().capacity_ah);
    }
    result_.trace.push_back(std::move(s));
  }

  // Restarts the integration from (t_, y_) after a mode change (reinit = true) or
  // continues it, and schedules the next plant event as a kernel event.
  void plan(bool reinit) {
    if (finished_) return;
    if (reinit) {
      // A mode change can put a bus below the threshold at once (a motor switched on);
      // CVODE's root needs a sign change, so that case is caught here.
      for (std::size_t k = 0; k < n(); ++k) {
        if (plant_.bus_v(y_, k) < plant_.body(k).brownout_v) {
          brown_out(k, "at a mode change");
          return;
        }
      }
      plant_.refresh(y_);
      if (p_.record_segments) result_.segments.push_back({t_, t_, y_, y_, mode()});
      const auto c = solver_->counters();
      result_.solver.steps += c.steps;
      result_.solver.rhs_evaluations += c.rhs_evaluations;
      result_.solver.root_evaluations += c.root_evaluations;
      solver_->reinitialize(t_, y_);
    }
    // Steps never cross the horizon, kHorizonS from the last restart or horizon;
    // trace samples are read from CVODE's interpolant on the way, so tracing does not
    // shorten the steps (the step sequence is the untraced one but for the first step
    // after a restart, whose size CVODE estimates from the distance to the first sample).
    if (reinit || t_ >= stop_) stop_ = t_ + kHorizonS;
    const double until = p_.trace_dt_s > 0 ? std::min(t_ + p_.trace_dt_s, stop_) : stop_;
    AdvanceResult r;
    try {
      r = solver_->advance_to(until, stop_);
    } catch (const SolverError& e) {
      finish(ClimbOutcome::stalled, "solver-failure", std::string("solver failure: ") + e.what());
      return;
    }
    const auto when = std::max(sim_.now(), start_ + des::Time::from_seconds(r.t));
    if (r.root) {
      crossed_ = r.crossed;
      pending_ = sim_.schedule_at(when, [this] {
        pending_armed_ = false;
        on_root();
      });
    } else {
      pending_ = sim_.schedule_at(when, [this] {
        pending_armed_ = false;
        on_horizon();
      });
    }
    pending_armed_ = true;
  }

  void sync() {
    t_ = solver_->time();
    const auto s = solver_->state();
    std::copy(s.begin(), s.end(), y_.begin());
    for (std::size_t k = 0; k < n(); ++k)
      result_.min_bus_v[k] = std::min(result_.min_bus_v[k], plant_.bus_v(y_, k));
    if (p_.record_segments && !result_.segments.empty()) {
      result_.segments.back().t1 = t_;
      result_.segments.back().y1 = y_;
    }
  }

  void on_horizon() {
    sync();
    sample();
    plan(false);
  }

  void on_root() {
    sync();
    const auto crossed = crossed_;
    for (std::size_t k = 0; k < n() && !finished_; ++k) {
      const int* c = &crossed[ChainPlant::kRootsPerRobot * k];
      if (c[ChainPlant::brownout] < 0) {
        brown_out(k, "");
        return;
      }
      if (c[ChainPlant::jam] != 0) on_jam(k);
      if (c[ChainPlant::limit] != 0) on_limit(k);
      if (c[ChainPlant::touchdown] != 0) on_touchdown(k);
      if (c[ChainPlant::clearance] != 0) on_clearance(k);
      if (c[ChainPlant::face] != 0) on_face(k);
    }
    if (crossed[ChainPlant::kRootsPerRobot * n()] != 0) log("else distance", 0);
    after_change();
  }

  void after_change() {
    if (finished_) return;
    resolve_contacts();
    sample();
    executor_.evaluate();
    plan(true);
  }

  bool sensor_f(std::size_t k) const { return plant_.mode().robots[k].contact; }
  bool sensor_s(std::size_t k) const {
    const auto& m = plant_.mode().robots[k];
    return m.front_level > m.level;
  }
  // A sensor change of robot k: with the stuck-switch hazard the executor keeps seeing the
  // values from before the change.
  void sensor_change(std::size_t k, bool old_f, bool old_s) {
    if (stuck_[k]) return;
    if (faults_.switch_sticks(k)) {
      stuck_[k] = 1;
      stuck_f_[k] = old_f;
      stuck_s_[k] = old_s;
      log("switch stuck", static_cast<int>(k + 1));
    }
  }
  bool read(std::size_t k, GaitSensor s) const {
    if (stuck_[k]) return s == GaitSensor::front_bumper ? stuck_f_[k] : stuck_s_[k];
    return s == GaitSensor::front_bumper ? sensor_f(k) : sensor_s(k);
  }

  void on_jam(std::size_t k) {
    rm(k).lift_frozen = true;
    rm(k).jam_u = -1;
    field(k, Field::lift_speed) = 0;
    log(jammed_[k] == 1 ? "lift jammed" : "shaft coupling failed", static_cast<int>(k + 1));
  }

  void on_limit(std::size_t k) {
    auto& m = rm(k);
    const int dir = m.lift_cmd;
    if (dir == 0) return;
    const double limit_u = dir > 0 ? plant_.body(k).lift.travel() : 0.0;
    if (faults_.opto_misses(k)) {
      // The opto does not trigger: the lift runs into its end stop and stalls there.
      opto_missed_[k] = dir;
      m.lift_frozen = true;
      field(k, Field::lift_speed) = 0;
      field(k, Field::nut_travel) = limit_u;
      log(dir > 0 ? "extended opto missed" : "retracted opto missed", static_cast<int>(k + 1));
      return;
    }
    m.lift_cmd = 0;
    m.jam_u = -1;
    field(k, Field::lift_current) = field(k, Field::lift_speed) = 0;
    field(k, Field::nut_travel) = limit_u;
    lift_at_[k] = dir;
    if (dir < 0) {
      m.grounded = true;
      m.offset = 0;
    }
    log(dir > 0 ? "extended limit" : "retracted limit", static_cast<int>(k + 1));
  }

  void on_touchdown(std::size_t k) {
    auto& m = rm(k);
    const bool f = sensor_f(k), s = sensor_s(k);
    if (m.front_level > m.level) {
      m.level = m.front_level;
      m.offset = plant_.body(k).lift.extension(field(k, Field::nut_travel));
      log("landed on level " + std::to_string(m.level), static_cast<int>(k + 1));
    } else {
      log("touchdown", static_cast<int>(k + 1));
    }
    m.grounded = true;
    sensor_change(k, f, s);
  }

  void on_clearance(std::size_t k) {
    auto& m = rm(k);
    const bool f = sensor_f(k), s = sensor_s(k);
    m.contact = false;
    m.front_level += 1;
    log("cleared riser " + std::to_string(m.front_level), static_cast<int>(k + 1));
    sensor_change(k, f, s);
  }

  void on_face(std::size_t k) { touch_face(k); }

  void touch_face(std::size_t k) {
    auto& m = rm(k);
    const int next = m.front_level + 1;
    const bool f = sensor_f(k), s = sensor_s(k);
    if (plant_.base_z(y_, k) >= stairs().level_z(next) - 1e-12) {
      m.front_level = next;
      log("passed over riser " + std::to_string(next), static_cast<int>(k + 1));
    } else {
      m.contact = true;
      y_[plant_.x_index()] = stairs().face_x(next) + static_cast<double>(k) * plant_.pitch();
      y_[plant_.drive_speed_index()] = 0;
      if (faults_.bumper_snags(k)) {
        m.snagged = true;
        log("bumper caught on riser", static_cast<int>(k + 1));
      }
      log("contact riser " + std::to_string(next), static_cast<int>(k + 1));
    }
    sensor_change(k, f, s);
  }

  // Robots whose front sits on a riser within round-off (several fronts meet risers at
  // once when the pitch meshes with the tread) are put in contact or over the edge here.
  void resolve_contacts() {
    for (std::size_t k = 0; k < n(); ++k) {
      auto& m = rm(k);
      while (!m.contact && m.front_level < stairs().count() &&
             plant_.front_x(y_, k) >= stairs().face_x(m.front_level + 1) - 1e-9) {
        touch_face(k);
      }
    }
    if (mode().blocked()) y_[plant_.drive_speed_index()] = 0;
  }

  // GaitPlant: what the executor sees.
  int robots() const override { return static_cast<int>(n()); }
  bool read_switch(int robot, GaitSensor s) const override {
    return read(static_cast<std::size_t>(robot - 1), s);
  }
  int lift_limit(int robot) const override { return lift_at_[static_cast<std::size_t>(robot - 1)]; }
  double odometry_m() const override { return y_[plant_.x_index()]; }
  bool drive_blocked() const override { return plant_.mode().blocked(); }
  void mark_odometry(double x_m) override { plant_.mode().else_x = x_m; }

  // The watchdogs' nominal moves (mission/climb/climb_watchdog.hpp).
  double nominal_lift_move_s(int robot) override {
    return climb_detail::nominal_lift_move_s(plant_, y_, p_, slowest_lifts_,
                                             static_cast<std::size_t>(robot - 1));
  }
  double nominal_drive_s(double extra_m) override {
    return climb_detail::nominal_drive_s(plant_, y_, p_, extra_m);
  }

  void command_lift(int robot, int target) override {
    const auto k = static_cast<std::size_t>(robot - 1);
    auto& m = rm(k);
    if (m.lift_cmd == target || (m.lift_cmd == 0 && lift_at_[k] == target)) return;
    // A new lift move.
    const double u = field(k, Field::nut_travel);
    const double travel = plant_.body(k).lift.travel();
    if (m.lift_cmd != 0 && !m.lift_frozen) field(k, Field::lift_speed) = 0;  // reversal
    m.lift_cmd = target;
    lift_at_[k] = 0;
    if (target > 0 && m.grounded) {
      m.grounded = false;
      m.offset = plant_.body(k).lift.extension(u);
    }
    if (!m.lift_frozen && m.jam_u < 0) {
      if (const auto fault = faults_.lift_move(k)) {
        const double f = fault->fraction;
        m.jam_u = target > 0 ? u + f * (travel - u) : u * (1 - f);
        jammed_[k] = fault->jam ? 1 : 2;
      }
    }
  }

  void command_drive(bool forward) override {
    if (forward && !mode().forward) drive_started();
    if (!forward && mode().forward) {
      for (std::size_t k = 0; k < n(); ++k) field(k, Field::drive_current) = 0;
    }
    mode().forward = forward;
    // The executor commands the drive last on entering a state, after every lift.
    if (log_) {
      GaitStep step{t_, executor_.state(), y_[plant_.x_index()], {}};
      for (std::size_t k = 0; k < n(); ++k) step.lifts.push_back(rm(k).lift_cmd);
      result_.steps.push_back(std::move(step));
    }
  }

  // The coupling hazard: it may disengage some time after the drive starts.
  void drive_started() {
    const auto dt = faults_.coupling_disengages_after_s();
    if (!dt) return;
    // The earliest pending disengagement is the one that matters.
    const des::Time at = sim_.now() + des::Time::from_seconds(*dt);
    if (!coupling_armed_ || at < coupling_at_) {
      if (coupling_armed_) sim_.cancel(coupling_);
      coupling_armed_ = true;
      coupling_at_ = at;
      coupling_ = sim_.schedule_at(at, [this] {
        coupling_armed_ = false;
        finish(ClimbOutcome::sensor, "coupling-disengaged", "coupling disengaged");
      });
    }
  }

  // The executor stopped: classify by what is present in the model.
  void on_stop(GaitExecutor::Stop why) {
    const auto o = climb_detail::classify_stop(
        why, {plant_, y_, jammed_, opto_missed_, stuck_, executor_.lift_limit_s()});
    finish(o.outcome, o.mechanism, o.cause, o.robot);
  }

  void brown_out(std::size_t k, const std::string& when) {
    log("brown-out", static_cast<int>(k + 1));
    finish(ClimbOutcome::power, "brown-out",
           "robot " + std::to_string(k + 1) + " battery drained (brown-out at " +
               fixed2(plant_.bus_v(y_, k)) + " V" + (when.empty() ? "" : ", " + when) + ")",
           static_cast<int>(k + 1));
  }

  void finish(ClimbOutcome outcome, const std::string& mechanism, const std::string& cause,
              int robot = 0) {
    if (finished_) return;
    finished_ = true;
    executor_.halt();
    if (pending_armed_) sim_.cancel(pending_);
    if (coupling_armed_) sim_.cancel(coupling_);
    pending_armed_ = coupling_armed_ = false;
    result_.outcome = outcome;
    result_.mechanism = mechanism;
    result_.cause = cause;
    result_.failed_robot = robot;
    result_.exposure = faults_.exposure();
    result_.time_s = now_s();
    result_.final_state = executor_.state();
    result_.transitions = executor_.transitions();
    const int count = stairs().count();
    result_.stair_reached =
        outcome == ClimbOutcome::success ? count : std::min(count, rm(n() - 1).level + 1);
    log(std::string("finish: ") + outcome_name(outcome), 0);
    finalize();
  }

  const ClimbParams& p_;
  bool log_;
  des::Simulator& sim_;
  ClimbResult result_;
  ChainPlant plant_;
  std::unique_ptr<OdeSolver> own_solver_;  // without a workspace
  OdeSolver* solver_ = nullptr;
  ClimbFaults faults_;
  std::vector<MotorParams> slowest_lifts_;  // the watchdogs' lift motors (body.hpp)
  GaitExecutor executor_;
  des::Time start_{};
  std::uint64_t events_before_ = 0;
  des::EventId pending_{}, coupling_{};
  des::Time coupling_at_{};
  bool pending_armed_ = false, coupling_armed_ = false;
  std::vector<double> y_;
  double t_ = 0;
  double stop_ = 0;  // the integration's horizon: no step crosses it
  std::vector<int> crossed_;
  std::vector<int> lift_at_, jammed_, opto_missed_, stuck_, stuck_f_, stuck_s_;
  bool finished_ = false;
};

ClimbTrial::ClimbTrial(des::Simulator& sim, const ClimbParams& p, const des::RandomStreams& streams,
                       const std::string& prefix, bool log_events, ClimbWorkspace* workspace)
    : impl_(std::make_unique<Impl>(sim, p, streams, prefix, log_events, workspace)) {}
ClimbTrial::~ClimbTrial() = default;

const char* outcome_name(ClimbOutcome o) {
  switch (o) {
    case ClimbOutcome::success:
      return "success";
    case ClimbOutcome::power:
      return "power";
    case ClimbOutcome::mechanical:
      return "mechanical";
    case ClimbOutcome::sensor:
      return "sensor";
    case ClimbOutcome::stalled:
      return "stalled";
    case ClimbOutcome::dead_robot:
      return "dead_robot";
  }
  return "?";
}

void ClimbTrial::fail(ClimbOutcome outcome, const std::string& mechanism,
                      const std::string& cause) {
  impl_->fail(outcome, mechanism, cause);
}
void ClimbTrial::start() {
  impl_->start();
}
bool ClimbTrial::finished() const {
  return impl_->finished();
}
const ClimbResult& ClimbTrial::result() const {
  return impl_->result();
}

ClimbResult run_climb_trial(des::Simulator& sim, const ClimbParams& p,
                            const des::RandomStreams& streams, const std::string& prefix,
                            bool log_events, ClimbWorkspace* workspace) {
  ClimbTrial trial(sim, p, streams, prefix, log_events, workspace);
  trial.start();
  while (!trial.finished() && sim.step()) {
  }
  return trial.result();
}

}  // namespace gremlins::mission
