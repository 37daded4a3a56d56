#include "world/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <limits>

#include "world/centre_cone.hpp"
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
  const Pose rp = bodies_[b.root].seg.pose_at(t);
  return b.root == id ? rp : compose(rp, b.offset);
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
  return bodies_[b.root].seg.speed_bound(norm(b.offset.p) + p_.footprint.radius_m());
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

// Max over the active sources of the emitters of min(cone margin, occlusion clearances)
// [m]: the brute-force value behind visible() (predictions use the angular margins of
// centre_cone.hpp, which have the same sign).
double receiver_margin_at(const OpticalArray& optics, const Footprint& fp, int r, int self,
                          const Pose& me, const std::vector<int>& ids,
                          const std::vector<Pose>& poses, const std::vector<Quad>& quads,
                          const std::vector<LedState>& leds) {
  double best = -std::numeric_limits<double>::infinity();
  const OpticalElement& rec = optics.receiver(r);
  const Frame mf(me);
  const Vec2 R = mf.to_world(rec.p);
  const double rad = fp.params().radius_m();
  auto source = [&](std::size_t e, const Frame& ef, const OpticalElement& led) {
    double m = OpticalArray::cone_margin(led, ef, rec, mf);
    if (m <= best) return;
    const Vec2 E = ef.to_world(led.p);
    for (std::size_t o = 0; o < ids.size() && m > best; ++o) {
      if (o == e || ids[o] == self) continue;
      if (point_segment_distance(poses[o].p, E, R) - rad >= m) continue;
      m = std::min(m, signed_distance(E, R, quads[o]));
    }
    best = std::max(best, m);
  };
  for (std::size_t e = 0; e < ids.size(); ++e) {
    if (ids[e] == self || !leds[e].any()) continue;
    const Frame ef(poses[e]);
    for (int j = 0; j < kLeds; ++j)
      if (leds[e].quadrants & LedState::bit(OpticalArray::quadrant_of(j)))
        source(e, ef, optics.led(j));
    if (leds[e].fine) source(e, ef, optics.fine_led());
  }
  return best;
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
  ++stats_.motion_predictions;
  const int r = bodies_[id].root;
  const std::vector<int>& ch = bodies_[r].chain;
  const auto& pp = p_.prediction;
  const double travel = p_.footprint.switch_travel_m;
  neighbours(r, t, 2 * p_.footprint.radius_m() + travel + pp.contact_slop_m, cand_);
  std::erase_if(cand_, [&](int k) { return bodies_[k].root == r; });
  // Nothing can change while the world is at rest; otherwise a body beyond the
  // candidates may arrive after the horizon, so the result is at least a horizon event.
  if (moving_roots_ == 0) return {};
  // Candidates that cannot come within reach of a member within the horizon, given both
  // speed bounds, cannot change a term before t + horizon: leave them out (they still make
  // the result a horizon event rather than none).
  {
    const double gap = 2 * p_.footprint.radius_m() + travel + pp.contact_slop_m;
    std::erase_if(cand_, [&](int k) {
      const Vec2 pk = pose(k, t).p;
      const double sk = speed_bound(k);
      for (int m : ch)
        if (norm(pose(m, t).p - pk) - gap <= (speed_bound(m) + sk) * pp.horizon_s) return false;
      return true;
    });
    bool near_moving = false;
    for (int m : ch) near_moving = near_moving || speed_bound(m) > 0;
    for (int k : cand_) near_moving = near_moving || speed_bound(k) > 0;
    if (!near_moving) return {t + pp.horizon_s, t + pp.horizon_s, WorldEventKind::horizon};
  }
  // Switch points see the chain mates as well as the candidates.
  std::vector<int> all(ch.begin(), ch.end());
  all.insert(all.end(), cand_.begin(), cand_.end());
  std::vector<Pose> poses(all.size());
  std::vector<Quad> quads(all.size());
  std::vector<double> speed(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) speed[k] = speed_bound(all[k]);
  // Bodies at rest keep their pose and corners over the whole search: computed once.
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (speed[k] > 0) continue;
    poses[k] = pose(all[k], t);
    quads[k] = fp_.quad(poses[k]);
  }
  const std::size_t nc = ch.size();
  const double t1 = t + pp.horizon_s;
  const double rad = p_.footprint.radius_m();
  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    ++stats_.motion_evaluations;
    out.assign(2 + 3 * nc, 0);
    safe.assign(2 + 3 * nc, 0);
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (speed[k] == 0) continue;
      poses[k] = pose(all[k], tau);
      quads[k] = fp_.quad(poses[k]);
    }
    // A term whose lower bound from the centres (the corners lie within `rad`) cannot reach
    // 0 before t1 enters as that bound: same sign, no step limit within the horizon.
    const double left = t1 - tau;
    auto far = [&](double lb, double rate) { return lb > 0 && lb >= rate * left; };
    SafeMin contact, wall;
    for (std::size_t m = 0; m < nc; ++m) {
      const double wd = arena_.wall_distance(quads[m]);
      contact.add(wd - pp.contact_slop_m, safe_time(wd - pp.contact_slop_m, speed[m]));
      wall.add(wd - p_.arena.boundary_margin_m,
               safe_time(wd - p_.arena.boundary_margin_m, speed[m]));
      for (std::size_t k = nc; k < all.size(); ++k) {
        const double rate = speed[m] + speed[k];
        const double lb = norm(poses[m].p - poses[k].p) - 2 * rad - pp.contact_slop_m;
        if (far(lb, rate)) {
          contact.add(lb, safe_time(lb, rate));
          continue;
        }
        const double d = signed_distance(quads[m], quads[k]) - pp.contact_slop_m;
        contact.add(d, safe_time(d, rate));
      }
      const Frame mf(poses[m]);
      const Vec2 sw[2] = {mf.to_world(fp_.front_left_switch()),
                          mf.to_world(fp_.front_right_switch())};
      for (int s = 0; s < 2; ++s) {
        SafeMin sm;
        const double dw = arena_.wall_distance(sw[s]) - travel;
        sm.add(dw, safe_time(dw, speed[m]));
        for (std::size_t k = 0; k < all.size(); ++k) {
          if (k == m) continue;
          // Chain mates move rigidly with this member: their distance is constant.
          const double rate = k < nc ? 0.0 : speed[m] + speed[k];
          const double lb = norm(sw[s] - poses[k].p) - rad - travel;
          if (k >= nc && far(lb, rate)) {
            sm.add(lb, safe_time(lb, rate));
            continue;
          }
          const double d = signed_distance(sw[s], quads[k]) - travel;
          sm.add(d, safe_time(d, rate));
        }
        out[2 + 3 * m + s] = sm.value;
        safe[2 + 3 * m + s] = sm.safe();
      }
      const double st = arena_.riser_distance(mf.to_world(fp_.stair_switch())) - travel;
      out[2 + 3 * m + 2] = st;
      safe[2 + 3 * m + 2] = safe_time(st, speed[m]);
    }
    out[0] = contact.value;
    safe[0] = contact.safe();
    out[1] = wall.value;
    safe[1] = wall.safe();
  };
  // Already in contact and driving deeper into it (both stopped at the same crossing found
  // by two predictions a hair apart): that is a contact now, not a state to leave.
  bool self_moving = false;
  for (int m : ch) self_moving = self_moving || speed_bound(m) > 0;
  if (self_moving) {
    eval(t, f0_, safe_);
    if (f0_[0] <= 0) {
      eval(t + pp.min_step_s, f1_, safe_);
      if (f1_[0] < f0_[0]) return {t, t, WorldEventKind::contact};
    }
  }
  const Crossing c =
      first_crossing(eval, t, t1, pp.min_step_s, pp.time_tolerance_s, f0_, f1_, fm_, safe_, flo_);
  if (!c.found()) return {t1, t1, WorldEventKind::horizon};
  WorldEventKind k = WorldEventKind::switches;
  if (c.index == 0) k = f0_[0] > 0 ? WorldEventKind::contact : WorldEventKind::horizon;
  if (c.index == 1) k = WorldEventKind::boundary;
  return {c.t, c.before, k};
}

