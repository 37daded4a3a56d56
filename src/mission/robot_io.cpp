#include <algorithm>
#include <cmath>
#include <numbers>

#include "behavior/perform_dock.hpp"
#include "mission/mission_impl.hpp"
#include "mission/sensor_models.hpp"

namespace gremlins::mission::detail {

using behavior::MissionRequest;
using behavior::MissionState;
using behavior::SetId;

RobotIo::RobotIo(Mission& m, int id)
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

behavior::MissionSet* RobotIo::active_set() const {
  if (!ctl || !ctl->running()) return nullptr;
  const SetId s = ctl->active();
  if (s == behavior::kIdle) return nullptr;
  return sets[static_cast<std::size_t>(s) - 1].get();
}

std::uint8_t RobotIo::receivers() {
  if (!alive) return 0;
  const double now = m_.t();
  const std::uint8_t seen = m_.world_.visible(id_, now);
  const robot::IrNoiseParams& np = m_.cfg_.world.ir_noise;
  const double window = ir_read_s < 0 ? np.detection_interval_s : now - ir_read_s;
  ir_read_s = now;
  const std::uint8_t v = latch_receivers(seen, window, np, ir_rng);
  if (m_.obs_ && v != last_ir) m_.obs_->ir(now, id_, v);
  last_ir = v;
  return v;
}

behavior::BumperState RobotIo::bumpers() {
  const world::Bumpers b = m_.world_.bumpers(id_, m_.t());
  return {b.front_left, b.front_right, b.stair};
}

std::optional<behavior::RelativePose> RobotIo::leader_estimate() {
  const int l = m_.docking_leader_;
  if (l < 0 || l == id_) return std::nullopt;
  const double t = m_.t();
  behavior::RelativePose r =
      estimate_leader(m_.world_.pose(id_, t), m_.world_.pose(l, t), m_.cfg_.estimate_position_sd_m,
                      m_.cfg_.estimate_heading_sd_rad, est_rng);
  if (id_ == m_.cfg_.faults.misaligned_robot && t < m_.cfg_.faults.misaligned_until_s)
    r.y += m_.cfg_.faults.misalignment_m;
  return r;
}

behavior::RobotId RobotIo::docking_leader() const {
  return static_cast<behavior::RobotId>(std::max(m_.docking_leader_, 0));
}

void RobotIo::command(double dl, double dr, double distance_revs) {
  if (!alive) return;
  const double t = m_.t();
  m_.sim_.cancel(motion_ev);
  if (m_.world_.blocked(id_)) plant->set_stalled(t, false);
  const robot::BodyMotion bm = plant->command(t, dl, dr);
  // Refused: driving deeper into the contact just reported; the robot presses, stalled,
  // until its next command (the motion's own timer below still runs).
  const bool moves = m_.world_.set_motion(id_, t, bm.v, bm.omega);
  m_.pose_changed(id_);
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

void RobotIo::drive(double d) {
  const auto& p = m_.cfg_.world.drive;
  const double duty = d >= 0 ? m_.cfg_.drive_duty : -m_.cfg_.drive_duty;
  command(duty, duty, std::abs(d) / (2 * std::numbers::pi * p.wheel_radius_m));
}

void RobotIo::turn(double a) {
  const auto& p = m_.cfg_.world.drive;
  const double duty = a >= 0 ? m_.cfg_.turn_duty : -m_.cfg_.turn_duty;
  command(-duty, duty, std::abs(a) * p.track_m / 2 / (2 * std::numbers::pi * p.wheel_radius_m));
}

void RobotIo::forward() {
  command(m_.cfg_.drive_duty, m_.cfg_.drive_duty, 0);
}

void RobotIo::halt() {
  m_.sim_.cancel(motion_ev);
  if (!m_.world_.segment(id_).moving() && plant->motion().v == 0 && plant->motion().omega == 0 &&
      plant->motor_current_a(0) == 0 && plant->motor_current_a(1) == 0)
    return;
  const double t = m_.t();
  plant->command(t, 0, 0);
  m_.world_.set_motion(id_, t, 0, 0);
  m_.pose_changed(id_);
  m_.predict(id_);
}

void RobotIo::set_leds(std::uint8_t quadrants, bool fine) {
  m_.world_.set_leds(id_, world::LedState{quadrants, fine});
  if (m_.obs_) m_.obs_->leds(m_.t(), id_, quadrants, fine);
}

void RobotIo::request(behavior::RobotId to, MissionRequest what, int arg) {
  if (!alive || m_.t() < m_.deaf_until_[static_cast<std::size_t>(id_)]) return;
  // Through the medium: over the MAC in this robot's next data slot (mac.request_fields),
  // over the ideal medium after its latency; a request the medium cannot queue is lost
  // like one in a lost packet (the sets retry on their own timeouts).
  if (!m_.medium_.comms(id_).send_request(to, static_cast<std::uint8_t>(what),
                                          static_cast<std::uint8_t>(arg)))
    ++m_.requests_unsent_;
}

bool RobotIo::requests_sent() const {
  return m_.medium_.comms(id_).requests_pending() == 0;
}

double RobotIo::odometer_m() {
  // The encoders' counts (drive_plant.hpp: rim revolutions, slip included), as distance.
  const auto& p = m_.cfg_.world.drive;
  const double t = m_.t();
  const auto counts = plant->encoder_count(0, t) + plant->encoder_count(1, t);
  return static_cast<double>(counts) * std::numbers::pi * p.wheel_radius_m / p.counts_per_rev;
}

double RobotIo::wheel_track_m() const {
  return m_.cfg_.world.drive.track_m;
}

void RobotIo::perform_dock(behavior::RobotId leader) {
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
    if (alive && m_.robot(l).alive && l == m_.docking_leader_) {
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
    ++m_.couplings_tried_;
    if (!ok) ++m_.couplings_missed_;
    if (m_.obs_) m_.obs_->dock_attempt(now, id_, l, ok, a);
    if (auto* s = active_set(); s && s->id() == kPerform) s->dock_result(ok);
    if (ok) m_.dock_done(id_, l);
  });
}

bool RobotIo::applicable(behavior::TaskId, SetId entry) const {
  if (!alive || scripted || m_.phase_ != MissionState::docking) return false;
  const bool leader = m_.docking_leader_ == id_;
  const bool in_chain = m_.world_.chain(m_.world_.root(id_)).size() > 1;
  switch (entry) {
    case kLeaderSet:
      return leader;
    case kMethodical:
    case kWander: {
      const SearchMode mode = entry == kMethodical ? SearchMode::methodical : SearchMode::wander;
      if (leader || in_chain || mem.found || m_.cfg_.search_of(id_) != mode) return false;
      return m_.cfg_.search_policy == SearchPolicy::concurrent || !hears_peer_docking();
    }
    case kDetermine:
      return !leader && !in_chain && mem.found && m_.docking_leader_ >= 0;
    default:
      return false;
  }
}

bool RobotIo::hears_peer_docking() const {
  const des::Time now = m_.sim_.now();
  heard_.clear();
  m_.medium_.comms(id_).claims(kDockingTask, now,
                               now - des::Time::from_seconds(ctl->params().tau_s), heard_);
  for (const auto& c : heard_)
    if (c.current && c.instance == m_.instance_) return true;
  return false;
}

void RobotIo::enter(MissionState s) {
  if (fsm.state() == s) return;
  if (!behavior::allowed(fsm.state(), s)) return;
  fsm.enter(s);
  if (m_.obs_) m_.obs_->fsm(m_.t(), id_, s);
}

}  // namespace gremlins::mission::detail
