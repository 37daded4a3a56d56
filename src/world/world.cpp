// World (world.hpp): bodies, their segments and LEDs, the spatial grid, and the chains and
// docking. The sensors are in world_sensors.cpp, the event predictions in
// world_motion_prediction.cpp and world_optical_prediction.cpp, and affected_by() in
// world_affected.cpp.
#include "world/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace gremlins::world {

const char* to_string(WorldEventKind k) {
  switch (k) {
    case WorldEventKind::none:
      return "none";
    case WorldEventKind::contact:
      return "contact";
    case WorldEventKind::switches:
      return "switches";
    case WorldEventKind::boundary:
      return "boundary";
    case WorldEventKind::optics:
      return "optics";
    case WorldEventKind::horizon:
      return "horizon";
  }
  return "?";
}

World::World(WorldParams p, int robots)
    : p_(p),
      arena_(p.arena, robots, p.footprint.pitch_m()),
      fp_(p.footprint),
      optics_(p.optics),
      grid_(arena_.side(), p.prediction.grid_cell_m, robots),
      bodies_(robots) {
  for (int i = 0; i < robots; ++i) {
    bodies_[i].root = i;
    bodies_[i].chain = {i};
    bodies_[i].seg.start = {{arena_.side() / 2, arena_.side() / 2}, 0};
    grid_.set(i, bodies_[i].seg.start.p);
  }
}

Pose World::pose(int id, double t) const {
  const Body& b = bodies_[id];
  if (p_.shortcuts.pose_memo && b.memo_t == t && b.memo_epoch == epoch_) return b.memo;
  const Pose rp = bodies_[b.root].seg.pose_at(t);
  const Pose q = b.root == id ? rp : compose(rp, b.offset);
  b.memo = q;
  b.memo_t = t;
  b.memo_epoch = epoch_;
  return q;
}

void World::place(int id, const Pose& pose, double t) {
  assert(bodies_[id].root == id && bodies_[id].chain.size() == 1);
  set_segment(id, {pose, t, 0, 0});
  bodies_[id].blocked = false;
  grid_.set(id, pose.p);
}

bool World::set_motion(int id, double t, double v, double omega) {
  const int root = bodies_[id].root;
  Body& r = bodies_[root];
  const bool pressing = r.blocked && r.stopped_at == t;
  const Pose at = r.seg.pose_at(t);
  set_segment(root, {at, t, v, omega});
  r.blocked = false;
  anchor_chain(root, t);
  if (pressing && r.seg.moving()) {
    const WorldEvent e = next_motion_event(root, t);
    if (e.kind == WorldEventKind::contact && e.t <= t) {
      set_segment(root, {at, t, 0, 0});
      r.blocked = true;
      return false;
    }
  }
  return true;
}

void World::stop(int id, double t) {
  Body& r = bodies_[bodies_[id].root];
  set_segment(bodies_[id].root, {r.seg.pose_at(t), t, 0, 0});
  r.blocked = true;
  r.stopped_at = t;
  anchor_chain(bodies_[id].root, t);
}

double World::speed_bound(int id) const {
  const Body& b = bodies_[id];
  const MotionSegment& seg = bodies_[b.root].seg;
  // At rest the bound is 0 + 0 * radius = 0 whatever the radius: no norm needed.
  if (!seg.moving()) return 0;
  return seg.speed_bound(norm(b.offset.p) + p_.footprint.radius_m());
}

double World::centre_speed(int id) const {
  const Body& b = bodies_[id];
  return bodies_[b.root].seg.speed_bound(norm(b.offset.p));
}

double World::ring_speed(int id) const {
  const Body& b = bodies_[id];
  return bodies_[b.root].seg.speed_bound(norm(b.offset.p) + p_.optics.ring_radius_m);
}

