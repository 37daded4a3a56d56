#include <algorithm>
#include <cmath>
#include <random>

#include "behavior/leader.hpp"
#include "mission/mission_impl.hpp"
#include "mission/sensor_models.hpp"

namespace gremlins::mission::detail {

using behavior::MissionRequest;
using behavior::MissionState;
using behavior::SetId;

// Docking phase: every controller starts; the docking leader runs its set at once.
void Mission::start_docking() {
  placement_s_ = t();
  if (docking_leader_ >= 0) {
    const world::Pose p = world_.pose(docking_leader_, t());
    placement_error_m_ = std::hypot(
        p.p.x - (side_ - cfg_.riser_gap_m - cfg_.world.footprint.length_m / 2), p.p.y - side_ / 2);
    placement_heading_rad_ = std::abs(wrap_angle(p.theta));
  }
  // Timing scaled with the frame (look_frames, tau_frames, psi_frames): the controllers,
  // not started yet, are made again with the scaled parameters.
  // The latest frame period: the mean over the run so far includes the short frames of
  // the power-up, when fewer robots had slots.
  const double latency = std::max(request_latency_s(), last_frame_s_);
  sets_.look_s = std::max(cfg_.sets.look_s, cfg_.look_frames * latency);
  sets_.accept_wait_s = std::max(cfg_.sets.accept_wait_s, 2 * latency);
  const bool scaled = cfg_.frame_scaled_alliance;
  const double slow = scaled ? std::max(1.0, latency / cfg_.reference_frame_s) : 1.0;
  AllianceAsRun as_run;
  as_run.frame_scaled = scaled;
  as_run.latency_s = latency;
  as_run.slow_factor = slow;
  as_run.look_s = sets_.look_s;
  as_run.accept_wait_s = sets_.accept_wait_s;
  for (auto& r : robots_) {
    behavior::AllianceParams ap = alliance_params(r->id());
    // The docking leader arbitrates: a claimant yields when it answers "busy".
    if (cfg_.sets.leader_arbitrates) ap.acquiesce = behavior::AcquiesceRule::lambda_only;
    if (scaled) {
      ap.tau_s = std::max(ap.tau_s, cfg_.tau_frames * latency);
      for (auto& sp : ap.sets)
        sp.psi_s = std::min(sp.lambda_s, std::max(sp.psi_s, cfg_.psi_frames * latency));
      for (SetId s = kDetermine; s <= kPerform; ++s) {
        auto& sp = ap.sets[static_cast<std::size_t>(s) - 1];
        sp.delta_slow /= slow;
        sp.phi_s *= slow;
        sp.lambda_s *= slow;
      }
    }
    as_run.acquiesce = behavior::acquiesce_name(ap.acquiesce);
    as_run.tau_s.push_back(ap.tau_s);
    as_run.sets.push_back(ap.sets);
    r->ctl = std::make_unique<behavior::Controller>(sim_, static_cast<behavior::RobotId>(r->id()),
                                                    table_, ap, medium_.comms(r->id()), *r, this);
    for (int s = 1; s <= kSets; ++s)
      r->ctl->set_action(static_cast<SetId>(s), r->sets[static_cast<std::size_t>(s) - 1].get());
    if (instance_ > 0) r->ctl->set_instance(kDockingTask, instance_);  // a leader died in placement
  }
  alliance_as_run_ = std::move(as_run);
  if (obs_) obs_->alliance_as_run(t(), *alliance_as_run_);
  phase_ = MissionState::docking;
  mark_phase(PhaseMark::docking);
  des::Engine phases = streams_.stream("alliance/update-phase");
  std::uniform_real_distribution<double> u(0, cfg_.alliance.update_period_s);
  des::Engine spread = streams_.stream("mission/start");
  std::uniform_real_distribution<double> us(0, cfg_.start_spread_s);
  for (auto& r : robots_) {
    r->scripted = false;
    if (!r->alive) continue;
    r->enter(MissionState::docking);
    const double delay = r->id() == docking_leader_ ? 0.0 : us(spread);
    const des::Time phase =
        des::Time::from_seconds(u(phases)) % des::Time::from_seconds(cfg_.alliance.update_period_s);
    if (delay == 0) {
      r->ctl->start(phase);
    } else {
      sim_.schedule(des::Time::from_seconds(delay), [&r = *r, phase] {
        if (r.alive) r.ctl->start(phase);
      });
    }
  }
  if (docking_leader_ >= 0 && robot(docking_leader_).alive)
    robot(docking_leader_).ctl->activate_now(kLeaderSet);
}

void Mission::new_docking_instance() {
  ++instance_;
  for (auto& r : robots_) {
    r->mem.found = false;
    if (r->alive && r->ctl) r->ctl->set_instance(kDockingTask, instance_);
  }
}

void Mission::dock_done(int follower, int leader) {
  RobotIo& f = robot(follower);
  f.coupled = true;
  current_.end_s = t();
  current_.follower = follower;
  current_.leader = leader;
  docks_.push_back(current_);
  current_ = DockRecord{};
  if (obs_) obs_->couple(t(), follower, leader);
  // The docked robot is the new docking leader (5.3.1 step 10).
  RobotIo& old = robot(leader);
  if (auto* s = old.active_set(); s && s->id() == kLeaderSet)
    static_cast<behavior::Leader*>(s)->relieve();
  if (obs_) {
    obs_->role(t(), leader, Role::docking_leader, false);
    obs_->role(t(), follower, Role::docking_leader, true);
  }
  docking_leader_ = follower;
  if (cfg_.mac_follows_docking_leader && medium_.team()) {
    mac::Team& team = *medium_.team();
    const int ml = team.leader();
    if (ml >= 0 && ml != follower && team.mac(ml).hand_over(static_cast<mac::RobotId>(follower)))
      ++mac_handovers_;
  }
  new_docking_instance();
  if (chain_complete()) return chain_formed();
  f.ctl->activate_now(kLeaderSet);
}

void Mission::activated(behavior::RobotId r, SetId s, des::Time at, behavior::ActivationCause c) {
  if (obs_) obs_->activated(r, s, at, c);
  if (s != kDetermine) return;
  if (current_.start_s < 0) current_.start_s = at.to_seconds();
  if (occupancy_.in_class() > 0) ++current_.redundant_activations;
  occupancy_.enter(at);
}

void Mission::deactivated(behavior::RobotId r, SetId s, des::Time at, behavior::EndCause c) {
  if (obs_) obs_->deactivated(r, s, at, c);
  if ((s == kMethodical || s == kWander) && c == behavior::EndCause::completed)
    sim_.schedule(des::Time{}, [this, r] { keep_clear(r); });
  if (!in_docking_class(s)) return;
  const bool done = c == behavior::EndCause::completed;
  if (done && s != kPerform) return;
  occupancy_.leave(at);
  RobotIo& rb = robot(r);
  if (!done) {
    ++current_.failed_class_activations;
    if (c == behavior::EndCause::acquiesced_psi) ++current_.takeovers;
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

}  // namespace gremlins::mission::detail
