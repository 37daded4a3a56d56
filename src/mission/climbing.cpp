#include <algorithm>
#include <vector>

#include "behavior/gait_table.hpp"
#include "mission/mission_impl.hpp"

namespace gremlins::mission::detail {

using behavior::MissionState;

// Climb and decoupling: the docked chain climbs (ClimbTrial on this kernel, from the
// charge each robot has left) and, on success, decouples at the top, rear robot first,
// decouple_s each.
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
  ClimbParams cp = cfg_.climb_params;
  if (cp.gait.robots != n_) cp.gait = behavior::generate_single_leg_gait(n_);
  cp.robots = cp.gait.robots;  // the robot count follows the gait table
  const auto& chain = world_.chain(world_.root(0));
  cp.start_dod.clear();
  for (const int id : chain)
    cp.start_dod.push_back(robot(id).plant->charge_drawn_ah(t()) /
                           cfg_.world.drive.battery.capacity_ah);
  const double climb_start = t();
  // With an observer the climb samples at the pose rate (its integration then stops at
  // every sample: the climb's figures can move within the solver tolerance).
  if (obs_) cp.trace_dt_s = 1 / cfg_.trace_pose_rate_hz;
  std::vector<double> start_q;
  for (const int id : chain) start_q.push_back(robot(id).plant->charge_drawn_ah(t()));
  ClimbTrial trial(sim_, cp, streams_, "climb/");
  trial.start();
  while (!trial.finished() && sim_.now() < limit && sim_.step()) {
    if (obs_) obs_->climb_progress(trial.result(), climb_start, t(), cp.gait, chain);
  }
  const ClimbResult& res = trial.result();
  const bool finished = trial.finished();
  if (obs_) {
    obs_->climb_progress(res, climb_start, t(), cp.gait, chain);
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
  climb_ =
      ClimbSummary{finished ? res.outcome : "time_limit", finished ? res.mechanism : "time-limit",
                   finished ? res.time_s : t() - climb_start, res.stair_reached};
  if (finished) {
    for (std::size_t k = 0; k < chain.size(); ++k)
      robot(chain[k]).climb_q = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
  }
  if (obs_) obs_->climb_end(t(), climb_->outcome, climb_->mechanism);
  if (!(finished && res.outcome == "success")) {
    for (auto& r : robots_) r->enter(MissionState::failed);
    end_reason_ = "failed: climb " + climb_->outcome;
    return;
  }
  for (auto& r : robots_) r->enter(MissionState::decoupling);
  std::vector<int> order(chain.begin(), chain.end());
  for (std::size_t k = order.size(); k-- > 1;) {
    sim_.schedule(des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(order.size() - k)),
                  [this, id = order[k]] {
                    world_.decouple(id, t());
                    if (obs_) obs_->decouple(t(), id);
                  });
  }
  const des::Time end =
      sim_.now() + des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(order.size() - 1));
  sim_.run_until(std::min(end, limit));
  for (auto& r : robots_) r->enter(MissionState::done);
  end_reason_ = "done";
}

}  // namespace gremlins::mission::detail
