#include <algorithm>
#include <cmath>

#include "mission/mission_impl.hpp"

namespace gremlins::mission::detail {

void Mission::predict(int id) {
  const double now = t();
  affected_.clear();
  world_.affected_by(id, now, affected_);
  for (const int j : affected_) {
    RobotIo& r = robot(j);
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
  RobotIo& r = robot(id);
  const double now = t();
  if (k == world::WorldEventKind::contact) {
    sim_.cancel(r.motion_ev);
    world_.stop(id, now);
    r.plant->command(now, 0, 0);
    pose_changed(id);
    predict(id);
    if (r.scripted) {
      if (r.script_next) r.script_next();
    } else if (auto* s = r.active_set()) {
      s->contact();
    }
    return;
  }
  if (k == world::WorldEventKind::switches && obs_) {
    const auto b = r.bumpers();
    if (b.front_left != r.last_bumpers.front_left || b.front_right != r.last_bumpers.front_right ||
        b.stair != r.last_bumpers.stair) {
      obs_->bumpers(now, id, b);
      r.last_bumpers = b;
    }
  }
  predict(id);
  if (k == world::WorldEventKind::boundary && world_.in_boundary_zone(id, now) && !r.scripted) {
    if (auto* s = r.active_set()) s->boundary();
  }
}

void Mission::deliver(int from, int to, behavior::MissionRequest what, int arg) {
  RobotIo& r = *robots_.at(static_cast<std::size_t>(to));
  if (!r.alive || t() < deaf_until_[static_cast<std::size_t>(to)]) return;
  if (obs_) obs_->request(t(), from, to, what, arg);
  if (auto* s = r.active_set()) s->request(static_cast<behavior::RobotId>(from), what, arg);
}

}  // namespace gremlins::mission::detail
