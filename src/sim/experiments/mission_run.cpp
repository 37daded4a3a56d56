#include "sim/experiments/mission_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "behavior/controller.hpp"
#include "behavior/determine_relative_position.hpp"
#include "behavior/docking_align.hpp"
#include "behavior/docking_approach.hpp"
#include "behavior/find_leader_methodical.hpp"
#include "behavior/find_leader_wander.hpp"
#include "behavior/leader.hpp"
#include "behavior/mission_fsm.hpp"
#include "behavior/navigate_sweep.hpp"
#include "behavior/navigate_to_rear.hpp"
#include "behavior/perform_dock.hpp"
#include "robot/drive_plant.hpp"
#include "robot/ir_latch.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"
#include "world/world.hpp"

namespace gremlins::sim {

using behavior::MissionRequest;
using behavior::MissionState;
using behavior::SetId;

namespace {

// Set ids of the mission's table: three single-set tasks and the docking class.
constexpr SetId kLeaderSet = 1, kMethodical = 2, kWander = 3, kDetermine = 4, kNavigate = 5,
                kApproach = 6, kAlign = 7, kPerform = 8;
constexpr int kSets = 8;

behavior::TaskTable mission_table() {
  return behavior::TaskTable(
      kSets, {{"docking", {kDetermine, kNavigate, kApproach, kAlign, kPerform}}},
      {"leader", "find-leader-methodical", "find-leader-wander", "determine-relative-position",
       "navigate-to-rear", "docking-approach", "docking-align", "perform-dock"});
}

bool in_class(SetId s) {
  return s >= kDetermine && s <= kPerform;
}

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

class Mission;

// One robot as the controller sees it: the mission's sensors and actuators over the world
// and the drive plant, and ALLIANCE's sensory feedback.
class Robot final : public behavior::MissionSensors,
                    public behavior::MissionActuators,
                    public behavior::Sensors {
 public:
  Robot(Mission& m, int id);
  std::uint8_t receivers() override;
  behavior::BumperState bumpers() override;
  std::optional<behavior::RelativePose> leader_estimate() override;
  behavior::RobotId docking_leader() const override;
  bool requests_sent() const override;
  double odometer_m() override;
  double wheel_track_m() const override;
  void drive(double distance_m) override;
  void turn(double angle_rad) override;
  void forward() override;
  void halt() override;
  void set_leds(std::uint8_t quadrants, bool fine) override;
  void request(behavior::RobotId to, MissionRequest what, int arg) override;
  void perform_dock(behavior::RobotId leader) override;
  bool applicable(behavior::TaskId task, SetId entry) const override;

  behavior::MissionSet* active_set() const;
  void command(double dl, double dr, double distance_revs);
  void enter(MissionState s);

  Mission& m_;
  int id_;
  std::unique_ptr<robot::DrivePlant> plant;
  std::unique_ptr<behavior::Controller> ctl;
  behavior::MissionMemory mem;
  std::vector<std::unique_ptr<behavior::MissionSet>> sets;  // index set - 1
  behavior::MissionFsm fsm;
  des::Engine est_rng;
  des::Engine ir_rng;     // the receiver modules' misses and false detections
  double ir_read_s = -1;  // time of the last latch read (-1: none yet)
  bool alive = true, docked = false, scripted = false;
  std::function<void()> script_next;
  des::EventId motion_ev, world_ev, dock_ev;
  std::uint8_t last_ir = 0;
  behavior::BumperState last_bumpers{};
  double q0_ah = 0;
  std::vector<double> phase_q;  // charge drawn at each phase start [Ah]
};

struct DockRecord {
  double start_s = -1, end_s = -1;
  int failed_attempts = 0, takeovers = 0;
  int follower = -1, leader = -1;
};

// The medium of a mission: its addressed requests ride in the MAC's data slots, so the
// data message carries at least one request field whatever mac.request_fields says (as
// AllianceWorld forces mac.board_progress on).
AllianceMedium mission_medium(const AllianceMedium& m) {
  AllianceMedium out = m;
  out.mac.request_fields = std::max(out.mac.request_fields, 1);
  return out;
}

class Mission final : public behavior::AllianceObserver {
 public:
  Mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run, TraceWriter* trace)
      : cfg_(cfg),
        n_(static_cast<int>(cfg.robots)),
        streams_(seed, run),
        table_(mission_table()),
        medium_(mission_medium(cfg), table_, n_, cfg.alliance.rho_s, cfg.alliance.tau_s, streams_,
                false),
        sim_(medium_.sim()),
        world_(cfg.world.world(), n_),
        trace_(trace),
        sets_(cfg.sets) {}

  Json run(Json* timing);

  // The one place where world predictions are made: every robot whose prediction `id`'s
  // change makes stale is re-predicted and its next world event scheduled.
  void predict(int id);
  void world_event(int id, world::WorldEventKind k);
  void deliver(int from, int to, MissionRequest what, int arg);
  void dock_done(int follower, int leader);
  void kill(int id, const std::string& why);
  // A robot whose docking attempt failed backs off retreat_back_m, turns left and drives
  // retreat_side_m, off the leader's centre line, before it may search again.
  void retreat(int id);
  // A robot that has found the docking leader and waits outside the docking class, or has
  // just retreated from a failed attempt, keeps out of the lane (wait_lane_m,
  // wait_behind_m): a scripted move across it.
  void keep_clear(int id, bool retreated = false);
  // A scripted move of robot r: each of `moves` starts one drive or turn, the next runs
  // when it ends (motion done or contact); then the robot is released and `done` runs.
  void run_script(Robot& r, std::vector<std::function<void()>> moves,
                  std::function<void()> done = {});
  double t() const { return sim_.now().to_seconds(); }
  // A request's latency at most, for scaling timeouts: the mean frame period over the
  // MAC (0.5 s before two frames), ideal.latency_s on the ideal medium.
  double request_latency_s() const {
    const double p = medium_.broadcast_period_s();
    return cfg_.medium == "mac" ? (p > 0 ? p : 0.5) : cfg_.ideal.latency_s;
  }

  // Trace records (docs/trace.md, version 2).
  void tr_pose(int id);
  // `battery` of robot `r` now, from its drive plant (or, with `charge_ah`, that charge).
  void tr_battery(int id, double charge_ah, double v);
  // The climb's records (`climb` at each gait state change, `climb_sample` at each
  // sample) for the trial's samples from index `from` on; the trial's times are relative
  // to `t0`. Returns the next index.
  std::size_t tr_climb(const ClimbResult& r, std::size_t from, double t0,
                       const behavior::GaitTable& gait, const std::vector<int>& chain);
  void tr(const Json& j) {
    if (trace_) trace_->line(j.dump());
  }
  Json ev(const char* name) const {
    Json j;
    j["t"] = t();
    j["ev"] = name;
    return j;
  }

  // AllianceObserver
  void activated(behavior::RobotId r, SetId s, des::Time t, behavior::ActivationCause c) override;
  void deactivated(behavior::RobotId r, SetId s, des::Time t, behavior::EndCause c) override;
  void motivation(behavior::RobotId r, SetId s, des::Time t, double m, double rate, double theta,
                  behavior::RateReason reason) override {
    if (atrace_) atrace_->motivation(r, s, t, m, rate, theta, reason);
  }
  void claim_heard(behavior::RobotId a, behavior::RobotId b, SetId s, des::Time t) override {
    if (atrace_) atrace_->claim_heard(a, b, s, t);
  }

