#include <cmath>
#include <memory>
#include <numbers>

#include "mission/mission_impl.hpp"
#include "mission/sensor_models.hpp"

namespace gremlins::mission::detail {

using behavior::MissionState;

namespace {
// Placement: the operator's passes (turn, drive) before the final turns, and the
// tolerances it corrects to.
constexpr int kPlacementPasses = 6;
constexpr double kPlacementTolM = 0.005;
constexpr double kPlacementTolRad = 0.002;
}  // namespace

// Placement: the docking leader is driven (remote control in the thesis; a script here,
// on the true pose) to face the riser riser_gap_m in front of it, on the stairs' centre
// line. The drive curves (the two motors differ), so the operator corrects: turn and
// drive again until within kPlacementTolM, at most kPlacementPasses times, then face the
// riser (at most three turns, to kPlacementTolRad).
void Mission::start_placement() {
  election_s_ = t();
  phase_ = MissionState::placement;
  mark_phase(PhaseMark::placement);
  docking_leader_ = mac_leader_;
  // (The mac_leader role is reported at the MAC's frames.)
  if (obs_) obs_->role(t(), mac_leader_, Role::docking_leader, true);
  RobotIo& l = robot(docking_leader_);
  l.enter(MissionState::placement);
  l.scripted = true;
  const world::Vec2 goal{side_ - cfg_.riser_gap_m - cfg_.world.footprint.length_m / 2, side_ / 2};
  auto step = std::make_shared<int>(0);
  l.script_next = [this, &l, goal, step]() mutable {
    const world::Pose p = world_.pose(l.id(), t());
    const double dx = goal.x - p.p.x, dy = goal.y - p.p.y;
    const int k = (*step)++;
    const bool far = std::hypot(dx, dy) > kPlacementTolM;
    if (k < 2 * kPlacementPasses && far) {
      if (k % 2 == 0) return l.turn(wrap_angle(std::atan2(dy, dx) - p.theta));
      return l.drive(std::hypot(dx, dy));
    }
    if (k < 2 * kPlacementPasses) *step = 2 * kPlacementPasses + 1;
    if (*step <= 2 * kPlacementPasses + 3 && std::abs(wrap_angle(-p.theta)) > kPlacementTolRad)
      return l.turn(wrap_angle(-p.theta));
    l.scripted = false;
    sim_.schedule(des::Time{}, [this] { start_docking(); });
    l.script_next = nullptr;  // destroys this lambda: nothing of it is used after
  };
  l.script_next();
}

void Mission::keep_clear(int id, bool retreated) {
  RobotIo& r = robot(id);
  if (cfg_.wait_lane_m <= 0 || !r.alive || r.coupled || r.scripted || !(r.mem.found || retreated) ||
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
  const double turn = wrap_angle(est->theta + k * std::numbers::pi / 2);
  const double out = cfg_.wait_lane_m - std::abs(ry);
  run_script(r, {[&r, turn] { r.turn(turn); }, [&r, out] { r.drive(out); }});
}

void Mission::retreat(int id) {
  RobotIo& r = robot(id);
  if (!r.alive || r.coupled || phase_ != MissionState::docking) return;
  run_script(r,
             {[this, &r] { r.drive(-cfg_.retreat_back_m); }, [&r] { r.turn(std::numbers::pi / 2); },
              [this, &r] { r.drive(cfg_.retreat_side_m); }},
             [this, id] { keep_clear(id, true); });
}

void Mission::run_script(RobotIo& r, std::vector<std::function<void()>> moves,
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

}  // namespace gremlins::mission::detail
