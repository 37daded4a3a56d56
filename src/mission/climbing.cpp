#include <algorithm>
#include <vector>

#include "behavior/gait_table.hpp"
#include "mission/mission_impl.hpp"

namespace gremlins::mission::detail {

using behavior::MissionState;

// Climb and decoupling: the docked chain (the docking leader's, every living robot in it)
// climbs (ClimbTrial on this kernel, from the charge each robot has left) and, on
// success, decouples at the top, rear robot first, decouple_s each.
// A dead robot cannot move its lift or its wheels: a chain with a dead member does not
// climb (outcome "dead_robot", mechanism "dead-robot-in-chain"), and a member that dies
// during the climb stops it the same way. (A dead robot at the rear has left the chain
// already: the robot in front of it decoupled and became the docking leader.)
// The climb's trial samples its state every 1 / trace_pose_rate_hz whether or not an
// observer listens, so that observing changes no result (without one the samples are
// not kept).
void Mission::climb() {
  mark_phase(PhaseMark::climbing);
  for (auto& r : robots_) {
    if (r->ctl) r->ctl->stop();
    r->enter(MissionState::climbing);
  }
  if (!cfg_.climb) {
    end_reason_ = "done";
    for (auto& r : robots_) r->fsm = behavior::MissionFsm{};
    return;
  }
  const des::Time limit = des::Time::from_seconds(cfg_.limit_s());
  const std::vector<int> chain = world_.chain(world_.root(docking_leader_));
  const int members = static_cast<int>(chain.size());
  const auto dead_member = [&]() -> int {
    for (const int id : chain)
      if (!robot(id).alive) return id;
    return -1;
  };
  if (const int d = dead_member(); d >= 0) {
    climb_ = ClimbSummary{"dead_robot", "dead-robot-in-chain", 0, 0, chain, false, ""};
    if (obs_) obs_->climb_end(t(), climb_->outcome, climb_->mechanism);
    for (auto& r : robots_) r->enter(MissionState::failed);
    end_reason_ = "failed: climb dead_robot (robot " + std::to_string(d) + " in the chain is dead)";
    return;
  }
  ClimbParams cp = cfg_.climb_params;
  const bool generated = cp.gait.robots != members;
  // The configured table is for another chain: the travelling wave for this chain's size
  // (its N = 3 is table 5.1); validate warns, and the result names the gait that ran.
  if (generated) cp.gait = behavior::generate_travelling_wave_gait(members);
  cp.robots = cp.gait.robots;  // the robot count follows the gait table
  cp.start_dod.clear();
  for (const int id : chain)
    cp.start_dod.push_back(robot(id).plant->charge_drawn_ah(t()) /
                           cfg_.world.drive.battery.capacity_ah);
  const double climb_start = t();
  cp.trace_dt_s = 1 / cfg_.trace_pose_rate_hz;
  cp.keep_trace = obs_ != nullptr;  // the samples' events run either way
  std::vector<double> start_q;
  for (const int id : chain) start_q.push_back(robot(id).plant->charge_drawn_ah(t()));
  ClimbTrial trial(sim_, cp, streams_, "climb/");
  trial.start();
  while (!trial.finished() && sim_.now() < limit && sim_.step()) {
    if (const int d = dead_member(); d >= 0 && !trial.finished())
      trial.fail(ClimbOutcome::dead_robot, "dead-robot-in-chain",
                 "robot " + std::to_string(d) + " of the chain died during the climb");
    if (obs_) obs_->climb_progress(trial.result(), climb_start, t(), cp.gait, chain, start_q);
  }
  const ClimbResult& res = trial.result();
  const bool finished = trial.finished();
  if (obs_) {
    obs_->climb_progress(res, climb_start, t(), cp.gait, chain, start_q);
    // The climb's charge (its own battery model) on top of the charge at its start;
    // the bus voltage of the last sample.
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const double used = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
      const double v = !res.trace.empty() && k < res.trace.back().bus_v.size()
                           ? res.trace.back().bus_v[k]
                           : robot(chain[k]).plant->bus_voltage();
      obs_->battery(t(), chain[k], start_q[k] + used, v);
    }
  }
  climb_ = ClimbSummary{finished ? outcome_name(res.outcome) : "time_limit",
                        finished ? res.mechanism : "time-limit",
                        finished ? res.time_s : t() - climb_start,
                        res.stair_reached,
                        chain,
                        generated,
                        cp.gait.name};
  if (finished) {
    for (std::size_t k = 0; k < chain.size(); ++k)
      robot(chain[k]).climb_q = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
  }
  if (obs_) obs_->climb_end(t(), climb_->outcome, climb_->mechanism);
  if (!(finished && res.outcome == ClimbOutcome::success)) {
    for (auto& r : robots_) r->enter(MissionState::failed);
    end_reason_ = "failed: climb " + climb_->outcome;
    return;
  }
  for (auto& r : robots_) r->enter(MissionState::decoupling);
  for (std::size_t k = chain.size(); k-- > 1;) {
    sim_.schedule(des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(chain.size() - k)),
                  [this, id = chain[k]] {
                    world_.decouple(id, t());
                    if (obs_) obs_->decouple(t(), id);
                  });
  }
  const des::Time end =
      sim_.now() + des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(chain.size() - 1));
  sim_.run_until(std::min(end, limit));
  for (auto& r : robots_) r->enter(MissionState::done);
  end_reason_ = "done";
}

}  // namespace gremlins::mission::detail