  const MissionConfig& cfg_;
  int n_;
  des::RandomStreams streams_;
  behavior::TaskTable table_;
  AllianceWorld medium_;
  des::Simulator& sim_;
  world::World world_;
  TraceWriter* trace_;
  des::Time last_frame_t_;
  int last_frame_leader_ = -1;
  double last_frame_s_ = 0;          // period of the latest MAC frame [s]
  behavior::MissionSetParams sets_;  // cfg_.sets, look_s scaled with the frame (look_frames)
  std::uint64_t trace_ticks_ = 0;    // kernel events of the trace's sampling (not counted)
  int climb_state_ = -1;             // the last gait state written as a `climb` record
  std::vector<int> climb_targets_;
  bool progress_ = false;
  std::optional<AllianceTrace> atrace_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<int> affected_;

  MissionState phase_ = MissionState::power_up;
  int mac_leader_ = -1, docking_leader_ = -1;
  int mac_leader_now_ = -1;          // leader of the latest MAC frame
  std::uint64_t mac_handovers_ = 0;  // hand-overs started (mac_follows_docking_leader)
  std::optional<double> election_s_, placement_s_, chain_s_;
  // The placed docking leader's distance from its goal [m] and heading error [rad].
  std::optional<double> placement_error_m_, placement_heading_rad_;
  std::vector<DockRecord> docks_;
  DockRecord current_;
  int in_class_ = 0, max_in_class_ = 0;
  double overlap_since_ = 0, max_overlap_s_ = 0;
  std::uint16_t instance_ = 0;
  std::string end_reason_ = "time_limit";
  std::vector<std::string> events_;  // named fault outcomes
  Json climb_ = nullptr;
  std::uint64_t dock_attempts_ = 0, dock_failures_ = 0;
  std::uint64_t requests_unsent_ = 0;  // requests the medium could not queue
  std::vector<double> phase_start_;    // mission time of each phase start
  std::vector<double> deaf_until_;
};

Robot::Robot(Mission& m, int id)
    : m_(m),
      id_(id),
      est_rng(m.streams_.stream("mission/robot/" + std::to_string(id) + "/estimate")),
      ir_rng(m.streams_.stream("mission/robot/" + std::to_string(id) + "/ir")) {
  const auto& cfg = m.cfg_;
  double dod = cfg.initial_dod;
  if (id == cfg.faults.brownout_robot) dod = cfg.faults.brownout_dod;
  q0_ah = dod * cfg.world.drive.battery.capacity_ah;
  plant = std::make_unique<robot::DrivePlant>(
      cfg.world.drive, m.streams_.stream("mission/robot/" + std::to_string(id) + "/drive"), q0_ah,
      0.0);
}

behavior::MissionSet* Robot::active_set() const {
  if (!ctl || !ctl->running()) return nullptr;
  const SetId s = ctl->active();
  if (s == behavior::kIdle) return nullptr;
  return sets[static_cast<std::size_t>(s) - 1].get();
}

std::uint8_t Robot::receivers() {
  if (!alive) return 0;
  const double now = m_.t();
  const std::uint8_t seen = m_.world_.visible(id_, now);
  // The CPLD latch over the window since the last read (robot::IrLatch's noise, world
  // group "ir_noise"), with the geometry sampled at the read standing for the whole
  // window: a receiver that sees an LED is latched unless every detection interval of
  // the window missed (miss_probability per interval); any receiver may be latched by a
  // false detection (Poisson, false_rate_per_s). Simplification: a beam that appears and
  // vanishes between two reads is not seen, one seen at the read counts for the window.
  const robot::IrNoiseParams& np = m_.cfg_.world.ir_noise;
  const double window = ir_read_s < 0 ? np.detection_interval_s : now - ir_read_s;
  ir_read_s = now;
  const double intervals = std::max(1.0, std::floor(window / np.detection_interval_s));
  const double p_all_missed = std::pow(np.miss_probability, intervals);
  const double p_false = 1 - std::exp(-np.false_rate_per_s * window);
  std::uniform_real_distribution<double> u(0, 1);
  std::uint8_t v = 0;
  for (int r = 0; r < robot::IrLatch::kReceivers; ++r) {
    const double miss = u(ir_rng), fake = u(ir_rng);  // two draws per receiver and read
    const bool detected = ((seen >> r) & 1) && miss >= p_all_missed;
    if (detected || fake < p_false) v = static_cast<std::uint8_t>(v | (1u << r));
  }
  if (m_.trace_ && v != last_ir) {
    Json j = m_.ev("ir");
    j["robot"] = id_;
    j["receivers"] = v;
    m_.tr(j);
  }
  last_ir = v;
  return v;
}

behavior::BumperState Robot::bumpers() {
  const world::Bumpers b = m_.world_.bumpers(id_, m_.t());
  return {b.front_left, b.front_right, b.stair};
}

std::optional<behavior::RelativePose> Robot::leader_estimate() {
  const int l = m_.docking_leader_;
  if (l < 0 || l == id_) return std::nullopt;
  const double t = m_.t();
  const world::Pose me = m_.world_.pose(id_, t), lp = m_.world_.pose(l, t);
  const double dx = lp.p.x - me.p.x, dy = lp.p.y - me.p.y;
  const double c = std::cos(me.theta), s = std::sin(me.theta);
  std::normal_distribution<double> pos(0, m_.cfg_.estimate_position_sd_m),
      head(0, m_.cfg_.estimate_heading_sd_rad);
  behavior::RelativePose r;
  r.x = c * dx + s * dy + pos(est_rng);
  r.y = -s * dx + c * dy + pos(est_rng);
  r.theta = wrap(lp.theta - me.theta + head(est_rng));
  if (id_ == m_.cfg_.faults.misaligned_robot && t < m_.cfg_.faults.misaligned_until_s)
    r.y += m_.cfg_.faults.misalignment_m;
  return r;
}

behavior::RobotId Robot::docking_leader() const {
  return static_cast<behavior::RobotId>(std::max(m_.docking_leader_, 0));
}

void Robot::command(double dl, double dr, double distance_revs) {
  if (!alive) return;
  const double t = m_.t();
  m_.sim_.cancel(motion_ev);
  if (m_.world_.blocked(id_)) plant->set_stalled(t, false);
  const robot::BodyMotion bm = plant->command(t, dl, dr);
  // Refused: driving deeper into the contact just reported; the robot presses, stalled,
  // until its next command (the motion's own timer below still runs).
  const bool moves = m_.world_.set_motion(id_, t, bm.v, bm.omega);
  m_.tr_pose(id_);
  if (distance_revs > 0) {
    const double rate = plant->wheel_revs(0, t + 1) - plant->wheel_revs(0, t);
    if (rate > 0) {
      motion_ev = m_.sim_.schedule(des::Time::from_seconds(distance_revs / rate), [this] {
        halt();
        if (scripted) {
          if (script_next) script_next();
        } else if (auto* s = active_set()) {
          s->motion_done();
        }
      });
    }
  }
  if (!moves) plant->set_stalled(t, true);
  m_.predict(id_);
}

void Robot::drive(double d) {
  const auto& p = m_.cfg_.world.drive;
  const double duty = d >= 0 ? m_.cfg_.drive_duty : -m_.cfg_.drive_duty;
  command(duty, duty, std::abs(d) / (2 * std::numbers::pi * p.wheel_radius_m));
}

void Robot::turn(double a) {
  const auto& p = m_.cfg_.world.drive;
  const double duty = a >= 0 ? m_.cfg_.turn_duty : -m_.cfg_.turn_duty;
  command(-duty, duty, std::abs(a) * p.track_m / 2 / (2 * std::numbers::pi * p.wheel_radius_m));
}

void Robot::forward() {
  command(m_.cfg_.drive_duty, m_.cfg_.drive_duty, 0);
}

void Robot::halt() {
  m_.sim_.cancel(motion_ev);
  if (!m_.world_.segment(id_).moving() && plant->motion().v == 0 && plant->motion().omega == 0 &&
      plant->motor_current_a(0) == 0 && plant->motor_current_a(1) == 0)
    return;
  const double t = m_.t();
  plant->command(t, 0, 0);
  m_.world_.set_motion(id_, t, 0, 0);
  m_.tr_pose(id_);
  m_.predict(id_);
}

void Robot::set_leds(std::uint8_t quadrants, bool fine) {
  m_.world_.set_leds(id_, world::LedState{quadrants, fine});
  if (m_.trace_) {
    Json j = m_.ev("leds");
    j["robot"] = id_;
    j["quadrants"] = quadrants;
    j["fine"] = fine;
    m_.tr(j);
  }
}

void Robot::request(behavior::RobotId to, MissionRequest what, int arg) {
  if (!alive || m_.t() < m_.deaf_until_[static_cast<std::size_t>(id_)]) return;
  // Through the medium: over the MAC in this robot's next data slot (mac.request_fields),
  // over the ideal medium after its latency; a request the medium cannot queue is lost
  // like one in a lost packet (the sets retry on their own timeouts).
  if (!m_.medium_.comms(id_).send_request(to, static_cast<std::uint8_t>(what),
                                          static_cast<std::uint8_t>(arg)))
    ++m_.requests_unsent_;
}

bool Robot::requests_sent() const {
  return m_.medium_.comms(id_).requests_pending() == 0;
}

double Robot::odometer_m() {
  // The encoders' counts (drive_plant.hpp: rim revolutions, slip included), as distance.
  const auto& p = m_.cfg_.world.drive;
  const double t = m_.t();
  const auto counts = plant->encoder_count(0, t) + plant->encoder_count(1, t);
  return static_cast<double>(counts) * std::numbers::pi * p.wheel_radius_m / p.counts_per_rev;
}

double Robot::wheel_track_m() const {
  return m_.cfg_.world.drive.track_m;
}

void Robot::perform_dock(behavior::RobotId leader) {
  const double t = m_.t();
  plant->set_auxiliary_current(t, m_.cfg_.dock_current_a);
  const int l = leader;
  dock_ev = m_.sim_.schedule(des::Time::from_seconds(m_.cfg_.dock_duration_s), [this, l] {
    const double now = m_.t();
    plant->set_auxiliary_current(now, 0);
    bool ok = false;
    world::Alignment a;
    const auto& f = m_.cfg_.faults;
    const bool bent = id_ == f.misaligned_robot && now < f.misaligned_until_s;
    if (alive && m_.robots_[static_cast<std::size_t>(l)]->alive && l == m_.docking_leader_) {
      if (bent) {
        // The bent plate misses the taper whatever the approach: the plates do not
        // couple, and the attempt records the offset the plate adds.
        a = m_.world_.alignment(id_, l, now);
        a.lateral_offset_m += f.misalignment_m;
        a.aligned = false;
      } else {
        a = m_.world_.couple(id_, l, now);
      }
      ok = a.aligned;
    }
    ++m_.dock_attempts_;
    if (!ok) ++m_.dock_failures_;
    if (m_.trace_) {
      Json j = m_.ev("dock_attempt");
      j["follower"] = id_;
      j["leader"] = l;
      j["ok"] = ok;
      j["offset_m"] = a.lateral_offset_m;
      j["heading_deg"] = a.heading_error_rad * 180 / std::numbers::pi;
      m_.tr(j);
    }
    if (auto* s = active_set(); s && s->id() == kPerform) s->dock_result(ok);
    if (ok) m_.dock_done(id_, l);
  });
}

bool Robot::applicable(behavior::TaskId, SetId entry) const {
  if (!alive || scripted || m_.phase_ != MissionState::docking) return false;
  const bool leader = m_.docking_leader_ == id_;
  const bool docked = m_.world_.chain(m_.world_.root(id_)).size() > 1;
  switch (entry) {
    case kLeaderSet:
      return leader;
    case kMethodical:
      return !leader && !docked && !mem.found && m_.cfg_.search == "methodical";
    case kWander:
      return !leader && !docked && !mem.found && m_.cfg_.search == "wander";
    case kDetermine:
      return !leader && !docked && mem.found && m_.docking_leader_ >= 0;
    default:
      return false;
  }
}

void Robot::enter(MissionState s) {
  if (fsm.state() == s) return;
  if (!behavior::allowed(fsm.state(), s)) return;
  fsm.enter(s);
  if (m_.trace_) {
    Json j = m_.ev("fsm");
    j["robot"] = id_;
    j["state"] = behavior::state_name(s);
    m_.tr(j);
  }
}

void Mission::tr_pose(int id) {
  if (!trace_) return;
  const double now = t();
  const world::Pose p = world_.pose(id, now);
  const auto& seg = world_.segment(id);
  Json j = ev("pose");
  j["robot"] = id;
  j["x"] = p.p.x;
  j["y"] = p.p.y;
  j["theta"] = p.theta;
  j["v"] = seg.v;
  j["omega"] = seg.omega;
  tr(j);
}

void Mission::tr_battery(int id, double charge_ah, double v) {
  Json j = ev("battery");
  j["robot"] = id;
  j["charge_ah"] = charge_ah;
  j["v"] = v;
  tr(j);
}

std::size_t Mission::tr_climb(const ClimbResult& r, std::size_t from, double t0,
                              const behavior::GaitTable& gait, const std::vector<int>& chain) {
  const std::size_t n = chain.size();
  if (climb_targets_.size() != n) climb_targets_.assign(n, 0);
  std::string b;
  for (; from < r.trace.size(); ++from) {
    const TraceSample& s = r.trace[from];
    // On the mission's clock; never past now (t0 + s.t can exceed the kernel's time by a
    // rounding error, which would put the sample after a record written at now).
    const std::string at = trace_number(std::min(t0 + s.t, t()));
    if (s.state != climb_state_ && s.state >= 0 && s.state < static_cast<int>(gait.states.size())) {
      const auto& next = gait.states[static_cast<std::size_t>(s.state)].lifts;
      b = "{\"t\":" + at + ",\"ev\":\"climb\",\"state\":" + std::to_string(s.state) +
          ",\"lifts\":[";
      for (std::size_t i = 0; i < n; ++i) {
        const int target = i < next.size() && next[i] ? 1 : 0;
        if (i) b += ',';
        b += climb_state_ < 0 || target != climb_targets_[i] ? (target ? "1" : "-1") : "0";
        climb_targets_[i] = target;
      }
      b += "],\"x_m\":" + trace_number(s.x) + ",\"chain\":[";
      for (std::size_t i = 0; i < n; ++i) b += (i ? "," : "") + std::to_string(chain[i]);
      b += "]}";
      trace_->line(b);
      climb_state_ = s.state;
    }
    const auto numbers = [&b](const char* key, const std::vector<double>& v) {
      b += ",\"";
      b += key;
      b += "\":[";
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) b += ',';
        append_trace_number(b, v[i]);
      }
      b += ']';
    };
    b = "{\"t\":" + at + ",\"ev\":\"climb_sample\",\"x_m\":" + trace_number(s.x);
    numbers("base_z_m", s.base_z);
    numbers("lift_extension_m", s.lift_ext);
    numbers("lift_current_a", s.lift_current);
    numbers("drive_current_a", s.drive_current);
    numbers("bus_v", s.bus_v);
    b += '}';
    trace_->line(b);
  }
  return from;
}

