#include "world/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "world/crossing.hpp"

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
      arena_(p.arena, robots),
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
  const Pose rp = bodies_[b.root].seg.pose_at(t);
  return b.root == id ? rp : compose(rp, b.offset);
}

void World::place(int id, const Pose& pose, double t) {
  assert(bodies_[id].root == id && bodies_[id].chain.size() == 1);
  bodies_[id].seg = {pose, t, 0, 0};
  bodies_[id].blocked = false;
  grid_.set(id, pose.p);
}

void World::set_motion(int id, double t, double v, double omega) {
  Body& r = bodies_[bodies_[id].root];
  r.seg = {r.seg.pose_at(t), t, v, omega};
  r.blocked = false;
  anchor_chain(bodies_[id].root, t);
}

void World::stop(int id, double t) {
  Body& r = bodies_[bodies_[id].root];
  r.seg = {r.seg.pose_at(t), t, 0, 0};
  r.blocked = true;
  anchor_chain(bodies_[id].root, t);
}

double World::speed_bound(int id) const {
  const Body& b = bodies_[id];
  return bodies_[b.root].seg.speed_bound(norm(b.offset.p) + p_.footprint.radius_m());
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

double World::switch_value(Vec2 p, int self, const std::vector<int>& others,
                           const std::vector<Pose>& poses) const {
  double d = arena_.wall_distance(p);
  for (std::size_t k = 0; k < others.size(); ++k)
    if (others[k] != self) d = std::min(d, signed_distance(p, fp_.quad(poses[k])));
  return d;
}

Bumpers World::bumpers(int id, double t) const {
  std::vector<int> near;
  grid_.query(pose(id, t).p, 2 * p_.footprint.radius_m() + reach(t, t), near);
  std::vector<Pose> poses;
  for (int k : near) poses.push_back(pose(k, t));
  const Pose me = pose(id, t);
  const double travel = p_.footprint.switch_travel_m;
  Bumpers b;
  b.front_left = switch_value(me.to_world(fp_.front_left_switch()), id, near, poses) <= travel;
  b.front_right = switch_value(me.to_world(fp_.front_right_switch()), id, near, poses) <= travel;
  b.stair = arena_.riser_distance(me.to_world(fp_.stair_switch())) <= travel;
  return b;
}

bool World::in_boundary_zone(int id, double t) const {
  return arena_.wall_distance(fp_.quad(pose(id, t))) <= p_.arena.boundary_margin_m;
}

namespace {

// Speed and turn-rate bounds of the bodies of a prediction, for the terms' safe times.
struct Rates {
  const std::vector<double>* speed = nullptr;
  const std::vector<double>* turn = nullptr;
  double horizon = 0;
};

// Max over the active sources of the emitters of min(cone margin, occlusion clearances),
// with its safe time (crossing.hpp) when `rates` are given.
double receiver_margin_at(const OpticalArray& optics, const Footprint& fp, int r, int self,
                          const Pose& me, const std::vector<int>& ids,
                          const std::vector<Pose>& poses, const std::vector<Quad>& quads,
                          const std::vector<LedState>& leds, const Rates& rates = {},
                          double* safe = nullptr) {
  SafeMax best;
  const OpticalElement& rec = optics.receiver(r);
  const Frame mf(me);
  const Vec2 R = mf.to_world(rec.p);
  const double rad = fp.params().radius_m();
  std::size_t me_k = 0;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == self) me_k = k;
  auto speed = [&](std::size_t k) { return rates.speed ? (*rates.speed)[k] : 0.0; };
  auto turn = [&](std::size_t k) { return rates.turn ? (*rates.turn)[k] : 0.0; };
  auto source = [&](std::size_t e, const Frame& ef, const OpticalElement& led) {
    const double m = OpticalArray::cone_margin(led, ef, rec, mf);
    const Vec2 E = ef.to_world(led.p);
    // The cone terms move with both bodies and turn with them over |d| (plus what the
    // bodies can travel within the horizon).
    const double v = speed(e) + speed(me_k);
    const double cone_rate = v + (turn(e) + turn(me_k)) * (norm(R - E) + v * rates.horizon);
    SafeMin pair;
    pair.add(m, safe_time(m, cone_rate));
    if (m <= best.value) {
      best.add_dominated(pair.safe());
      return;
    }
    for (std::size_t o = 0; o < ids.size(); ++o) {
      if (o == e || ids[o] == self) continue;
      if (point_segment_distance(poses[o].p, E, R) - rad >= pair.value) continue;
      const double c = signed_distance(E, R, quads[o]);
      pair.add(c, safe_time(c, v + speed(o)));
      if (pair.value <= best.value) {
        best.add_dominated(pair.safe());
        return;
      }
    }
    best.add(pair.value, pair.safe());
  };
  for (std::size_t e = 0; e < ids.size(); ++e) {
    if (ids[e] == self || !leds[e].any()) continue;
    const Frame ef(poses[e]);
    for (int j = 0; j < kLeds; ++j)
      if (leds[e].quadrants & LedState::bit(OpticalArray::quadrant_of(j)))
        source(e, ef, optics.led(j));
    if (leds[e].fine) source(e, ef, optics.fine_led());
  }
  if (safe) *safe = best.safe();
  return best.value;
}

}  // namespace

