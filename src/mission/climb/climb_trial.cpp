#include "mission/climb/climb_trial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "robot/chain_plant.hpp"

namespace gremlins::mission {

using namespace robot;
using namespace behavior;

namespace {

using Mode = ChainPlant::Mode;
using Field = ChainPlant::Field;

}  // namespace

class ClimbTrial::Impl final : private GaitPlant {
 public:
  Impl(des::Simulator& sim, const ClimbParams& p, const des::RandomStreams& streams,
       const std::string& prefix, bool log_events)
      : p_(p),
        log_(log_events),
        sim_(sim),
        plant_(make_bodies(p.robots, p.body, p.variation, p.randomize, p.start_dod, streams, prefix,
                           result_.initial_dod),
               world::Staircase(p.stairs), p.pitch_m, p.body.wheel_radius_m,
               p.body.rolling_coefficient, p.opposed_motion_load_n, p.body.speed_epsilon,
               p.coupling_stiffness_n_per_m, p.coupling_slip_force_n),
        chain_rng_(streams.stream(prefix + "chain/faults")),
        executor_(
            sim, p.gait, p.executor, *this, [this](GaitExecutor::Stop why) { on_stop(why); },
            [this](const std::string& what) { this->log(what, 0); }) {
    const std::size_t n = plant_.robots();
    for (std::size_t k = 0; k < n; ++k)
      robot_rng_.push_back(streams.stream(prefix + "robot/" + std::to_string(k + 1) + "/faults"));
    y_.assign(plant_.size(), 0.0);
    for (std::size_t k = 0; k < n; ++k)
      y_[ChainPlant::at(k, Field::charge_drawn)] =
          result_.initial_dod[k] * plant_.body(k).battery.params().capacity_ah;
    lift_at_.assign(n, -1);
    jammed_.assign(n, 0);
    opto_missed_.assign(n, 0);
    stuck_.assign(n, 0);
    stuck_f_.assign(n, 0);
    stuck_s_.assign(n, 0);
    result_.min_bus_v.assign(n, 1e9);
    solver_ = std::make_unique<OdeSolver>(plant_, 0.0, y_, p.solver);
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

 private:
  Mode& mode() { return plant_.mode(); }
  ChainPlant::RobotMode& rm(std::size_t k) { return plant_.mode().robots[k]; }
  const ChainPlant::RobotMode& rm(std::size_t k) const { return plant_.mode().robots[k]; }
  std::size_t n() const { return plant_.robots(); }
  const world::Staircase& stairs() const { return plant_.stairs(); }
  double now_s() const { return (sim_.now() - start_).to_seconds(); }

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
      result_.charge_used_ah.push_back(y_[ChainPlant::at(k, Field::charge_drawn)] -
                                       result_.initial_dod[k] *
                                           plant_.body(k).battery.params().capacity_ah);
  }

  void log(const std::string& what, int robot) {
    if (log_)
      result_.events.push_back({(sim_.now() - start_).count_ns(), t_, what, robot,
                                result_.solver.steps + solver_->counters().steps});
  }