void World::set_segment(int root_id, const MotionSegment& seg) {
  Body& b = bodies_[root_id];
  const bool was = b.seg.moving();
  b.prev_v = std::max(b.prev_v, std::abs(b.seg.v));
  b.prev_w = std::max(b.prev_w, std::abs(b.seg.omega));
  b.seg = seg;
  ++epoch_;
  if (was != seg.moving()) moving_roots_ += seg.moving() ? 1 : -1;
  if (!was && seg.moving() && moving_roots_ == 1) wake_all_ = true;
}

void World::set_leds(int id, LedState s) {
  if (s.any() && emitters_.empty()) wake_all_ = true;
  Body& b = bodies_[id];
  b.lit_since_affected = b.lit_since_affected || b.leds.any() || s.any();
  b.leds = s;
  const auto it = std::lower_bound(emitters_.begin(), emitters_.end(), id);
  const bool listed = it != emitters_.end() && *it == id;
  if (s.any() && !listed) emitters_.insert(it, id);
  if (!s.any() && listed) emitters_.erase(it);
}

void World::anchor_chain(int root_id, double t) {
  for (int m : bodies_[root_id].chain) {
    grid_.set(m, pose(m, t).p);
    vcap_ = std::max(vcap_, speed_bound(m));
  }
}

void World::rebin(double t) {
  if (t - last_rebin_ < p_.prediction.horizon_s / 2) return;
  double cap = 0;
  for (int i = 0; i < size(); ++i) {
    if (!bodies_[bodies_[i].root].seg.moving()) continue;
    grid_.set(i, pose(i, t).p);
    cap = std::max(cap, speed_bound(i));
  }
  vcap_ = cap;
  last_rebin_ = t;
}

double World::reach(double t, double t_end) const {
  return vcap_ * ((t_end - std::min(last_rebin_, t)) + (t_end - t));
}

void World::neighbours(int id, double t, double radius, std::vector<int>& out) {
  out.clear();
  const double r = radius + reach(t, t + p_.prediction.horizon_s);
  for (int m : bodies_[bodies_[id].root].chain) {
    grid_.query(pose(m, t).p, r, tmp_);
    out.insert(out.end(), tmp_.begin(), tmp_.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

Alignment World::alignment(int follower, int leader, double t) const {
  return world::alignment(fp_, pose(follower, t), pose(leader, t));
}

Alignment World::couple(int follower, int leader, double t) {
  const Alignment a = alignment(follower, leader, t);
  if (!a.aligned) return a;
  assert(bodies_[follower].root == follower && bodies_[leader].root != follower);
  const int lr = bodies_[leader].root;
  const Pose fpose = pose(follower, t);
  const Pose target = compose(pose(leader, t), Pose{{-p_.footprint.pitch_m(), 0}, 0});
  const Pose root_pose = pose(lr, t);
  std::vector<int> moved = bodies_[follower].chain;
  for (int m : moved) {
    const Pose rel = relative(fpose, pose(m, t));
    bodies_[m].offset = relative(root_pose, compose(target, rel));
  }
  set_segment(follower, {fpose, t, 0, 0});
  for (int m : moved) bodies_[m].root = lr;
  bodies_[follower].chain.clear();
  auto& ch = bodies_[lr].chain;
  ch.insert(ch.end(), moved.begin(), moved.end());
  ++epoch_;
  anchor_chain(lr, t);
  return a;
}

void World::decouple(int id, double t) {
  const int r = bodies_[id].root;
  if (r == id) return;
  auto& ch = bodies_[r].chain;
  const auto it = std::find(ch.begin(), ch.end(), id);
  std::vector<int> members(it, ch.end());
  std::vector<Pose> poses;
  for (int m : members) poses.push_back(pose(m, t));
  ch.erase(it, ch.end());
  Body& b = bodies_[id];
  set_segment(id, {poses[0], t, 0, 0});
  b.blocked = false;
  for (std::size_t k = 0; k < members.size(); ++k) {
    bodies_[members[k]].root = id;
    bodies_[members[k]].offset = relative(poses[0], poses[k]);
  }
  b.offset = {};
  b.chain = members;
  ++epoch_;
  anchor_chain(id, t);
}

}  // namespace gremlins::world