WorldEvent World::next_optical_event(int id, double t) {
  rebin(t);
  ++stats_.optical_predictions;
  const auto& pp = p_.prediction;
  const std::uint8_t listen = bodies_[id].listen;
  if (listen == 0 || emitters_.empty()) return {};
  const double horizon = pp.horizon_s;
  const double rad = p_.footprint.radius_m();
  const double rho = p_.optics.ring_radius_m;
  neighbours(id, t, optics_.max_range() + rad, cand_);
  // Nothing can change while the world is at rest; otherwise an emitter or occluder
  // beyond the candidates may arrive after the horizon, so the result is at least a
  // horizon event.
  if (moving_roots_ == 0) return {};
  const WorldEvent horizon_event{t + horizon, t + horizon, WorldEventKind::horizon};
  // Emitters that can come within range of a listened receiver before the horizon, and the
  // bodies that can come within reach of a line between them and id (every point of a line
  // E-R lies within rho of the segment between the two centres).
  const Pose me0 = pose(id, t);
  const double ring_me = ring_speed(id);
  auto source_range = [&](LedState l) {
    return std::max(l.quadrants ? p_.optics.led_range_m : 0.0,
                    l.fine ? p_.optics.fine_led_range_m : 0.0);
  };
  emit_.clear();
  occ_.clear();
  for (int k : cand_) {
    if (k == id || !bodies_[k].leds.any()) continue;
    const double gap = norm(pose(k, t).p - me0.p) - 2 * rho - source_range(bodies_[k].leds);
    if (gap <= (ring_speed(k) + ring_me) * horizon) emit_.push_back(k);
  }
  if (emit_.empty()) return horizon_event;
  for (int k : cand_) {
    if (k == id) continue;
    const Vec2 pk = pose(k, t).p;
    const double sk = speed_bound(k);
    for (int e : emit_) {
      if (e == k) continue;
      const double gap = point_segment_distance(pk, pose(e, t).p, me0.p) - rho - rad;
      if (gap <= (sk + ring_speed(e) + ring_me) * horizon) {
        occ_.push_back(k);
        break;
      }
    }
  }
  bool near_moving = speed_bound(id) > 0;
  for (int k : emit_) near_moving = near_moving || speed_bound(k) > 0;
  for (int k : occ_) near_moving = near_moving || speed_bound(k) > 0;
  if (!near_moving) return horizon_event;

  struct Src {
    int id;
    LedState leds;
    bool rigid;  // in id's chain: every cone and range term is constant
    double turn, centre, ring;
    double beta_rate;  // -omega: the rate of a bearing against its cone while at rest
    Pose pose{};
  };
  struct Occ {
    int id;
    double speed;
    Vec2 centre{};
    Quad quad{};
  };
  std::vector<Src> src;
  src.reserve(emit_.size());
  for (int k : emit_)
    src.push_back({k, bodies_[k].leds, bodies_[k].root == bodies_[id].root, turn_rate(k),
                   centre_speed(k), ring_speed(k), -bodies_[bodies_[k].root].seg.omega});
  std::vector<Occ> occ;
  occ.reserve(occ_.size());
  for (int k : occ_) occ.push_back({k, speed_bound(k)});
  const double turn_me = turn_rate(id), centre_me = centre_speed(id);
  const double beta_rate_me = -bodies_[bodies_[id].root].seg.omega;
  constexpr double kNoRate = std::numeric_limits<double>::quiet_NaN();
  const ConeShape led_cone(optics_.led(0).half_angle, rho);
  const ConeShape fine_cone(optics_.fine_led().half_angle, rho);
  const ConeShape rec_cone(optics_.receiver(0).half_angle, rho);

  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    ++stats_.optical_evaluations;
    out.clear();
    safe.clear();
    const Pose me = pose(id, tau);
    const Frame mf(me);
    for (Src& s : src) s.pose = pose(s.id, tau);
    for (Occ& o : occ) {
      const Pose q = pose(o.id, tau);
      o.centre = q.p;
      o.quad = fp_.quad(q);
    }
    for (int r = 0; r < kReceivers; ++r) {
      if (!(listen & (1u << r))) continue;
      const OpticalElement& rec = optics_.receiver(r);
      const Vec2 R = mf.to_world(rec.p);
      SafeMax best;
      for (const Src& s : src) {
        const double w_e = s.rigid ? 0 : s.turn, w_r = s.rigid ? 0 : turn_me;
        const double v_e = s.rigid ? 0 : ring_me + s.centre;  // R against the emitter's centre
        const double v_r = s.rigid ? 0 : s.ring + centre_me;  // an LED against id's centre
        const double v_range = s.rigid ? 0 : s.ring + ring_me;
        const double v_line = s.ring + ring_me;
        const double b_e = s.rigid ? kNoRate : s.beta_rate, b_r = s.rigid ? kNoRate : beta_rate_me;
        // The receiver's cone against the emitter's centre, widened by the ring: if even
        // that misses, no LED of this emitter is in the cone (and each LED's own safe time
        // is at least the one computed here, centre_cone.hpp; the directional bound is not
        // used for it).
        const Vec2 dc = s.pose.p - me.p;
        const double dcc = norm(dc);
        if (dcc > 3 * rho) {
          const double bc = wrap_angle(std::atan2(dc.y, dc.x) - me.theta - rec.axis);
          const double pad = std::asin(rho / dcc);
          const double u = rec.half_angle - std::abs(bc) + pad;
          // Pruned only well outside, so that near the edge the search follows the LEDs'
          // own margins rather than this bound's.
          if (u < -pad) {
            best.add(u, centre_cone_safe_time({u, dcc - rho, true}, rec_cone, w_r, v_r));
            continue;
          }
        }
        const Vec2 dr = R - s.pose.p;
        const double d_r = norm(dr);
        const double over = source_range(s.leds) - (d_r - rho);
        if (over < 0) {
          best.add(over, safe_time(over, v_range));
          continue;
        }
        const Frame ef(s.pose);
        // One source: its emission-cone term is given, the rest is evaluated as needed.
        auto source = [&](const OpticalElement& led, double cone, double cone_safe) {
          SafeMin pair;
          pair.add(cone, cone_safe);
          auto done = [&] {
            if (pair.value <= best.value) {
              best.add_dominated(pair.safe());
              return true;
            }
            if (pair.value <= 0) {
              best.add(pair.value, pair.safe());
              return true;
            }
            return false;
          };
          if (done()) return;
          const Vec2 E = ef.to_world(led.p);
          const double mr = led.range - norm(R - E);
          pair.add(mr, safe_time(mr, v_range));
          if (done()) return;
          const CentreCone cr = centre_cone(me, rec.axis, rec_cone, E);
          pair.add(cr.margin, centre_cone_safe_time(cr, rec_cone, w_r, v_r, b_r));
          if (done()) return;
          for (const Occ& o : occ) {
            if (o.id == s.id) continue;
            const double rate = v_line + o.speed;
            const double lb = point_segment_distance(o.centre, E, R) - rad;
            if (lb > 0 && safe_time(lb, rate) >= pair.pos) continue;
            const double c = signed_distance(E, R, o.quad);
            pair.add(c, safe_time(c, rate));
            if (done()) return;
          }
          best.add(pair.value, pair.safe());
        };
        if (!(d_r > rho)) {  // overlapping bodies only: no rate bound, minimum steps
          auto direct = [&](const OpticalElement& led, const ConeShape& cone) {
            source(led, centre_cone(s.pose, led.axis, cone, R).margin, 0);
          };
          for (int j = 0; j < kLeds; ++j)
            if (s.leds.quadrants & LedState::bit(OpticalArray::quadrant_of(j)))
              direct(optics_.led(j), led_cone);
          if (s.leds.fine) direct(optics_.fine_led(), fine_cone);
          continue;
        }
        const double psi = wrap_angle(std::atan2(dr.y, dr.x) - s.pose.theta);
        if (s.leds.quadrants) {
          // Every ring LED sees R at the same distance and bearing from the emitter's
          // centre: the LEDs with a positive term (at most two) are evaluated in full; the
          // others enter together as their largest margin with the smallest of their safe
          // times (an LED turning towards R may be farther than one turning away).
          const double star = centre_half_angle(d_r, led_cone);
          double neg_m = -std::numeric_limits<double>::infinity();
          double neg_safe = std::numeric_limits<double>::infinity();
          int neg_led = -1;
          for (int j = 0; j < kLeds; ++j) {
            if (!(s.leds.quadrants & LedState::bit(OpticalArray::quadrant_of(j)))) continue;
            const OpticalElement& led = optics_.led(j);
            const double b = wrap_near(psi - led.axis);
            const double m = star - std::abs(b);
            const double st = centre_cone_safe_time({m, d_r, true, b}, led_cone, w_e, v_e, b_e);
            if (m > 0) {
              source(led, m, st);
            } else {
              neg_safe = std::min(neg_safe, st);
              if (m > neg_m) {
                neg_m = m;
                neg_led = j;
              }
            }
          }
          if (neg_led >= 0) source(optics_.led(neg_led), neg_m, neg_safe);
        }
        if (s.leds.fine) {
          const OpticalElement& led = optics_.fine_led();
          const double b = wrap_near(psi - led.axis);
          const double m = centre_half_angle(d_r, fine_cone) - std::abs(b);
          source(led, m, centre_cone_safe_time({m, d_r, true, b}, fine_cone, w_e, v_e, b_e));
        }
      }
      out.push_back(best.value);
      safe.push_back(best.safe());
    }
  };
  const double t1 = t + horizon;
  const Crossing c =
      first_crossing(eval, t, t1, pp.min_step_s, pp.time_tolerance_s, f0_, f1_, fm_, safe_, flo_);
  if (!c.found()) return {t1, t1, WorldEventKind::horizon};
  return {c.t, c.before, WorldEventKind::optics};
}