  void sample() {
    if (p_.trace_dt_s <= 0) return;
    TraceSample s;
    s.t = t_;
    s.state = executor_.state();
    s.x = y_[plant_.x_index()];
    for (std::size_t k = 0; k < n(); ++k) {
      s.base_z.push_back(plant_.base_z(y_, k));
      s.lift_ext.push_back(plant_.body(k).lift.extension(y_[ChainPlant::at(k, Field::nut_travel)]));
      s.lift_current.push_back(rm(k).lift_cmd * y_[ChainPlant::at(k, Field::lift_current)]);
      s.drive_current.push_back(mode().forward ? y_[ChainPlant::at(k, Field::drive_current)] : 0.0);
      s.bus_v.push_back(plant_.bus_v(y_, k));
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
    const double horizon = p_.trace_dt_s > 0 ? p_.trace_dt_s : 120.0;
    AdvanceResult r;
    try {
      r = solver_->advance_to(t_ + horizon);
    } catch (const SolverError& e) {
      finish("stalled", "solver-failure", std::string("solver failure: ") + e.what());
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

  bool draw(std::mt19937_64& rng, double p) {
    return p > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < p;
  }

  bool sensor_f(std::size_t k) const { return plant_.mode().robots[k].contact; }
  bool sensor_s(std::size_t k) const {
    const auto& m = plant_.mode().robots[k];
    return m.front_level > m.level;
  }
  // A sensor change of robot k: with the stuck-switch hazard the executor keeps seeing the
  // values from before the change.
  void sensor_change(std::size_t k, bool old_f, bool old_s) {
    if (!p_.randomize || stuck_[k]) return;
    if (draw(robot_rng_[k], p_.faults.stair_switch_stuck_per_event)) {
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
    y_[ChainPlant::at(k, Field::lift_speed)] = 0;
    log(jammed_[k] == 1 ? "lift jammed" : "shaft coupling failed", static_cast<int>(k + 1));
  }

  void on_limit(std::size_t k) {
    auto& m = rm(k);
    const int dir = m.lift_cmd;
    if (dir == 0) return;
    const double limit_u = dir > 0 ? plant_.body(k).lift.travel() : 0.0;
    if (p_.randomize && draw(robot_rng_[k], p_.faults.opto_miss_per_limit)) {
      // The opto does not trigger: the lift runs into its end stop and stalls there.
      opto_missed_[k] = dir;
      m.lift_frozen = true;
      y_[ChainPlant::at(k, Field::lift_speed)] = 0;
      y_[ChainPlant::at(k, Field::nut_travel)] = limit_u;
      log(dir > 0 ? "extended opto missed" : "retracted opto missed", static_cast<int>(k + 1));
      return;
    }
    m.lift_cmd = 0;
    m.jam_u = -1;
    y_[ChainPlant::at(k, Field::lift_current)] = y_[ChainPlant::at(k, Field::lift_speed)] = 0;
    y_[ChainPlant::at(k, Field::nut_travel)] = limit_u;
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
      m.offset = plant_.body(k).lift.extension(y_[ChainPlant::at(k, Field::nut_travel)]);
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
      if (p_.randomize && draw(robot_rng_[k], p_.faults.bumper_snag_per_contact)) {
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

  void command_lift(int robot, int target) override {
    const auto k = static_cast<std::size_t>(robot - 1);
    auto& m = rm(k);
    if (m.lift_cmd == target || (m.lift_cmd == 0 && lift_at_[k] == target)) return;
    // A new lift move.
    const double u = y_[ChainPlant::at(k, Field::nut_travel)];
    const double travel = plant_.body(k).lift.travel();
    if (m.lift_cmd != 0 && !m.lift_frozen)
      y_[ChainPlant::at(k, Field::lift_speed)] = 0;  // reversal
    m.lift_cmd = target;
    lift_at_[k] = 0;
    if (target > 0 && m.grounded) {
      m.grounded = false;
      m.offset = plant_.body(k).lift.extension(u);
    }
    if (p_.randomize && !m.lift_frozen && m.jam_u < 0) {
      const bool jam = draw(robot_rng_[k], p_.faults.lift_jam_per_move);
      const bool shaft = draw(robot_rng_[k], p_.faults.shaft_coupling_per_move);
      if (jam || shaft) {
        const double f = std::uniform_real_distribution<double>(0.05, 0.95)(robot_rng_[k]);
        m.jam_u = target > 0 ? u + f * (travel - u) : u * (1 - f);
        jammed_[k] = jam ? 1 : 2;
      }
    }
  }

  void command_drive(bool forward) override {
    if (forward && !mode().forward && p_.randomize &&
        draw(chain_rng_, p_.faults.coupling_disengage_per_drive)) {
      const double dt =
          std::uniform_real_distribution<double>(0, p_.faults.coupling_window_s)(chain_rng_);
      // The earliest pending disengagement is the one that matters.
      const des::Time at = sim_.now() + des::Time::from_seconds(dt);
      if (!coupling_armed_ || at < coupling_at_) {
        if (coupling_armed_) sim_.cancel(coupling_);
        coupling_armed_ = true;
        coupling_at_ = at;
        coupling_ = sim_.schedule_at(at, [this] {
          coupling_armed_ = false;
          finish("sensor", "coupling-disengaged", "coupling disengaged");
        });
      }
    }
    if (!forward && mode().forward) {
      for (std::size_t k = 0; k < n(); ++k) y_[ChainPlant::at(k, Field::drive_current)] = 0;
    }
    mode().forward = forward;
    // The executor commands the drive last on entering a state, after every lift.
    if (log_) {
      GaitStep step{t_, executor_.state(), y_[plant_.x_index()], {}};
      for (std::size_t k = 0; k < n(); ++k) step.lifts.push_back(rm(k).lift_cmd);
      result_.steps.push_back(std::move(step));
    }
  }

  // The executor stopped: classify by what is present in the model.
  void on_stop(GaitExecutor::Stop why) {
    using Stop = GaitExecutor::Stop;
    switch (why) {
      case Stop::done: {
        bool top = true;
        for (std::size_t k = 0; k < n(); ++k) top = top && rm(k).level == stairs().count();
        if (top) return finish("success", "success", "successful ascension");
        if (const auto k = std::find(stuck_.begin(), stuck_.end(), 1); k != stuck_.end())
          return finish(
              "sensor", "switch-stuck",
              "robot " + std::to_string(k - stuck_.begin() + 1) + " stair sensor disengaged");
        return finish("stalled", "done-below-top", "done state reached below the top");
      }
      case Stop::lift_timeout:
        return classify_lift_timeout();
      case Stop::state_timeout:
        for (std::size_t k = 0; k < n(); ++k) {
          const std::string r = "robot " + std::to_string(k + 1) + " ";
          if (rm(k).snagged)
            return finish("mechanical", "bumper-snag", r + "bumper caught on stair");
          if (stuck_[k]) return finish("sensor", "switch-stuck", r + "stair sensor disengaged");
        }
        return finish("stalled", "no-progress", "no gait progress");
      case Stop::time_limit:
        return finish("stalled", "time-limit", "time limit reached");
      case Stop::loop:
        return finish("stalled", "gait-loop", "gait table loops without time passing");
    }
  }

  // Static torque [N m, rotor side] the lift motor of robot k must deliver to move its
  // lift in the commanded direction at the present load (<= 0: gravity alone suffices).
  double lift_torque_needed(std::size_t k) const {
    const auto& b = plant_.body(k);
    const auto& lm = b.lift_motor;
    const double rod =
        b.lift.static_torque(y_[ChainPlant::at(k, Field::nut_travel)], plant_.lift_load_n(y_, k),
                             plant_.mode().robots[k].lift_cmd);
    return rod / (lm.gear_ratio * lm.gear_efficiency);
  }

  // A state's lifts did not settle in time. An injected fault on a moving lift is the
  // cause if there is one; otherwise the physics is asked whether the lift's motor can
  // move its load at the present bus voltage.
  void classify_lift_timeout() {
    for (std::size_t k = 0; k < n(); ++k) {
      if (rm(k).lift_cmd == 0) continue;
      const std::string r = "robot " + std::to_string(k + 1) + " ";
      if (jammed_[k] && rm(k).lift_frozen)
        return jammed_[k] == 1
                   ? finish("mechanical", "lift-jam", r + "lifting mechanism jammed")
                   : finish("mechanical", "shaft-coupling", r + "shaft coupling failed");
      if (opto_missed_[k])
        return finish(
            "sensor", "opto-miss",
            r + (opto_missed_[k] > 0 ? "extended" : "retracted") + " opto did not trigger");
    }
    for (std::size_t k = 0; k < n(); ++k) {
      if (rm(k).lift_cmd == 0) continue;
      const auto& b = plant_.body(k);
      const auto& lm = b.lift_motor;
      const double v_motor = std::max(0.0, plant_.bus_v(y_, k) - b.hbridge_drop_v);
      const double available = lm.torque_constant * v_motor / lm.resistance_ohm;
      const double needed = lift_torque_needed(k);
      if (available < needed) {
        const double v_needed = needed * lm.resistance_ohm / lm.torque_constant;
        return finish("power", "low-voltage-lift",
                      "robot " + std::to_string(k + 1) + " insufficient power for lifting (" +
                          fixed2(v_motor) + " V at the motor, " + fixed2(v_needed) + " V needed)");
      }
      // Moving, but too slowly: the voltage is the cause if a full pack would have made
      // the whole move within the watchdog's time and the present voltage does not.
      const double v_full = std::max(
          0.0, b.battery.terminal_v(0.0, plant_.battery_current(y_, k)) - b.hbridge_drop_v);
      const double t_now = move_time_s(k, v_motor), t_full = move_time_s(k, v_full);
      if (t_full <= p_.executor.lift_timeout_s && t_now > p_.executor.lift_timeout_s)
        return finish("power", "low-voltage-lift",
                      "robot " + std::to_string(k + 1) + " insufficient power for lifting (" +
                          fixed2(v_motor) + " V at the motor: the move takes " + fixed2(t_now) +
                          " s, " + fixed2(t_full) + " s with a full pack)");
    }
    for (std::size_t k = 0; k < n(); ++k)
      if (rm(k).lift_cmd != 0)
        return finish("stalled", "lift-slow",
                      "robot " + std::to_string(k + 1) +
                          " lift did not reach its limit in time (no fault; too slow even with "
                          "a full pack)");
    finish("stalled", "lift-slow", "lift watchdog");
  }

  // Time [s] a whole move of robot k's lift in its commanded direction takes at motor
  // voltage v, at the motor's steady speed under the present load at each point of the
  // travel (the electrical and mechanical transients, about 50 ms, are neglected).
  double move_time_s(std::size_t k, double v) const {
    const auto& b = plant_.body(k);
    const auto& lm = b.lift_motor;
    const double travel = b.lift.travel();
    const double w_load = plant_.lift_load_n(y_, k);
    constexpr int kSteps = 64;
    double t = 0;
    for (int i = 0; i < kSteps; ++i) {
      const double u = travel * (i + 0.5) / kSteps;
      const double rod = b.lift.static_torque(u, w_load, rm(k).lift_cmd);
      const double tau = rod / (lm.gear_ratio * lm.gear_efficiency);
      const double w = steady_speed(lm, v, tau);
      if (w <= 0) return std::numeric_limits<double>::infinity();
      t += travel / kSteps / b.lift.nut_speed(w / lm.gear_ratio);
    }
    return t;
  }

  static std::string fixed2(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }

  void brown_out(std::size_t k, const std::string& when) {
    log("brown-out", static_cast<int>(k + 1));
    finish("power", "brown-out",
           "robot " + std::to_string(k + 1) + " battery drained (brown-out at " +
               fixed2(plant_.bus_v(y_, k)) + " V" + (when.empty() ? "" : ", " + when) + ")");
  }

  void finish(const std::string& outcome, const std::string& mechanism, const std::string& cause) {
    if (finished_) return;
    finished_ = true;
    executor_.halt();
    if (pending_armed_) sim_.cancel(pending_);
    if (coupling_armed_) sim_.cancel(coupling_);
    pending_armed_ = coupling_armed_ = false;
    result_.outcome = outcome;
    result_.mechanism = mechanism;
    result_.cause = cause;
    result_.time_s = now_s();
    result_.final_state = executor_.state();
    result_.transitions = executor_.transitions();
    const int count = stairs().count();
    result_.stair_reached = outcome == "success" ? count : std::min(count, rm(n() - 1).level + 1);
    log("finish: " + outcome, 0);
    finalize();
  }

  const ClimbParams& p_;
  bool log_;
  des::Simulator& sim_;
  ClimbResult result_;
  ChainPlant plant_;
  std::unique_ptr<OdeSolver> solver_;
  std::mt19937_64 chain_rng_;
  GaitExecutor executor_;
  des::Time start_{};
  std::uint64_t events_before_ = 0;
  des::EventId pending_{}, coupling_{};
  des::Time coupling_at_{};
  bool pending_armed_ = false, coupling_armed_ = false;
  std::vector<std::mt19937_64> robot_rng_;
  std::vector<double> y_;
  double t_ = 0;
  std::vector<int> crossed_;
  std::vector<int> lift_at_, jammed_, opto_missed_, stuck_, stuck_f_, stuck_s_;
  bool finished_ = false;
};

ClimbTrial::ClimbTrial(des::Simulator& sim, const ClimbParams& p, const des::RandomStreams& streams,
                       const std::string& prefix, bool log_events)
    : impl_(std::make_unique<Impl>(sim, p, streams, prefix, log_events)) {}
ClimbTrial::~ClimbTrial() = default;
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
                            bool log_events) {
  ClimbTrial trial(sim, p, streams, prefix, log_events);
  trial.start();
  while (!trial.finished() && sim.step()) {
  }
  return trial.result();
}

}  // namespace gremlins::mission