void Mission::predict(int id) {
  const double now = t();
  affected_.clear();
  world_.affected_by(id, now, affected_);
  for (const int j : affected_) {
    Robot& r = *robots_[static_cast<std::size_t>(j)];
    sim_.cancel(r.world_ev);
    if (!world_.segment(j).moving()) continue;
    const world::WorldEvent e = world_.next_motion_event(j, now);
    if (!std::isfinite(e.t)) continue;
    const auto k = e.kind;
    r.world_ev = sim_.schedule_at(std::max(sim_.now(), des::Time::from_seconds(e.t)),
                                  [this, j, k] { world_event(j, k); });
  }
}

void Mission::world_event(int id, world::WorldEventKind k) {
  Robot& r = *robots_[static_cast<std::size_t>(id)];
  const double now = t();
  if (k == world::WorldEventKind::contact) {
    sim_.cancel(r.motion_ev);
    world_.stop(id, now);
    r.plant->command(now, 0, 0);
    tr_pose(id);
    predict(id);
    if (r.scripted) {
      if (r.script_next) r.script_next();
    } else if (auto* s = r.active_set()) {
      s->contact();
    }
    return;
  }
  if (k == world::WorldEventKind::switches && trace_) {
    const auto b = r.bumpers();
    if (b.front_left != r.last_bumpers.front_left || b.front_right != r.last_bumpers.front_right ||
        b.stair != r.last_bumpers.stair) {
      Json j = ev("bumper");
      j["robot"] = id;
      j["front_left"] = b.front_left;
      j["front_right"] = b.front_right;
      j["stair"] = b.stair;
      tr(j);
      r.last_bumpers = b;
    }
  }
  predict(id);
  if (k == world::WorldEventKind::boundary && world_.in_boundary_zone(id, now) && !r.scripted) {
    if (auto* s = r.active_set()) s->boundary();
  }
}