void World::affected_by(int id, double t, std::vector<int>& out) {
  affected_by(id, t, out, aff2_);
  std::vector<int> merged;
  merged.reserve(out.size() + aff2_.size());
  std::set_union(out.begin(), out.end(), aff2_.begin(), aff2_.end(), std::back_inserter(merged));
  out.swap(merged);
}

void World::affected_by(int id, double t, std::vector<int>& motion, std::vector<int>& optics) {
  rebin(t);
  if (wake_all_) {
    // The world was at rest or dark: every prediction may have been "none".
    wake_all_ = false;
    motion.resize(bodies_.size());
    for (int k = 0; k < size(); ++k) motion[k] = k;
    optics = motion;
    for (Body& b : bodies_) {
      b.lit_since_affected = false;
      b.prev_v = b.prev_w = 0;
    }
    return;
  }
  const double rad = p_.footprint.radius_m();
  const double rho = p_.optics.ring_radius_m;
  const double horizon = p_.prediction.horizon_s;
  const int r = bodies_[id].root;
  const std::vector<int>& ch = bodies_[r].chain;
  // Speed bounds of id's chain over its replaced and its new segments: a pending
  // prediction may hold an event of the old motion, a fresh one one of the new.
  double ov = std::abs(bodies_[r].seg.v), ow = std::abs(bodies_[r].seg.omega);
  bool lit = false;
  for (int m : ch) {
    Body& b = bodies_[m];
    ov = std::max(ov, b.prev_v);
    ow = std::max(ow, b.prev_w);
    b.prev_v = b.prev_w = 0;
    lit = lit || b.lit_since_affected || b.leds.any();
    b.lit_since_affected = false;
  }
  auto bound = [&](int m, double radius) { return ov + ow * (norm(bodies_[m].offset.p) + radius); };
  // Anchors drift from the poses between rebins; widen by that drift on both sides so the
  // grid's answer holds every body the exact tests below can keep.
  const double drift = 2 * vcap_ * (t - std::min(last_rebin_, t));
  const double gap = 2 * rad + p_.footprint.switch_travel_m + p_.prediction.contact_slop_m;
  neighbours(id, t, gap + drift, near_);
  motion.clear();
  for (int k : near_) {
    bool keep = bodies_[k].root == r;
    const Vec2 pk = pose(k, t).p;
    const double sk = speed_bound(k);
    for (std::size_t i = 0; i < ch.size() && !keep; ++i)
      keep = norm(pose(ch[i], t).p - pk) - gap <= (bound(ch[i], rad) + sk) * horizon;
    if (keep) motion.push_back(k);
  }
  optics.clear();
  if (emitters_.empty() && !lit) {
    optics = ch;
    std::sort(optics.begin(), optics.end());
    return;
  }
  const double range = optics_.max_range();
  neighbours(id, t, range + 2 * rad + drift, near_);
  const bool few = emitters_.size() <= 32;
  for (int k : near_) {
    if (bodies_[k].root == r) {
      optics.push_back(k);
      continue;
    }
    if (bodies_[k].listen == 0) continue;
    const Vec2 pk = pose(k, t).p;
    const double rk = ring_speed(k);
    bool needed = !few;
    for (std::size_t i = 0; i < ch.size() && !needed; ++i) {
      const int m = ch[i];
      const Vec2 pm = pose(m, t).p;
      // m as an emitter that can come within range of k,
      if (lit && norm(pm - pk) - 2 * rho - range <= (bound(m, rho) + rk) * horizon) needed = true;
      // or m as an occluder that can reach a line between k and an emitter in its reach.
      for (int e : emitters_) {
        if (needed) break;
        if (e == k || bodies_[e].root == r) continue;
        const Vec2 pe = pose(e, t).p;
        const double re = ring_speed(e);
        if (norm(pe - pk) - 2 * rho - range > (re + rk) * horizon) continue;
        needed =
            point_segment_distance(pm, pe, pk) - rho - rad <= (bound(m, rad) + re + rk) * horizon;
      }
    }
    if (needed) optics.push_back(k);
  }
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
  anchor_chain(id, t);
}

}  // namespace gremlins::world
