#include <charconv>
#include <cmath>
#include <string>

#include "mission/mission_impl.hpp"

namespace gremlins::mission {

const char* fault_event_name(FaultEventKind k) {
  switch (k) {
    case FaultEventKind::died:
      return "died";
    case FaultEventKind::brown_out:
      return "brown-out";
    case FaultEventKind::deaf:
      return "deaf";
    case FaultEventKind::hearing:
      return "hearing";
    case FaultEventKind::not_applied:
      return "not_applied";
    case FaultEventKind::new_docking_leader:
      return "new_docking_leader";
    case FaultEventKind::rear_blocked:
      return "rear_blocked";
  }
  return "?";
}

namespace detail {

using behavior::MissionState;

namespace {
// The shortest decimal that reads back as v.
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
// The brown-out monitor's period and the first check [s].
constexpr double kMonitorPeriodS = 0.5;

const char* role_key(KillRole r) {
  switch (r) {
    case KillRole::docking_leader:
      return "docking_leader";
    case KillRole::mac_leader:
      return "mac_leader";
    case KillRole::docking:
      return "docking";
    case KillRole::none:
      break;
  }
  return "none";
}
}  // namespace

void Mission::record(std::optional<int> robot, FaultEventKind event, std::string detail) {
  events_.push_back({t(), robot, event, std::move(detail)});
  if (obs_) obs_->fault(events_.back());
}

void Mission::schedule_faults() {
  const auto& fl = cfg_.faults;
  if (fl.kill_robot >= 0 || fl.kill_role != KillRole::none)
    sim_.schedule_at(des::Time::from_seconds(fl.kill_at_s), [this] { apply_kill_fault(); });
  if (fl.deaf_robot >= 0 && fl.deaf_robot < n_) {
    // Before deaf_from_s the robot hears: deaf_until_ applies from deaf_from_s only.
    const double until = fl.deaf_from_s + fl.deaf_for_s;
    const int id = static_cast<int>(fl.deaf_robot);
    sim_.schedule_at(des::Time::from_seconds(fl.deaf_from_s), [this, id, until] {
      if (!robot(id).alive) {
        record(id, FaultEventKind::not_applied, "deaf_robot: robot is dead");
        return;
      }
      deaf_until_[static_cast<std::size_t>(id)] = until;
      if (medium_.team()) medium_.team()->mac(id).power_off();
      record(id, FaultEventKind::deaf, "until " + shortest(until) + " s");
      sim_.schedule_at(des::Time::from_seconds(until), [this, id] {
        if (!robot(id).alive) return;
        if (medium_.team()) medium_.team()->mac(id).power_on();
        record(id, FaultEventKind::hearing, "");
      });
    });
  }
  sim_.schedule(des::Time::from_seconds(kMonitorPeriodS), [this] { monitor(); });
}

// kill_role picks by role at kill_at_s: the docking leader; the leader of the MAC team
// (robot 0 on the ideal medium, which plays that part there); the robot in the docking
// class, the highest id if several are (they are racing for the same leader). A role
// nobody holds, or a robot already dead, is recorded as not_applied.
void Mission::apply_kill_fault() {
  const auto& fl = cfg_.faults;
  int id = static_cast<int>(fl.kill_robot);
  std::string why = "kill_robot fault";
  if (fl.kill_role != KillRole::none) {
    why = std::string("kill_role ") + role_key(fl.kill_role) + " fault";
    id = -1;
    if (fl.kill_role == KillRole::docking_leader) id = docking_leader_;
    if (fl.kill_role == KillRole::mac_leader) id = medium_.team() ? medium_.team()->leader() : 0;
    if (fl.kill_role == KillRole::docking) {
      for (auto& r : robots_)
        if (r->alive && r->ctl && in_docking_class(r->ctl->active())) id = r->id();
    }
    if (id < 0) {
      record(std::nullopt, FaultEventKind::not_applied,
             why + ": nobody holds the role at " + shortest(fl.kill_at_s) + " s");
      return;
    }
  }
  if (id >= n_) {
    record(id, FaultEventKind::not_applied, why + ": no such robot");
    return;
  }
  if (!robot(id).alive) {
    record(id, FaultEventKind::not_applied, why + ": robot is already dead");
    return;
  }
  kill(id, FaultEventKind::died, why + " at " + shortest(fl.kill_at_s) + " s");
}

// Brown-out: a robot whose bus falls below the brown-out voltage dies (checked every
// kMonitorPeriodS; the drive plant's bus is held per segment).
void Mission::monitor() {
  if (progress_) progress_(t(), docks_.size());
  const double brownout_v = cfg_.climb_params.body.brownout_v;
  for (auto& r : robots_) {
    const double v = r->plant->bus_voltage();
    if (r->alive && v < brownout_v && v > 0)
      kill(r->id(), FaultEventKind::brown_out,
           "bus " + shortest(v) + " V below " + shortest(brownout_v) + " V");
  }
  if (phase_ == MissionState::docking || phase_ == MissionState::placement ||
      phase_ == MissionState::power_up)
    sim_.schedule(des::Time::from_seconds(kMonitorPeriodS), [this] { monitor(); });
}

bool Mission::chain_complete() const {
  if (docking_leader_ < 0) return false;
  const auto& chain = world_.chain(world_.root(docking_leader_));
  int living_in_chain = 0;
  for (const int id : chain) living_in_chain += robots_[static_cast<std::size_t>(id)]->alive;
  return chain.size() > 1 && living_in_chain == living();
}

void Mission::chain_formed() {
  chain_s_ = t();
  phase_ = MissionState::climbing;
  sim_.stop();
}

int Mission::blocking_rear() const {
  if (docking_leader_ < 0) return -1;
  const double now = t();
  const auto& fp = cfg_.world.footprint;
  const world::Pose l = world_.pose(docking_leader_, now);
  const double c = std::cos(l.theta), s = std::sin(l.theta);
  // The centre of a robot coupled behind the leader.
  const double sx = l.p.x - fp.pitch_m() * c, sy = l.p.y - fp.pitch_m() * s;
  for (const auto& r : robots_) {
    if (r->alive || world_.root(r->id()) == world_.root(docking_leader_)) continue;
    const world::Pose p = world_.pose(r->id(), now);
    const double dx = p.p.x - sx, dy = p.p.y - sy;
    const double along = c * dx + s * dy, across = -s * dx + c * dy;
    if (std::abs(along) < fp.length_m / 2 && std::abs(across) < fp.width_m / 2) return r->id();
  }
  return -1;
}

// A dead robot stops where it is and its radio falls silent. The plan goes on without
// it: if it was the docking leader, the robot coupled in front of it (if any) calls for
// partners from now on and the dead one is decoupled (with none in front the mission
// cannot continue); a dead robot coupled in front of the docking leader stays coupled
// and the chain can never climb, so the mission ends (the thesis leaves a dead robot
// inside the chain open; the model does not decouple it or push it); when every living
// robot is in the chain, the chain is complete; a dead robot in the slot behind the
// docking leader ends the mission.
void Mission::kill(int id, FaultEventKind cause, const std::string& detail) {
  RobotIo& r = robot(id);
  if (!r.alive) return;
  r.halt();
  r.alive = false;
  dead_.push_back(id);
  sim_.cancel(r.motion_ev);
  sim_.cancel(r.dock_ev);
  if (r.ctl) r.ctl->stop();
  world_.set_leds(id, {});
  medium_.kill(id);
  r.enter(MissionState::failed);
  record(id, cause, detail);
  if (obs_) obs_->power(t(), id, false);
  // Before placement nobody depends on it yet; in the climb, climbing.cpp stops the chain.
  if (phase_ != MissionState::docking && phase_ != MissionState::placement) return;
  if (id == docking_leader_) {
    const auto& chain = world_.chain(world_.root(id));
    int next = -1;
    for (std::size_t k = 0; k < chain.size(); ++k)
      if (chain[k] == id && k > 0) next = chain[k - 1];
    docking_leader_ = next;
    new_docking_instance();
    if (next >= 0 && robot(next).alive) {
      world_.decouple(id, t());
      robot(next).ctl->activate_now(kLeaderSet);
      record(next, FaultEventKind::new_docking_leader,
             "robot " + std::to_string(id) + " at the rear died");
    } else {
      end_reason_ = "failed: docking leader " + std::to_string(id) + " died";
      phase_ = MissionState::failed;
      sim_.stop();
      return;
    }
  }
  if (phase_ != MissionState::docking) return;
  if (docking_leader_ >= 0 && world_.root(id) == world_.root(docking_leader_)) {
    // Coupled in front of the docking leader: the chain can grow but never climb.
    end_reason_ = "failed: robot " + std::to_string(id) +
                  " died inside the chain (a chain with a dead member cannot climb)";
    phase_ = MissionState::failed;
    sim_.stop();
    return;
  }
  if (chain_complete()) return chain_formed();
  if (living() == 1) {
    end_reason_ =
        "failed: no robot left to dock with docking leader " + std::to_string(docking_leader_);
    phase_ = MissionState::failed;
    sim_.stop();
    return;
  }
  if (const int b = blocking_rear(); b >= 0) {
    record(b, FaultEventKind::rear_blocked,
           "robot " + std::to_string(b) + " (dead) stands where the next robot would couple to " +
               std::to_string(docking_leader_));
    end_reason_ = "failed: rear of docking leader " + std::to_string(docking_leader_) +
                  " blocked by dead robot " + std::to_string(b);
    phase_ = MissionState::failed;
    sim_.stop();
  }
}

}  // namespace detail
}  // namespace gremlins::mission