void Mission::deliver(int from, int to, MissionRequest what, int arg) {
  Robot& r = *robots_.at(static_cast<std::size_t>(to));
  if (!r.alive || t() < deaf_until_[static_cast<std::size_t>(to)]) return;
  if (trace_) {
    Json j = ev("request");
    j["from"] = from;
    j["to"] = to;
    j["what"] = behavior::request_name(what);
    j["arg"] = arg;
    tr(j);
  }
  if (auto* s = r.active_set()) s->request(static_cast<behavior::RobotId>(from), what, arg);
}

void Mission::keep_clear(int id, bool retreated) {
  Robot& r = *robots_[static_cast<std::size_t>(id)];
  if (cfg_.wait_lane_m <= 0 || !r.alive || r.docked || r.scripted || !(r.mem.found || retreated) ||
      phase_ != MissionState::docking || docking_leader_ < 0 || docking_leader_ == id)
    return;
  if (auto* s = r.active_set(); s && s->id() >= kDetermine) return;
  const auto est = r.leader_estimate();
  if (!est) return;
  // The robot in the leader's frame (x along its heading: the chain lies ahead of it).
  const double c = std::cos(est->theta), s = std::sin(est->theta);
  const double rx = -(c * est->x + s * est->y), ry = -(-s * est->x + c * est->y);
  if (rx < -(cfg_.sets.standoff_m + cfg_.wait_behind_m) || std::abs(ry) >= cfg_.wait_lane_m) return;
  // Across the lane, away from the centre line: the leader's +y (port) or -y, in the
  // robot's frame.
  const double k = ry >= 0 ? 1.0 : -1.0;
  const double turn = wrap(est->theta + k * std::numbers::pi / 2);
  const double out = cfg_.wait_lane_m - std::abs(ry);
  run_script(r, {[&r, turn] { r.turn(turn); }, [&r, out] { r.drive(out); }});
}

void Mission::activated(behavior::RobotId r, SetId s, des::Time at, behavior::ActivationCause c) {
  if (atrace_) atrace_->activated(r, s, at, c);
  if (s != kDetermine) return;
  if (current_.start_s < 0) current_.start_s = at.to_seconds();
  if (in_class_ > 0) ++current_.takeovers;
  if (++in_class_ == 2) overlap_since_ = at.to_seconds();
  max_in_class_ = std::max(max_in_class_, in_class_);
}

void Mission::deactivated(behavior::RobotId r, SetId s, des::Time at, behavior::EndCause c) {
  if (atrace_) atrace_->deactivated(r, s, at, c);
  if ((s == kMethodical || s == kWander) && c == behavior::EndCause::completed)
    sim_.schedule(des::Time{}, [this, r] { keep_clear(r); });
  if (!in_class(s)) return;
  const bool done = c == behavior::EndCause::completed;
  if (done && s != kPerform) return;
  if (in_class_-- == 2) max_overlap_s_ = std::max(max_overlap_s_, at.to_seconds() - overlap_since_);
  Robot& rb = *robots_[r];
  if (!done) {
    ++current_.failed_attempts;
    if (rb.mem.refused && s == kDetermine) {
      // Refused by the leader before it moved: it still sees the leader and waits where
      // it is (the leader knows it is not the partner: no "attempt over").
      rb.mem.refused = false;
      return;
    }
    rb.mem.refused = false;
    rb.mem.found = false;
    if (rb.alive && docking_leader_ >= 0) rb.request(rb.mem.partner, MissionRequest::abort, 0);
    if (rb.alive) sim_.schedule(des::Time{}, [this, r] { retreat(r); });
  }
}

void Mission::retreat(int id) {
  Robot& r = *robots_[static_cast<std::size_t>(id)];
  if (!r.alive || r.docked || phase_ != MissionState::docking) return;
  run_script(r,
             {[this, &r] { r.drive(-cfg_.retreat_back_m); }, [&r] { r.turn(std::numbers::pi / 2); },
              [this, &r] { r.drive(cfg_.retreat_side_m); }},
             [this, id] { keep_clear(id, true); });
}