double World::receiver_margin(int id, int r, double t) const {
  std::vector<int> near;
  grid_.query(pose(id, t).p, optics_.max_range() + p_.footprint.radius_m() + reach(t, t), near);
  std::vector<Pose> poses;
  std::vector<Quad> quads;
  std::vector<LedState> leds;
  for (int k : near) {
    poses.push_back(pose(k, t));
    quads.push_back(fp_.quad(poses.back()));
    leds.push_back(bodies_[k].leds);
  }
  return receiver_margin_at(optics_, fp_, r, id, pose(id, t), near, poses, quads, leds);
}

std::uint8_t World::visible(int id, double t) const {
  std::uint8_t bits = 0;
  for (int r = 0; r < kReceivers; ++r)
    if (receiver_margin(id, r, t) > 0) bits |= static_cast<std::uint8_t>(1u << r);
  return bits;
}

bool World::sees(int id, int r, int emitter, int led, double t) const {
  const Pose me = pose(id, t), ep = pose(emitter, t);
  const OpticalElement& src = led < 0 ? optics_.fine_led() : optics_.led(led);
  double m = OpticalArray::cone_margin(src, ep, optics_.receiver(r), me);
  const Vec2 E = ep.to_world(src.p), R = me.to_world(optics_.receiver(r).p);
  for (int o = 0; o < size(); ++o)
    if (o != id && o != emitter) m = std::min(m, signed_distance(E, R, fp_.quad(pose(o, t))));
  return m > 0;
}

WorldEvent World::next_motion_event(int id, double t) {
  rebin(t);
  const int r = bodies_[id].root;
  const std::vector<int>& ch = bodies_[r].chain;
  const auto& pp = p_.prediction;
  const double travel = p_.footprint.switch_travel_m;
  neighbours(r, t, 2 * p_.footprint.radius_m() + travel + pp.contact_slop_m, cand_);
  std::erase_if(cand_, [&](int k) { return bodies_[k].root == r; });
  bool moving = false;
  for (int m : ch) moving = moving || speed_bound(m) > 0;
  for (int k : cand_) moving = moving || speed_bound(k) > 0;
  if (!moving) return {};
  // Switch points see the chain mates as well as the candidates.
  std::vector<int> all(ch.begin(), ch.end());
  all.insert(all.end(), cand_.begin(), cand_.end());
  std::vector<Pose> poses(all.size());
  std::vector<Quad> quads(all.size());
  std::vector<double> speed(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) speed[k] = speed_bound(all[k]);
  const std::size_t nc = ch.size();
  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    out.assign(2 + 3 * nc, 0);
    safe.assign(2 + 3 * nc, 0);
    for (std::size_t k = 0; k < all.size(); ++k) {
      poses[k] = pose(all[k], tau);
      quads[k] = fp_.quad(poses[k]);
    }
    SafeMin contact, wall;
    for (std::size_t m = 0; m < nc; ++m) {
      const double wd = arena_.wall_distance(quads[m]);
      contact.add(wd - pp.contact_slop_m, safe_time(wd - pp.contact_slop_m, speed[m]));
      wall.add(wd - p_.arena.boundary_margin_m,
               safe_time(wd - p_.arena.boundary_margin_m, speed[m]));
      for (std::size_t k = nc; k < all.size(); ++k) {
        const double d = signed_distance(quads[m], quads[k]) - pp.contact_slop_m;
        contact.add(d, safe_time(d, speed[m] + speed[k]));
      }
      const Vec2 sw[2] = {poses[m].to_world(fp_.front_left_switch()),
                          poses[m].to_world(fp_.front_right_switch())};
      for (int s = 0; s < 2; ++s) {
        SafeMin sm;
        const double dw = arena_.wall_distance(sw[s]) - travel;
        sm.add(dw, safe_time(dw, speed[m]));
        for (std::size_t k = 0; k < all.size(); ++k) {
          if (k == m) continue;
          const double d = signed_distance(sw[s], quads[k]) - travel;
          // Chain mates move rigidly with this member: their distance is constant.
          sm.add(d, safe_time(d, k < nc ? 0.0 : speed[m] + speed[k]));
        }
        out[2 + 3 * m + s] = sm.value;
        safe[2 + 3 * m + s] = sm.safe();
      }
      const double st = arena_.riser_distance(poses[m].to_world(fp_.stair_switch())) - travel;
      out[2 + 3 * m + 2] = st;
      safe[2 + 3 * m + 2] = safe_time(st, speed[m]);
    }
    out[0] = contact.value;
    safe[0] = contact.safe();
    out[1] = wall.value;
    safe[1] = wall.safe();
  };
  const double t1 = t + pp.horizon_s;
  const Crossing c =
      first_crossing(eval, t, t1, pp.min_step_s, pp.time_tolerance_s, f0_, f1_, fm_, safe_);
  if (!c.found()) return {t1, t1, WorldEventKind::horizon};
  WorldEventKind k = WorldEventKind::switches;
  if (c.index == 0) k = f0_[0] > 0 ? WorldEventKind::contact : WorldEventKind::horizon;
  if (c.index == 1) k = WorldEventKind::boundary;
  return {c.t, c.before, k};
}

