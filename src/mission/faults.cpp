#include <charconv>
#include <string>

#include "mission/mission_impl.hpp"

namespace gremlins::mission::detail {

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
}  // namespace

void Mission::schedule_faults() {
  const auto& fl = cfg_.faults;
  if (fl.kill_robot >= 0 || fl.kill_role != KillRole::none) {
    sim_.schedule_at(des::Time::from_seconds(fl.kill_at_s), [this, &fl] {
      int id = static_cast<int>(fl.kill_robot);
      if (fl.kill_role == KillRole::docking_leader) id = docking_leader_;
      if (fl.kill_role == KillRole::mac_leader) id = medium_.team() ? medium_.team()->leader() : 0;
      if (fl.kill_role == KillRole::docking) {
        id = -1;
        for (auto& r : robots_)
          if (r->alive && r->ctl && in_docking_class(r->ctl->active())) id = r->id();
      }
      if (id >= 0 && id < n_) kill(id, "fault at " + shortest(fl.kill_at_s) + " s");
    });
  }
  if (fl.deaf_robot >= 0 && fl.deaf_robot < n_) {
    // Before deaf_from_s the robot hears: deaf_until_ applies from deaf_from_s only.
    const double until = fl.deaf_from_s + fl.deaf_for_s;
    sim_.schedule_at(des::Time::from_seconds(fl.deaf_from_s), [this, &fl, until] {
      deaf_until_[static_cast<std::size_t>(fl.deaf_robot)] = until;
      if (medium_.team()) medium_.team()->mac(static_cast<int>(fl.deaf_robot)).power_off();
      sim_.schedule_at(des::Time::from_seconds(until), [this, &fl] {
        if (medium_.team() && robot(static_cast<int>(fl.deaf_robot)).alive)
          medium_.team()->mac(static_cast<int>(fl.deaf_robot)).power_on();
      });
    });
  }
  sim_.schedule(des::Time::from_seconds(kMonitorPeriodS), [this] { monitor(); });
}

// Brown-out: a robot whose bus falls below the brown-out voltage dies (checked every
// kMonitorPeriodS; the drive plant's bus is held per segment).
void Mission::monitor() {
  if (progress_) progress_(t(), docks_.size());
  const double brownout_v = cfg_.climb_params.body.brownout_v;
  for (auto& r : robots_)
    if (r->alive && r->plant->bus_voltage() < brownout_v && r->plant->bus_voltage() > 0)
      kill(r->id(), "brown-out");
  if (phase_ == MissionState::docking || phase_ == MissionState::placement ||
      phase_ == MissionState::power_up)
    sim_.schedule(des::Time::from_seconds(kMonitorPeriodS), [this] { monitor(); });
}

void Mission::kill(int id, const std::string& why) {
  RobotIo& r = robot(id);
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
  if (obs_) obs_->power(t(), id, false);
  if (id == docking_leader_) {
    // The chain's rear robot is gone: the robot coupled in front of it (if any) calls for
    // partners from now on; with none left the mission cannot continue.
    const int root = world_.root(id);
    const auto& chain = world_.chain(root);
    int next = -1;
    for (std::size_t k = 0; k < chain.size(); ++k)
      if (chain[k] == id && k > 0) next = chain[k - 1];
    docking_leader_ = next;
    new_docking_instance();
    if (next >= 0 && robot(next).alive) {
      world_.decouple(id, t());
      robot(next).ctl->activate_now(kLeaderSet);
      events_.push_back("robot " + std::to_string(next) + " is the new docking leader");
    } else {
      end_reason_ = "failed: docking leader " + std::to_string(id) + " died";
      phase_ = MissionState::failed;
      sim_.stop();
    }
  }
}

}  // namespace gremlins::mission::detail
