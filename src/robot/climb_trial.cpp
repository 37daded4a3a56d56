#include "robot/climb_trial.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "des/simulator.hpp"
#include "robot/chain_plant.hpp"

namespace gremlins::robot {

namespace {

using Mode = ChainPlant::Mode;

std::vector<RobotBody> make_bodies(const ClimbParams& p, const des::RandomStreams& streams,
                                   const std::string& prefix, std::vector<double>& dod) {
  std::vector<RobotBody> out;
  for (int k = 0; k < p.robots; ++k) {
    auto rng = streams.stream(prefix + "robot/" + std::to_string(k + 1) + "/variation");
    const auto& v = p.variation;
    auto draw = [&](const Distribution& d) { return p.randomize ? d.sample(rng) : d.mean(); };
    dod.push_back(draw(v.initial_dod));
    MotorParams lm = p.body.lift_motor, dm = p.body.drive_motor;
    lm.resistance_ohm *= draw(v.resistance_factor);
    lm.torque_constant *= draw(v.torque_constant_factor);
    dm.resistance_ohm *= draw(v.resistance_factor);
    dm.torque_constant *= draw(v.torque_constant_factor);
    out.push_back(RobotBody{lm, dm, ScissorLift(p.body.lift), NimhBattery(p.body.battery),
                            p.body.base_mass_kg, p.body.top_mass_kg, p.body.electronics_current_a,
                            p.body.hbridge_drop_v, p.body.brownout_v});
  }
  return out;
}

class Trial {
 public:
  Trial(const ClimbParams& p, const des::RandomStreams& streams, const std::string& prefix,
        bool log)
      : p_(p),
        log_(log),
        plant_(make_bodies(p, streams, prefix, result_.initial_dod), world::Staircase(p.stairs),
               p.pitch_m, p.body.wheel_radius_m, p.body.rolling_coefficient,
               p.opposed_motion_load_n, p.body.speed_epsilon),
        chain_rng_(streams.stream(prefix + "chain/faults")) {
    const std::size_t n = plant_.robots();
    for (std::size_t k = 0; k < n; ++k)
      robot_rng_.push_back(streams.stream(prefix + "robot/" + std::to_string(k + 1) + "/faults"));
    y_.assign(plant_.size(), 0.0);
    for (std::size_t k = 0; k < n; ++k)
      y_[ChainPlant::at(k, 4)] =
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

  ClimbResult run() {
    sim_.schedule_at(des::Time::from_seconds(p_.executor.max_time_s),
                     [this] { finish("stalled", "time limit reached"); });
    enter_state(0);
    if (!finished_) plan(true);
    sim_.run();
    result_.kernel_events = sim_.stats().executed;
    result_.solver.steps += solver_->counters().steps;
    result_.solver.rhs_evaluations += solver_->counters().rhs_evaluations;
    result_.solver.root_evaluations += solver_->counters().root_evaluations;
    result_.solver.reinitializations = solver_->counters().reinitializations;
    for (std::size_t k = 0; k < plant_.robots(); ++k) result_.bodies.push_back(plant_.body(k));
    for (std::size_t k = 0; k < plant_.robots(); ++k)
      result_.charge_used_ah.push_back(y_[ChainPlant::at(k, 4)] -
                                       result_.initial_dod[k] *
                                           plant_.body(k).battery.params().capacity_ah);
    return std::move(result_);
  }

 private:
  Mode& mode() { return plant_.mode(); }
  ChainPlant::RobotMode& rm(std::size_t k) { return plant_.mode().robots[k]; }
  std::size_t n() const { return plant_.robots(); }
  const world::Staircase& stairs() const { return plant_.stairs(); }

  void log(const std::string& what, int robot) {
    if (log_)
      result_.events.push_back({sim_.now().count_ns(), t_, what, robot,
                                result_.solver.steps + solver_->counters().steps});
  }

  void sample() {
    if (p_.trace_dt_s <= 0) return;
    TraceSample s;
    s.t = t_;
    s.state = state_;
    s.x = y_[plant_.x_index()];
    for (std::size_t k = 0; k < n(); ++k) {
      s.base_z.push_back(plant_.base_z(y_, k));
      s.lift_ext.push_back(plant_.body(k).lift.extension(y_[ChainPlant::at(k, 2)]));
      s.lift_current.push_back(rm(k).lift_cmd * y_[ChainPlant::at(k, 0)]);
      s.drive_current.push_back(mode().forward ? y_[ChainPlant::at(k, 3)] : 0.0);
      s.bus_v.push_back(plant_.bus_v(y_, k));
    }
    result_.trace.push_back(std::move(s));
  }

  // Restarts the integration from (t_, y_) after a mode change (reinit = true) or
  // continues it, and schedules the next plant event as a kernel event.
  void plan(bool reinit) {
    if (finished_) return;
    if (reinit) {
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
      finish("stalled", std::string("solver failure: ") + e.what());
      return;
    }
    const auto when = std::max(sim_.now(), des::Time::from_seconds(r.t));
    if (r.root) {
      crossed_ = r.crossed;
      sim_.schedule_at(when, [this] { on_root(); });
    } else {
      sim_.schedule_at(when, [this] { on_horizon(); });
    }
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
        log("brown-out", static_cast<int>(k + 1));
        finish("power", "robot " + std::to_string(k + 1) + " battery drained (brown-out at " +
                            std::to_string(plant_.bus_v(y_, k)).substr(0, 4) + " V)");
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
    evaluate();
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
    y_[ChainPlant::at(k, 1)] = 0;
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
      y_[ChainPlant::at(k, 1)] = 0;
      y_[ChainPlant::at(k, 2)] = limit_u;
      log(dir > 0 ? "extended opto missed" : "retracted opto missed", static_cast<int>(k + 1));
      return;
    }
    m.lift_cmd = 0;
    m.jam_u = -1;
    y_[ChainPlant::at(k, 0)] = y_[ChainPlant::at(k, 1)] = 0;
    y_[ChainPlant::at(k, 2)] = limit_u;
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
      m.offset = plant_.body(k).lift.extension(y_[ChainPlant::at(k, 2)]);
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

  bool settled() const {
    for (const auto& m : plant_.mode().robots)
      if (m.lift_cmd != 0) return false;
    return true;
  }

  void enter_state(int s) {
    if (finished_) return;
    if (++transitions_at_instant_ > 64 && last_instant_ == sim_.now()) {
      finish("stalled", "gait table loops without time passing");
      return;
    }
    if (last_instant_ != sim_.now()) {
      last_instant_ = sim_.now();
      transitions_at_instant_ = 0;
    }
    state_ = s;
    ++result_.transitions;
    log("state " + std::to_string(s), 0);
    const auto& st = p_.gait.states[static_cast<std::size_t>(s)];
    for (std::size_t k = 0; k < n(); ++k) {
      auto& m = rm(k);
      const int target = st.lifts[k] ? 1 : -1;
      if (m.lift_cmd == target || (m.lift_cmd == 0 && lift_at_[k] == target)) continue;
      // A new lift move.
      const double u = y_[ChainPlant::at(k, 2)];
      const double travel = plant_.body(k).lift.travel();
      if (m.lift_cmd != 0 && !m.lift_frozen) y_[ChainPlant::at(k, 1)] = 0;  // reversal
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
    if (st.forward && !mode().forward && p_.randomize &&
        draw(chain_rng_, p_.faults.coupling_disengage_per_drive)) {
      const double dt =
          std::uniform_real_distribution<double>(0, p_.faults.coupling_window_s)(chain_rng_);
      sim_.schedule(des::Time::from_seconds(dt),
                    [this] { finish("sensor", "coupling disengaged"); });
    }
    if (!st.forward && mode().forward) {
      for (std::size_t k = 0; k < n(); ++k) y_[ChainPlant::at(k, 3)] = 0;
    }
    mode().forward = st.forward;
    mode().else_x = -1;
    const int token = result_.transitions;
    if (!settled()) {
      sim_.schedule(des::Time::from_seconds(p_.executor.lift_timeout_s),
                    [this, token] { lift_watchdog(token); });
    }
    sim_.schedule(des::Time::from_seconds(p_.executor.state_timeout_s),
                  [this, token] { state_watchdog(token); });
    evaluate();
  }

  void evaluate() {
    if (finished_ || !settled()) return;
    const auto& st = p_.gait.states[static_cast<std::size_t>(state_)];
    for (const auto& c : st.transitions) {
      if (read(static_cast<std::size_t>(c.robot - 1), c.sensor) == c.actuated) {
        enter_state(c.next);
        return;
      }
    }
    if (st.done) {
      bool top = true;
      for (std::size_t k = 0; k < n(); ++k) top = top && rm(k).level == stairs().count();
      if (top) {
        finish("success", "successful ascension");
      } else if (const auto k = std::find(stuck_.begin(), stuck_.end(), 1); k != stuck_.end()) {
        finish("sensor",
               "robot " + std::to_string(k - stuck_.begin() + 1) + " stair sensor disengaged");
      } else {
        finish("stalled", "done state reached below the top");
      }
      return;
    }
    if (st.else_next >= 0) {
      const double x = y_[plant_.x_index()];
      const bool moving = st.forward && !mode().blocked();
      if (!moving || (mode().else_x >= 0 && x >= mode().else_x - 1e-9)) {
        enter_state(st.else_next);
      } else if (mode().else_x < 0) {
        mode().else_x = x + st.else_after_m;
      }
    }
  }

  void lift_watchdog(int token) {
    if (finished_ || token != result_.transitions || settled()) return;
    for (std::size_t k = 0; k < n(); ++k) {
      if (rm(k).lift_cmd == 0) continue;
      const std::string r = "robot " + std::to_string(k + 1) + " ";
      if (jammed_[k] && rm(k).lift_frozen)
        return finish("mechanical",
                      r + (jammed_[k] == 1 ? "lifting mechanism jammed" : "shaft coupling failed"));
      if (opto_missed_[k])
        return finish("sensor", r + (opto_missed_[k] > 0 ? "extended" : "retracted") +
                                    " opto did not trigger");
    }
    std::size_t worst = 0;
    double v = 1e9;
    for (std::size_t k = 0; k < n(); ++k) {
      if (rm(k).lift_cmd != 0 && plant_.bus_v(y_, k) < v) {
        v = plant_.bus_v(y_, k);
        worst = k;
      }
    }
    finish("power", "robot " + std::to_string(worst + 1) + " insufficient power for lifting");
  }

  void state_watchdog(int token) {
    if (finished_ || token != result_.transitions) return;
    for (std::size_t k = 0; k < n(); ++k) {
      const std::string r = "robot " + std::to_string(k + 1) + " ";
      if (rm(k).snagged) return finish("mechanical", r + "bumper caught on stair");
      if (stuck_[k]) return finish("sensor", r + "stair sensor disengaged");
    }
    finish("stalled", "no gait progress");
  }

  void finish(const std::string& outcome, const std::string& cause) {
    if (finished_) return;
    finished_ = true;
    result_.outcome = outcome;
    result_.cause = cause;
    result_.time_s = sim_.now().to_seconds();
    result_.final_state = state_;
    const int count = stairs().count();
    result_.stair_reached = outcome == "success" ? count : std::min(count, rm(n() - 1).level + 1);
    log("finish: " + outcome, 0);
    sim_.stop();
  }

  const ClimbParams& p_;
  bool log_;
  ClimbResult result_;
  ChainPlant plant_;
  des::Simulator sim_;
  std::unique_ptr<OdeSolver> solver_;
  std::mt19937_64 chain_rng_;
  std::vector<std::mt19937_64> robot_rng_;
  std::vector<double> y_;
  double t_ = 0;
  std::vector<int> crossed_;
  std::vector<int> lift_at_, jammed_, opto_missed_, stuck_, stuck_f_, stuck_s_;
  int state_ = 0;
  bool finished_ = false;
  des::Time last_instant_ = des::Time::ns(-1);
  int transitions_at_instant_ = 0;
};

}  // namespace

ClimbResult run_climb_trial(const ClimbParams& p, const des::RandomStreams& streams,
                            const std::string& prefix, bool log_events) {
  Trial t(p, streams, prefix, log_events);
  return t.run();
}

}  // namespace gremlins::robot