WorldEvent World::next_optical_event(int id, double t) {
  rebin(t);
  const auto& pp = p_.prediction;
  neighbours(id, t, optics_.max_range() + p_.footprint.radius_m(), cand_);
  bool emitters = false, moving = speed_bound(id) > 0;
  for (int k : cand_) {
    if (k == id) continue;
    emitters = emitters || bodies_[k].leds.any();
    moving = moving || speed_bound(k) > 0;
  }
  if (!emitters || !moving) return {};
  std::vector<Pose> poses(cand_.size());
  std::vector<Quad> quads(cand_.size());
  std::vector<LedState> leds(cand_.size());
  std::vector<double> speed(cand_.size()), turn(cand_.size());
  for (std::size_t k = 0; k < cand_.size(); ++k) {
    leds[k] = bodies_[cand_[k]].leds;
    speed[k] = speed_bound(cand_[k]);
    turn[k] = turn_rate(cand_[k]);
  }
  const Rates rates{&speed, &turn, pp.horizon_s};
  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    out.resize(kReceivers);
    safe.resize(kReceivers);
    for (std::size_t k = 0; k < cand_.size(); ++k) {
      poses[k] = pose(cand_[k], tau);
      quads[k] = fp_.quad(poses[k]);
    }
    const Pose me = pose(id, tau);
    for (int r = 0; r < kReceivers; ++r)
      out[r] =
          receiver_margin_at(optics_, fp_, r, id, me, cand_, poses, quads, leds, rates, &safe[r]);
  };
  const double t1 = t + pp.horizon_s;
  const Crossing c =
      first_crossing(eval, t, t1, pp.min_step_s, pp.time_tolerance_s, f0_, f1_, fm_, safe_);
  if (!c.found()) return {t1, t1, WorldEventKind::horizon};
  return {c.t, c.before, WorldEventKind::optics};
}

void World::affected_by(int id, double t, std::vector<int>& out) {
  rebin(t);
  const double r = optics_.max_range() + 2 * p_.footprint.radius_m() +
                   p_.footprint.switch_travel_m + p_.prediction.contact_slop_m;
  neighbours(id, t, r, out);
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
  for (int m : moved) bodies_[m].root = lr;
  bodies_[follower].chain.clear();
  auto& ch = bodies_[lr].chain;
  ch.insert(ch.end(), moved.begin(), moved.end());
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
  b.seg = {poses[0], t, 0, 0};
  b.blocked = false;
  for (std::size_t k = 0; k < members.size(); ++k) {
    bodies_[members[k]].root = id;
    bodies_[members[k]].offset = relative(poses[0], poses[k]);
  }
  b.offset = {};
  b.chain = members;
  anchor_chain(id, t);
}

}  // namespace gremlins::world