void Mission::run_script(Robot& r, std::vector<std::function<void()>> moves,
                         std::function<void()> done) {
  r.scripted = true;
  auto step = std::make_shared<std::size_t>(0);
  r.script_next = [this, &r, step, moves = std::move(moves), done = std::move(done)] {
    if (*step < moves.size()) return moves[(*step)++]();
    r.scripted = false;
    // script_next (and this lambda with it) is cleared on the kernel, not from inside.
    sim_.schedule(des::Time{}, [&r, done] {
      r.script_next = nullptr;
      if (done) done();
    });
  };
  r.script_next();
}

void Mission::dock_done(int follower, int leader) {
  Robot& f = *robots_[static_cast<std::size_t>(follower)];
  f.docked = true;
  current_.end_s = t();
  current_.follower = follower;
  current_.leader = leader;
  docks_.push_back(current_);
  current_ = DockRecord{};
  if (trace_) {
    Json j = ev("couple");
    j["follower"] = follower;
    j["leader"] = leader;
    tr(j);
  }
  // The docked robot is the new docking leader (5.3.1 step 10).
  Robot& old = *robots_[static_cast<std::size_t>(leader)];
  if (auto* s = old.active_set(); s && s->id() == kLeaderSet)
    static_cast<behavior::Leader*>(s)->relieve();
  if (trace_) {
    Json j = ev("role");
    j["robot"] = leader;
    j["role"] = "docking_leader";
    j["on"] = false;
    tr(j);
    j["robot"] = follower;
    j["on"] = true;
    tr(j);
  }
  docking_leader_ = follower;
  if (cfg_.mac_follows_docking_leader && medium_.team()) {
    mac::Team& team = *medium_.team();
    const int ml = team.leader();
    if (ml >= 0 && ml != follower && team.mac(ml).hand_over(static_cast<mac::RobotId>(follower)))
      ++mac_handovers_;
  }
  ++instance_;
  for (auto& r : robots_) {
    r->mem.found = false;
    if (r->alive && r->ctl) r->ctl->set_instance(1, instance_);
  }
  const int root = world_.root(follower);
  if (static_cast<int>(world_.chain(root).size()) == n_) {
    chain_s_ = t();
    phase_ = MissionState::climbing;
    sim_.stop();
    return;
  }
  f.ctl->activate_now(kLeaderSet);
}

void Mission::kill(int id, const std::string& why) {
  Robot& r = *robots_[static_cast<std::size_t>(id)];
  if (!r.alive) return;
  r.halt();
  r.alive = false;
  sim_.cancel(r.motion_ev);
  sim_.cancel(r.dock_ev);
  if (r.ctl) r.ctl->stop();
  world_.set_leds(id, {});
  medium_.kill(id);
  r.enter(MissionState::failed);
  events_.push_back("robot " + std::to_string(id) + " died (" + why + ")");
  if (trace_) {
    Json j = ev("power");
    j["robot"] = id;
    j["on"] = false;
    tr(j);
  }
  if (id == docking_leader_) {
    // The chain's rear robot is gone: the robot coupled in front of it (if any) calls for
    // partners from now on; with none left the mission cannot continue.
    const int root = world_.root(id);
    const auto& chain = world_.chain(root);
    int next = -1;
    for (std::size_t k = 0; k < chain.size(); ++k)
      if (chain[k] == id && k > 0) next = chain[k - 1];
    docking_leader_ = next;
    ++instance_;
    for (auto& o : robots_) {
      o->mem.found = false;
      if (o->alive && o->ctl) o->ctl->set_instance(1, instance_);
    }
    if (next >= 0 && robots_[static_cast<std::size_t>(next)]->alive) {
      world_.decouple(id, t());
      robots_[static_cast<std::size_t>(next)]->ctl->activate_now(kLeaderSet);
      events_.push_back("robot " + std::to_string(next) + " is the new docking leader");
    } else {
      end_reason_ = "failed: docking leader " + std::to_string(id) + " died";
      phase_ = MissionState::failed;
      sim_.stop();
    }
  }
}

