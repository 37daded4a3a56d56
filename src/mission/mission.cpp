#include "mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "behavior/determine_relative_position.hpp"
#include "behavior/docking_align.hpp"
#include "behavior/docking_approach.hpp"
#include "behavior/find_leader_methodical.hpp"
#include "behavior/find_leader_wander.hpp"
#include "behavior/leader.hpp"
#include "behavior/navigate_sweep.hpp"
#include "behavior/navigate_to_rear.hpp"
#include "behavior/perform_dock.hpp"
#include "mission/mission_impl.hpp"

namespace gremlins::mission {

const char* role_name(Role r) {
  return r == Role::mac_leader ? "mac_leader" : "docking_leader";
}

namespace detail {

using behavior::MissionRequest;
using behavior::MissionState;
using behavior::SetId;

namespace {

// The medium of a mission: its addressed requests ride in the MAC's data slots, so the
// data message carries at least one request field whatever mac.request_fields says (as
// Medium forces mac.board_progress on).
MediumConfig mission_medium(const MediumConfig& m) {
  MediumConfig out = m;
  out.mac.request_fields = std::max(out.mac.request_fields, 1);
  return out;
}

// Random placement: robots other than the first keep this far from each other and from
// the first (beyond two footprint radii) [m], inside the margin from the walls, in the
// arena's -x part up to this share of its side.
constexpr double kPlacementClearanceM = 0.05;
constexpr double kPlacementMarginM = 0.15;
constexpr double kPlacementXShare = 0.45;
constexpr int kPlacementTries = 10000;

}  // namespace

Mission::Mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                 MissionObserver* obs, const ProgressFn& progress)
    : cfg_(cfg),
      n_(static_cast<int>(cfg.robots)),
      streams_(seed, run),
      table_(mission_table()),
      medium_(mission_medium(cfg), table_, n_, cfg.alliance.rho_s, cfg.alliance.tau_s, streams_,
              false),
      sim_(medium_.sim()),
      world_(cfg.world.world(), n_),
      obs_(obs),
      progress_(progress),
      sets_(cfg.sets) {}

behavior::AllianceParams Mission::alliance_params(int r) const {
  return behavior::alliance_params_for(cfg_.alliance, static_cast<std::size_t>(r),
                                       static_cast<std::size_t>(kSets), &streams_);
}

double Mission::request_latency_s() const {
  const double p = medium_.broadcast_period_s();
  return cfg_.medium == MediumKind::mac ? (p > 0 ? p : 0.5) : cfg_.ideal.latency_s;
}

void Mission::pose_changed(int id) {
  if (!obs_) return;
  const double now = t();
  const auto& seg = world_.segment(id);
  obs_->pose(now, id, world_.pose(id, now), seg.v, seg.omega);
}

void Mission::battery_now(RobotIo& r) {
  obs_->battery(t(), r.id(), r.plant->charge_drawn_ah(t()), r.plant->bus_voltage());
}

void Mission::mark_phase(PhaseMark k) {
  for (auto& r : robots_) r->phase_q[static_cast<std::size_t>(k)] = r->drawn_since_start_ah(t());
  if (obs_) {
    for (auto& r : robots_) battery_now(*r);
  }
}

// Robots and their poses: robot 0 (powered first) mid-arena, the rest scattered over the
// arena's -x part (rejection sampling keeps footprints apart).
bool Mission::make_robots() {
  const double side = side_;
  des::Engine place = streams_.stream("mission/placement");
  std::uniform_real_distribution<double> ux(kPlacementMarginM, kPlacementXShare * side),
      uy(kPlacementMarginM, side - kPlacementMarginM), uth(-std::numbers::pi, std::numbers::pi);
  std::vector<world::Pose> poses;
  const double clearance = 2 * cfg_.world.footprint.radius_m() + kPlacementClearanceM;
  bool placed = true;
  for (int i = 0; i < n_; ++i) {
    robots_.push_back(std::make_unique<RobotIo>(*this, i));
    world::Pose p{{side / 2, side / 2}, uth(place)};
    if (i > 0) {
      bool ok = false;
      for (int tries = 0; tries < kPlacementTries && !ok; ++tries) {
        p = world::Pose{{ux(place), uy(place)}, uth(place)};
        ok = std::hypot(p.p.x - side / 2, p.p.y - side / 2) > clearance;
        for (const auto& q : poses) ok = ok && std::hypot(p.p.x - q.p.x, p.p.y - q.p.y) > clearance;
      }
      if (!ok && placed) {
        placed = false;
        end_reason_ = "failed: placement (robot " + std::to_string(i) + " found no free spot in " +
                      std::to_string(kPlacementTries) + " tries)";
      }
    }
    poses.push_back(p);
    world_.place(i, p, 0);
  }
  return placed;
}

void Mission::make_controllers() {
  for (int i = 0; i < n_; ++i) {
    RobotIo& r = robot(i);
    r.ctl = std::make_unique<behavior::Controller>(sim_, static_cast<behavior::RobotId>(i), table_,
                                                   alliance_params(i), medium_.comms(i), r, this);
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
    if (cfg_.sets.navigate == behavior::NavigateMethod::sweep) {
      r.sets.push_back(std::make_unique<behavior::NavigateSweep>(ctx, kNavigate));
    } else {
      r.sets.push_back(std::make_unique<behavior::NavigateToRear>(ctx, kNavigate));
    }
    r.sets.push_back(std::make_unique<behavior::DockingApproach>(ctx, kApproach));
    r.sets.push_back(std::make_unique<behavior::DockingAlign>(ctx, kAlign));
    r.sets.push_back(std::make_unique<behavior::PerformDock>(ctx, kPerform));
    for (int s = 1; s <= kSets; ++s)
      r.ctl->set_action(static_cast<SetId>(s), r.sets[static_cast<std::size_t>(s) - 1].get());
  }
}

// Power-up and election: robot i is powered at i x power_interval_s; placement starts at
// the first frame, after the last robot is powered, of a formed team with every robot
// powered (on the ideal medium: when the last robot is powered).
void Mission::power_up() {
  des::Time last_on;
  for (int i = 0; i < n_; ++i) {
    const des::Time at = des::Time::from_seconds(cfg_.power_interval_s * i);
    last_on = std::max(last_on, at);
    sim_.schedule_at(at, [this, i] {
      RobotIo& r = robot(i);
      if (!r.alive) return;
      r.enter(MissionState::election);
      medium_.power_on(i);
      if (obs_) obs_->power(t(), i, true);
    });
  }
  if (mac::TeamRecorder* rec = medium_.recorder()) {
    rec->on_frame = [this, last_on](const mac::TeamRecorder::Frame& f) { on_frame(f, last_on); };
  } else {
    sim_.schedule_at(last_on, [this] {
      placement_started_ = true;
      mac_leader_ = 0;
      start_placement();
    });
  }
}

void Mission::on_frame(const mac::TeamRecorder::Frame& f, des::Time last_on) {
  mac::Team* team = medium_.team();
  if (static_cast<int>(f.leader) != mac_leader_now_) {
    if (obs_) {
      if (mac_leader_now_ >= 0) obs_->role(t(), mac_leader_now_, Role::mac_leader, false);
      obs_->role(t(), f.leader, Role::mac_leader, true);
    }
    mac_leader_now_ = static_cast<int>(f.leader);
  }
  // The recorder has recorded this frame (and the period it closed) before calling us.
  if (const auto p = medium_.recorder()->latest_frame_period_s()) last_frame_s_ = *p;
  if (obs_)
    obs_->mac_frame(t(), f.leader, team->mac(f.leader).members(), medium_.broadcast_period_s());
  if (!placement_started_ && sim_.now() >= last_on && team->formed() &&
      team->powered() == living()) {
    placement_started_ = true;
    mac_leader_ = team->leader();
    sim_.schedule(des::Time{}, [this] { start_placement(); });
  }
}

// The observer's samples: moving robots' poses and every live robot's battery at
// trace_pose_rate_hz until the chain has formed (then the climb's samples). Their kernel
// events are not counted in kernel_events.
void Mission::sample() {
  ++trace_ticks_;
  for (auto& r : robots_) {
    if (!r->alive) continue;
    if (world_.segment(r->id()).moving()) pose_changed(r->id());
    battery_now(*r);
  }
  if (phase_ == MissionState::docking || phase_ == MissionState::placement ||
      phase_ == MissionState::power_up)
    sim_.schedule(des::Time::from_seconds(1 / cfg_.trace_pose_rate_hz), [this] { sample(); });
}

MissionResult Mission::run() {
  if (climb_may_run_ahead()) start_climb_thread();
  side_ = world_.arena().side();
  deaf_until_.assign(static_cast<std::size_t>(n_), 0);
  if (obs_) obs_->started(cfg_, table_, side_);
  // Random placement that cannot keep the robots apart ends the mission at once: the
  // team would start interpenetrating.
  const bool placed = make_robots();
  make_controllers();
  if (!placed) {
    for (auto& r : robots_) r->enter(MissionState::failed);
    if (obs_) obs_->ended(t(), end_reason_);
    return result();
  }
  power_up();
  schedule_faults();
  if (obs_)
    sim_.schedule(des::Time::from_seconds(1 / cfg_.trace_pose_rate_hz), [this] { sample(); });

  sim_.run_until(des::Time::from_seconds(cfg_.limit_s()));
  occupancy_.finish(sim_.now());
  if (chain_s_) {
    climb();
  } else if (end_reason_ == "time_limit") {
    for (auto& r : robots_) r->enter(MissionState::failed);
  }
  if (obs_) obs_->ended(t(), end_reason_);
  return result();
}

MissionResult Mission::result() const {
  MissionResult m;
  m.robots = n_;
  m.result = end_reason_;
  m.dead = dead_;
  m.election_time_s = election_s_;
  if (mac_leader_ >= 0) m.mac_leader = mac_leader_;
  if (mac_leader_now_ >= 0) m.mac_leader_final = mac_leader_now_;
  m.mac_handovers = mac_handovers_;
  m.placement_done_s = placement_s_;
  m.placement_error_m = placement_error_m_;
  m.placement_heading_error_rad = placement_heading_rad_;
  m.docks = docks_;
  m.failed_class_activations = current_.failed_class_activations;
  m.redundant_activations = current_.redundant_activations;
  m.takeovers = current_.takeovers;
  for (const auto& d : docks_) {
    m.failed_class_activations += d.failed_class_activations;
    m.redundant_activations += d.redundant_activations;
    m.takeovers += d.takeovers;
    m.docks_with_takeover += d.takeovers > 0;
  }
  m.chain_time_s = chain_s_;
  if (chain_s_ && !docks_.empty()) m.docking_time_s = *chain_s_ - docks_.front().start_s;
  m.couplings_tried = couplings_tried_;
  m.couplings_missed = couplings_missed_;
  m.requests_unsent = requests_unsent_;
  m.max_in_docking_class = occupancy_.max_in_class();
  m.max_docking_overlap_s = occupancy_.max_overlap_s();
  m.docking_overlap_s = occupancy_.overlap().to_seconds();
  m.climb = climb_;
  m.alliance_as_run = alliance_as_run_;
  if (m.alliance_as_run) {
    for (const auto& r : robots_)
      m.alliance_as_run->event_driven_robots += r->ctl && r->ctl->event_driven();
  }
  const double now = t();
  for (const auto& r : robots_) {
    // Drawn since power-up at the start of each phase; a phase that never started ends
    // now.
    const double end_q = r->drawn_since_start_ah(now);
    const double p1 = election_s_ ? r->phase_q[0] : end_q;
    const double p2 = placement_s_ ? r->phase_q[1] : end_q;
    const double p3 = chain_s_ ? r->phase_q[2] : end_q;
    m.charge_used_ah.push_back({p1, p2 - p1, p3 - p2, r->climb_q});
  }
  m.fault_events = events_;
  m.medium = medium_.stats();
  m.kernel_events = sim_.stats().executed - trace_ticks_ + climb_events_;
  m.climb_ran_ahead = climb_ahead_ran_;
  m.simulated_s = now;
  return m;
}

}  // namespace detail

MissionResult run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                          MissionObserver* observer, const ProgressFn& progress, unsigned threads) {
  detail::Mission m(cfg, seed, run, observer, progress);
  m.threads_ = threads;
  return m.run();
}

}  // namespace gremlins::mission