Json Mission::run(Json* timing) {
  const double side = world_.arena().side();
  const auto& fp = cfg_.world.footprint;
  deaf_until_.assign(static_cast<std::size_t>(n_), 0);
  if (trace_) {
    Json meta = alliance_trace_meta(table_);
    meta["version"] = 2;
    meta["robots"] = n_;
    meta["medium"] = cfg_.medium;
    meta["arena"] = {{"side_m", side},
                     {"stairs_width_m", cfg_.world.arena.stairs_width_m},
                     {"stairs_y0_m", (side - cfg_.world.arena.stairs_width_m) / 2}};
    meta["footprint"] = {{"length_m", fp.length_m}, {"width_m", fp.width_m}};
    meta["staircase"] = {{"rise_m", cfg_.climb_params.stairs.rise_m},
                         {"tread_m", cfg_.climb_params.stairs.tread_m},
                         {"steps", cfg_.climb_params.stairs.count},
                         {"first_face_m", cfg_.climb_params.stairs.first_face_m},
                         {"pitch_m", cfg_.climb_params.pitch_m}};
    meta["pose_rate_hz"] = cfg_.trace_pose_rate_hz;
    Json states = Json::array();
    for (int s = 0; s < behavior::kMissionStates; ++s)
      states.push_back(behavior::state_name(static_cast<MissionState>(s)));
    meta["fsm_states"] = states;
    trace_->header("mission", meta);
    atrace_.emplace(*trace_);
  }

  // Robots and their poses: robot 0 (powered first) mid-arena, the rest scattered over the
  // arena's -x half (rejection sampling keeps footprints apart).
  const auto alliance_p = [&](int r) {
    return alliance_params_for(cfg_.alliance, static_cast<std::size_t>(r),
                               static_cast<std::size_t>(kSets));
  };
  des::Engine place = streams_.stream("mission/placement");
  std::uniform_real_distribution<double> ux(0.15, 0.45 * side), uy(0.15, side - 0.15),
      uth(-std::numbers::pi, std::numbers::pi);
  std::vector<world::Pose> poses;
  const double clearance = 2 * fp.radius_m() + 0.05;
  for (int i = 0; i < n_; ++i) {
    robots_.push_back(std::make_unique<Robot>(*this, i));
    world::Pose p{{side / 2, side / 2}, uth(place)};
    if (i > 0) {
      for (int tries = 0; tries < 10000; ++tries) {
        p = world::Pose{{ux(place), uy(place)}, uth(place)};
        bool ok = std::hypot(p.p.x - side / 2, p.p.y - side / 2) > clearance;
        for (const auto& q : poses) ok = ok && std::hypot(p.p.x - q.p.x, p.p.y - q.p.y) > clearance;
        if (ok) break;
      }
    }
    poses.push_back(p);
    world_.place(i, p, 0);
  }
  for (int i = 0; i < n_; ++i) {
    Robot& r = *robots_[static_cast<std::size_t>(i)];
    r.ctl = std::make_unique<behavior::Controller>(sim_, static_cast<behavior::RobotId>(i), table_,
                                                   alliance_p(i), medium_.comms(i), r, this);
    medium_.comms(i).on_request([this, i](const behavior::Request& q) {
      // Wire data: a code outside the mission's requests is ignored.
      if (q.what > static_cast<std::uint8_t>(MissionRequest::accept) || q.from >= n_) return;
      deliver(q.from, i, static_cast<MissionRequest>(q.what), q.arg);
    });
    const behavior::MissionContext ctx{sim_, r, r, sets_, r.mem};
    r.sets.push_back(std::make_unique<behavior::Leader>(ctx, kLeaderSet));
    r.sets.push_back(std::make_unique<behavior::FindLeaderMethodical>(ctx, kMethodical));
    r.sets.push_back(std::make_unique<behavior::FindLeaderWander>(ctx, kWander));
    r.sets.push_back(std::make_unique<behavior::DetermineRelativePosition>(ctx, kDetermine));
    if (cfg_.sets.navigate == "sweep") {
      r.sets.push_back(std::make_unique<behavior::NavigateSweep>(ctx, kNavigate));
    } else {
      r.sets.push_back(std::make_unique<behavior::NavigateToRear>(ctx, kNavigate));
    }
    r.sets.push_back(std::make_unique<behavior::DockingApproach>(ctx, kApproach));
    r.sets.push_back(std::make_unique<behavior::DockingAlign>(ctx, kAlign));
    r.sets.push_back(std::make_unique<behavior::PerformDock>(ctx, kPerform));
    for (int s = 1; s <= kSets; ++s)
      r.ctl->set_action(static_cast<SetId>(s), r.sets[static_cast<std::size_t>(s) - 1].get());
    r.phase_q.assign(6, 0);
  }
  phase_start_.assign(6, 0);
  auto mark_phase = [&](int k) {
    phase_start_[static_cast<std::size_t>(k)] = t();
    for (auto& r : robots_)
      r->phase_q[static_cast<std::size_t>(k)] = r->plant->charge_drawn_ah(t()) - r->q0_ah;
    if (trace_) {
      for (auto& r : robots_)
        tr_battery(r->id_, r->plant->charge_drawn_ah(t()), r->plant->bus_voltage());
    }
  };

  // Docking phase: every controller starts; the docking leader runs its set at once.
  auto start_docking = [&] {
    placement_s_ = t();
    if (docking_leader_ >= 0) {
      const world::Pose p = world_.pose(docking_leader_, t());
      placement_error_m_ =
          std::hypot(p.p.x - (side - cfg_.riser_gap_m - fp.length_m / 2), p.p.y - side / 2);
      placement_heading_rad_ = std::abs(wrap(p.theta));
    }
    // Timing scaled with the frame (look_frames, tau_frames, psi_frames): the controllers,
    // not started yet, are made again with the scaled parameters.
    // The latest frame period: the mean over the run so far includes the short frames of
    // the power-up, when fewer robots had slots.
    const double latency = std::max(request_latency_s(), last_frame_s_);
    sets_.look_s = std::max(cfg_.sets.look_s, cfg_.look_frames * latency);
    sets_.accept_wait_s = std::max(cfg_.sets.accept_wait_s, 2 * latency);
    for (auto& r : robots_) {
      behavior::AllianceParams ap = alliance_p(r->id_);
      // The docking leader arbitrates: a claimant yields when it answers "busy".
      if (cfg_.sets.leader_arbitrates) ap.acquiesce = behavior::AcquiesceRule::lambda_only;
      ap.tau_s = std::max(ap.tau_s, cfg_.tau_frames * latency);
      for (auto& sp : ap.sets)
        sp.psi_s = std::min(sp.lambda_s, std::max(sp.psi_s, cfg_.psi_frames * latency));
      const double slow = std::max(1.0, latency / cfg_.reference_frame_s);
      for (SetId s = kDetermine; s <= kPerform; ++s) {
        auto& sp = ap.sets[static_cast<std::size_t>(s) - 1];
        sp.delta_slow /= slow;
        sp.phi_s *= slow;
        sp.lambda_s *= slow;
      }
      r->ctl = std::make_unique<behavior::Controller>(sim_, static_cast<behavior::RobotId>(r->id_),
                                                      table_, ap, medium_.comms(r->id_), *r, this);
      for (int s = 1; s <= kSets; ++s)
        r->ctl->set_action(static_cast<SetId>(s), r->sets[static_cast<std::size_t>(s) - 1].get());
      if (instance_ > 0) r->ctl->set_instance(1, instance_);  // a leader died in placement
    }
    phase_ = MissionState::docking;
    mark_phase(2);
    des::Engine phases = streams_.stream("alliance/update-phase");
    std::uniform_real_distribution<double> u(0, cfg_.alliance.update_period_s);
    des::Engine spread = streams_.stream("mission/start");
    std::uniform_real_distribution<double> us(0, cfg_.start_spread_s);
    for (auto& r : robots_) {
      r->scripted = false;
      if (!r->alive) continue;
      r->enter(MissionState::docking);
      const double delay = r->id_ == docking_leader_ ? 0.0 : us(spread);
      const des::Time phase = des::Time::from_seconds(u(phases)) %
                              des::Time::from_seconds(cfg_.alliance.update_period_s);
      if (delay == 0) {
        r->ctl->start(phase);
      } else {
        sim_.schedule(des::Time::from_seconds(delay), [&r = *r, phase] {
          if (r.alive) r.ctl->start(phase);
        });
      }
    }
    if (docking_leader_ >= 0 && robots_[static_cast<std::size_t>(docking_leader_)]->alive)
      robots_[static_cast<std::size_t>(docking_leader_)]->ctl->activate_now(kLeaderSet);
  };

  // Placement: the docking leader is driven (remote control in the thesis; a script here,
  // on the true pose) to face the riser riser_gap_m in front of it, on the stairs' centre
  // line. The drive curves (the two motors differ), so the operator corrects: turn and
  // drive again until within 5 mm, at most kPlacementPasses times, then face the riser
  // (at most three turns, to 0.002 rad).
  auto start_placement = [&] {
    election_s_ = t();
    phase_ = MissionState::placement;
    mark_phase(1);
    docking_leader_ = mac_leader_;
    if (trace_) {
      // (The mac_leader role is traced at the MAC's frames.)
      Json j = ev("role");
      j["robot"] = mac_leader_;
      j["role"] = "docking_leader";
      j["on"] = true;
      tr(j);
    }
    Robot& l = *robots_[static_cast<std::size_t>(docking_leader_)];
    l.enter(MissionState::placement);
    l.scripted = true;
    const world::Vec2 goal{side - cfg_.riser_gap_m - fp.length_m / 2, side / 2};
    auto step = std::make_shared<int>(0);
    l.script_next = [this, &l, goal, step, start_docking]() mutable {
      constexpr int kPlacementPasses = 6;
      const world::Pose p = world_.pose(l.id_, t());
      const double dx = goal.x - p.p.x, dy = goal.y - p.p.y;
      const int k = (*step)++;
      const bool far = std::hypot(dx, dy) > 0.005;
      if (k < 2 * kPlacementPasses && far) {
        if (k % 2 == 0) return l.turn(wrap(std::atan2(dy, dx) - p.theta));
        return l.drive(std::hypot(dx, dy));
      }
      if (k < 2 * kPlacementPasses) *step = 2 * kPlacementPasses + 1;
      if (*step <= 2 * kPlacementPasses + 3 && std::abs(wrap(-p.theta)) > 0.002)
        return l.turn(wrap(-p.theta));
      auto next = start_docking;
      l.scripted = false;
      sim_.schedule(des::Time{}, [next] { next(); });
      l.script_next = nullptr;  // destroys this lambda: nothing of it is used after
    };
    l.script_next();
  };

  // Power-up and election.
  des::Time last_on;
  for (int i = 0; i < n_; ++i) {
    const des::Time at = des::Time::from_seconds(cfg_.power_interval_s * i);
    last_on = std::max(last_on, at);
    sim_.schedule_at(at, [this, i] {
      Robot& r = *robots_[static_cast<std::size_t>(i)];
      if (!r.alive) return;
      r.enter(MissionState::election);
      medium_.power_on(i);
      if (trace_) {
        Json j = ev("power");
        j["robot"] = i;
        j["on"] = true;
        tr(j);
      }
    });
  }
  bool placement_started = false;
  if (mac::TeamRecorder* rec = medium_.recorder()) {
    mac::Team* team = medium_.team();
    rec->on_frame = [&, team, last_on](const mac::TeamRecorder::Frame& f) {
      if (static_cast<int>(f.leader) != mac_leader_now_) {
        if (trace_) {
          Json j = ev("role");
          j["role"] = "mac_leader";
          if (mac_leader_now_ >= 0) {
            j["robot"] = mac_leader_now_;
            j["on"] = false;
            tr(j);
          }
          j["robot"] = f.leader;
          j["on"] = true;
          tr(j);
        }
        mac_leader_now_ = static_cast<int>(f.leader);
      }
      if (f.leader == last_frame_leader_ && f.t > last_frame_t_)
        last_frame_s_ = (f.t - last_frame_t_).to_seconds();
      last_frame_leader_ = f.leader;
      last_frame_t_ = f.t;
      if (trace_) {
        Json j = ev("mac_frame");
        j["leader"] = f.leader;
        Json slots = Json::array();
        for (const auto m : team->mac(f.leader).members()) slots.push_back(m);
        j["slots"] = slots;
        j["period_s"] = medium_.broadcast_period_s();
        tr(j);
      }
      if (!placement_started && sim_.now() >= last_on && team->formed() && team->powered() == n_) {
        placement_started = true;
        mac_leader_ = team->leader();
        sim_.schedule(des::Time{}, start_placement);
      }
    };
  } else {
    sim_.schedule_at(last_on, [&] {
      placement_started = true;
      mac_leader_ = 0;
      start_placement();
    });
  }

  // Faults.
  const auto& fl = cfg_.faults;
  if (fl.kill_robot >= 0 || fl.kill_role != "none") {
    sim_.schedule_at(des::Time::from_seconds(fl.kill_at_s), [this, &fl] {
      int id = static_cast<int>(fl.kill_robot);
      if (fl.kill_role == "docking_leader") id = docking_leader_;
      if (fl.kill_role == "mac_leader") id = medium_.team() ? medium_.team()->leader() : 0;
      if (fl.kill_role == "docking") {
        id = -1;
        for (auto& r : robots_)
          if (r->alive && r->ctl && in_class(r->ctl->active())) id = r->id_;
      }
      if (id >= 0 && id < n_) kill(id, "fault at " + trace_number(fl.kill_at_s) + " s");
    });
  }
  if (fl.deaf_robot >= 0 && fl.deaf_robot < n_) {
    deaf_until_[static_cast<std::size_t>(fl.deaf_robot)] = fl.deaf_from_s + fl.deaf_for_s;
    // Before deaf_from_s the robot hears: deaf_until_ applies from deaf_from_s only.
    const double until = fl.deaf_from_s + fl.deaf_for_s;
    deaf_until_[static_cast<std::size_t>(fl.deaf_robot)] = 0;
    sim_.schedule_at(des::Time::from_seconds(fl.deaf_from_s), [this, &fl, until] {
      deaf_until_[static_cast<std::size_t>(fl.deaf_robot)] = until;
      if (medium_.team()) medium_.team()->mac(static_cast<int>(fl.deaf_robot)).power_off();
      sim_.schedule_at(des::Time::from_seconds(until), [this, &fl] {
        if (medium_.team() && robots_[static_cast<std::size_t>(fl.deaf_robot)]->alive)
          medium_.team()->mac(static_cast<int>(fl.deaf_robot)).power_on();
      });
    });
  }
  // Brown-out: a robot whose bus falls below the brown-out voltage dies (checked at the
  // pose rate; the drive plant's bus is held per segment).
  const double brownout_v = cfg_.climb_params.body.brownout_v;
  const bool tty = progress_ && ::isatty(STDERR_FILENO) == 1;
  const RunTimer wall;
  double shown = 0;
  std::function<void()> monitor = [&] {
    if (tty && wall.elapsed().wall_s > shown + 2) {
      shown = wall.elapsed().wall_s;
      std::cerr << "\rmission: " << static_cast<long>(t()) << " s of " << cfg_.limit_s()
                << " s simulated, " << docks_.size() << " docks" << std::flush;
    }
    for (auto& r : robots_)
      if (r->alive && r->plant->bus_voltage() < brownout_v && r->plant->bus_voltage() > 0)
        kill(r->id_, "brown-out");
    if (phase_ == MissionState::docking || phase_ == MissionState::placement ||
        phase_ == MissionState::power_up)
      sim_.schedule(des::Time::from_seconds(0.5), [&] { monitor(); });
  };
  sim_.schedule(des::Time::from_seconds(0.5), [&] { monitor(); });
  // The trace's samples (only with --trace): moving robots' poses and every live robot's
  // battery at trace_pose_rate_hz until the chain has formed (then the climb's samples).
  // Their kernel events are not counted in kernel_events, so the metrics do not change.
  const des::Time sample_dt = des::Time::from_seconds(1 / cfg_.trace_pose_rate_hz);
  std::function<void()> sample = [&] {
    ++trace_ticks_;
    for (auto& r : robots_) {
      if (!r->alive) continue;
      if (world_.segment(r->id_).moving()) tr_pose(r->id_);
      tr_battery(r->id_, r->plant->charge_drawn_ah(t()), r->plant->bus_voltage());
    }
    if (phase_ == MissionState::docking || phase_ == MissionState::placement ||
        phase_ == MissionState::power_up)
      sim_.schedule(sample_dt, [&] { sample(); });
  };
  if (trace_) sim_.schedule(sample_dt, [&] { sample(); });

  const des::Time limit = des::Time::from_seconds(cfg_.limit_s());
  const RunTimer timer;
  sim_.run_until(limit);
  if (tty && shown > 0) std::cerr << "\n";
  if (in_class_ >= 2) max_overlap_s_ = std::max(max_overlap_s_, t() - overlap_since_);

  // Climb and decoupling.
  if (chain_s_) {
    mark_phase(3);
    for (auto& r : robots_) {
      if (r->ctl) r->ctl->stop();
      r->enter(MissionState::climbing);
    }
    if (!cfg_.climb) {
      end_reason_ = "done";
      for (auto& r : robots_) r->fsm = behavior::MissionFsm{};
    } else {
      ClimbParams cp = cfg_.climb_params;
      if (cp.gait.robots != n_) cp.gait = behavior::generate_single_leg_gait(n_);
      cp = prepared(cp);
      const auto& chain = world_.chain(world_.root(0));
      cp.start_dod.clear();
      for (const int id : chain) {
        const Robot& r = *robots_[static_cast<std::size_t>(id)];
        cp.start_dod.push_back(r.plant->charge_drawn_ah(t()) /
                               cfg_.world.drive.battery.capacity_ah);
      }
      const double climb_start = t();
      // With --trace the climb samples at the pose rate (its integration then stops at
      // every sample: the climb's figures can move within the solver tolerance).
      if (trace_) cp.trace_dt_s = 1 / cfg_.trace_pose_rate_hz;
      std::vector<double> start_q;
      for (const int id : chain)
        start_q.push_back(robots_[static_cast<std::size_t>(id)]->plant->charge_drawn_ah(t()));
      ClimbTrial trial(sim_, cp, streams_, "climb/");
      trial.start();
      std::size_t written = 0;
      while (!trial.finished() && sim_.now() < limit && sim_.step()) {
        if (trace_) written = tr_climb(trial.result(), written, climb_start, cp.gait, chain);
      }
      const ClimbResult& res = trial.result();
      const bool finished = trial.finished();
      if (trace_) {
        tr_climb(res, written, climb_start, cp.gait, chain);
        // The climb's charge (its own battery model) on top of the charge at its start;
        // the bus voltage of the last sample.
        for (std::size_t k = 0; k < chain.size(); ++k) {
          const double used = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
          const double v = !res.trace.empty() && k < res.trace.back().bus_v.size()
                               ? res.trace.back().bus_v[k]
                               : robots_[static_cast<std::size_t>(chain[k])]->plant->bus_voltage();
          tr_battery(chain[k], start_q[k] + used, v);
        }
      }
      climb_ = {{"outcome", finished ? res.outcome : "time_limit"},
                {"mechanism", finished ? res.mechanism : "time-limit"},
                {"time_s", finished ? res.time_s : t() - climb_start},
                {"stair_reached", res.stair_reached}};
      Json climb_q = Json::array();
      if (finished) {
        for (std::size_t k = 0; k < chain.size(); ++k)
          robots_[static_cast<std::size_t>(chain[k])]->phase_q[4] =
              k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
      }
      if (trace_) {
        Json j = ev("climb_end");
        j["outcome"] = climb_["outcome"];
        j["mechanism"] = climb_["mechanism"];
        tr(j);
      }
      if (finished && res.outcome == "success") {
        phase_start_[4] = t();
        for (auto& r : robots_) r->enter(MissionState::decoupling);
        // Decoupling at the top, rear robot first, decouple_s each.
        std::vector<int> order(chain.begin(), chain.end());
        for (std::size_t k = order.size(); k-- > 1;) {
          sim_.schedule(
              des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(order.size() - k)),
              [this, id = order[k]] {
                world_.decouple(id, t());
                if (trace_) {
                  Json j = ev("decouple");
                  j["robot"] = id;
                  tr(j);
                }
              });
        }
        const des::Time end =
            sim_.now() +
            des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(order.size() - 1));
        sim_.run_until(std::min(end, limit));
        for (auto& r : robots_) r->enter(MissionState::done);
        end_reason_ = "done";
      } else {
        for (auto& r : robots_) r->enter(MissionState::failed);
        end_reason_ = "failed: climb " + climb_["outcome"].get<std::string>();
      }
    }
  } else if (end_reason_ == "time_limit") {
    for (auto& r : robots_) r->enter(MissionState::failed);
  }
  const Elapsed elapsed = timer.elapsed();
  if (trace_) {
    Json j = ev("end");
    j["reason"] = end_reason_;
    tr(j);
  }

  Json m;
  m["robots"] = n_;
  m["result"] = end_reason_;
  m["election_time_s"] = election_s_ ? Json(*election_s_) : Json(nullptr);
  m["mac_leader"] = mac_leader_ >= 0 ? Json(mac_leader_) : Json(nullptr);
  m["mac_leader_final"] = mac_leader_now_ >= 0 ? Json(mac_leader_now_) : Json(nullptr);
  m["mac_handovers"] = mac_handovers_;
  m["placement_done_s"] = placement_s_ ? Json(*placement_s_) : Json(nullptr);
  m["placement_error_m"] = placement_error_m_ ? Json(*placement_error_m_) : Json(nullptr);
  m["placement_heading_error_rad"] =
      placement_heading_rad_ ? Json(*placement_heading_rad_) : Json(nullptr);
  Json docks = Json::array();
  int total_failed = 0, total_takeovers = 0, docks_with_takeover = 0;
  for (const auto& d : docks_) {
    docks.push_back({{"start_s", d.start_s},
                     {"duration_s", d.end_s - d.start_s},
                     {"failed_attempts", d.failed_attempts},
                     {"takeovers", d.takeovers},
                     {"follower", d.follower},
                     {"leader", d.leader}});
    total_failed += d.failed_attempts;
    total_takeovers += d.takeovers;
    docks_with_takeover += d.takeovers > 0;
  }
  m["docks"] = docks;
  m["failed_attempts"] = total_failed + current_.failed_attempts;
  m["takeovers"] = total_takeovers + current_.takeovers;
  m["docks_with_takeover"] = docks_with_takeover;
  m["chain_time_s"] = chain_s_ ? Json(*chain_s_) : Json(nullptr);
  m["docking_time_s"] =
      chain_s_ && !docks_.empty() ? Json(*chain_s_ - docks_.front().start_s) : Json(nullptr);
  m["dock_attempts"] = dock_attempts_;
  m["dock_failures"] = dock_failures_;
  m["requests_unsent"] = requests_unsent_;
  m["max_in_docking_class"] = max_in_class_;
  m["max_docking_overlap_s"] = max_overlap_s_;
  m["climb"] = climb_.is_null() ? Json({{"outcome", "not_started"}, {"time_s", nullptr}}) : climb_;
  static const char* const phases[] = {"election", "placement", "docking", "climbing"};
  Json charge = Json::array();
  for (auto& r : robots_) {
    Json c;
    // phase_q[k]: drawn at the start of phase k (0 election, 1 placement, 2 docking,
    // 3 climbing); phase_q[4]: the climb's own charge.
    const double end_q = r->plant->charge_drawn_ah(t()) - r->q0_ah;
    const double p1 = election_s_ ? r->phase_q[1] : end_q;
    const double p2 = placement_s_ ? r->phase_q[2] : end_q;
    const double p3 = chain_s_ ? r->phase_q[3] : end_q;
    c[phases[0]] = p1;
    c[phases[1]] = p2 - p1;
    c[phases[2]] = p3 - p2;
    c[phases[3]] = r->phase_q[4];
    charge.push_back(c);
  }
  m["charge_used_ah"] = charge;
  Json fault_events = Json::array();
  for (const auto& e : events_) fault_events.push_back(e);
  m["fault_events"] = fault_events;
  medium_.add_metrics(m);
  m["kernel_events"] = sim_.stats().executed - trace_ticks_;
  m["simulated_s"] = t();
  if (timing) report_clock(*timing, elapsed, t());
  return m;
}

}  // namespace

Json run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                 TraceWriter* trace, Json* timing, bool progress) {
  Mission m(cfg, seed, run, trace);
  m.progress_ = progress;
  return m.run(timing);
}

}  // namespace gremlins::sim
