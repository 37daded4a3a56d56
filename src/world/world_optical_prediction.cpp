// World::next_optical_event (world.hpp): the first change of the visibility of a
// receiver a body listens to, by conservative advancement over the receivers' margins
// (crossing.hpp) with the angular bounds of centre_cone.hpp.
#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "world/centre_cone.hpp"
#include "world/crossing.hpp"

namespace gremlins::world {

namespace {

constexpr double kNoRate = std::numeric_limits<double>::quiet_NaN();

// The detection range of the farthest-reaching source that is on [m].
double source_range(const OpticsParams& o, LedState l) {
  return std::max(l.quadrants ? o.led_range_m : 0.0, l.fine ? o.fine_led_range_m : 0.0);
}

// An emitter that can come within range of the listener: its speed bounds, and its pose
// at the evaluated time.
struct Src {
  int id;
  LedState leds;
  bool rigid;  // in the listener's chain: every cone and range term is constant
  double turn, centre, ring;
  double beta_rate;  // -omega: the rate of a bearing against its cone while at rest
  Pose pose{};
};

// A body that can come within reach of a line of sight: its speed bound, and its centre
// and footprint at the evaluated time.
struct Occ {
  int id;
  double speed;
  Vec2 centre{};
  Quad quad{};
};

// A listened receiver at the evaluated time.
struct Receiver {
  const OpticalElement& rec;
  const Pose& me;  // the listener's pose
  Vec2 R;          // the receiver's position
};

// The receiver against one emitter: the emitter, the rate bounds of their terms (within a
// chain, where the cone and range terms are constant, zero or no bearing rate) and the
// emitter's frame.
struct Link {
  const Src& s;
  const Receiver& x;
  double w_e, w_r;  // turn rates of the emitter and the listener [rad/s]
  double v_e;       // R against the emitter's centre [m/s]
  double v_r;       // an LED against the listener's centre
  double v_range;   // an LED against R
  double v_line;    // a line of sight, without the occluder's own speed
  double b_e, b_r;  // the bearings' rates against their cones at rest (centre_cone.hpp)
  Frame ef{};
};

// What one optical prediction keeps fixed: the listener's speed bounds, the cone shapes,
// and the emitters and occluders (whose poses the evaluation sets). margin() is the value
// and safe time of one listened receiver: the maximum over the sources of the minimum of
// their terms.
class OpticalSearch {
 public:
  OpticalSearch(const OpticalArray& optics, const OpticsParams& params, double rad, double ring_me,
                double turn_me, double centre_me, double beta_rate_me)
      : optics_(optics),
        params_(params),
        rad_(rad),
        rho_(params.ring_radius_m),
        ring_me_(ring_me),
        turn_me_(turn_me),
        centre_me_(centre_me),
        beta_rate_me_(beta_rate_me),
        led_cone_(optics.led(0).half_angle, rho_),
        fine_cone_(optics.fine_led().half_angle, rho_),
        rec_cone_(optics.receiver(0).half_angle, rho_) {}

  std::vector<Src> src;
  std::vector<Occ> occ;

  SafeMax margin(int r, const Pose& me, const Frame& mf) const {
    const OpticalElement& rec = optics_.receiver(r);
    const Receiver x{rec, me, mf.to_world(rec.p)};
    SafeMax best;
    for (const Src& s : src) emitter(s, x, best);
    return best;
  }

 private:
  void emitter(const Src& s, const Receiver& x, SafeMax& best) const;
  void ring_leds(const Link& l, double d_r, double psi, SafeMax& best) const;
  void source(const Link& l, const OpticalElement& led, double cone, double cone_safe,
              SafeMax& best) const;

  const OpticalArray& optics_;
  const OpticsParams& params_;
  double rad_, rho_;
  double ring_me_, turn_me_, centre_me_, beta_rate_me_;
  ConeShape led_cone_, fine_cone_, rec_cone_;
};

// The terms of the active sources of emitter s.
void OpticalSearch::emitter(const Src& s, const Receiver& x, SafeMax& best) const {
  const Pose& me = x.me;
  const OpticalElement& rec = x.rec;
  const Vec2 R = x.R;
  const double w_e = s.rigid ? 0 : s.turn, w_r = s.rigid ? 0 : turn_me_;
  const double v_e = s.rigid ? 0 : ring_me_ + s.centre;  // R against the emitter's centre
  const double v_r = s.rigid ? 0 : s.ring + centre_me_;  // an LED against the listener's centre
  const double v_range = s.rigid ? 0 : s.ring + ring_me_;
  const double v_line = s.ring + ring_me_;
  const double b_e = s.rigid ? kNoRate : s.beta_rate, b_r = s.rigid ? kNoRate : beta_rate_me_;
  // The receiver's cone against the emitter's centre, widened by the ring: if even
  // that misses, no LED of this emitter is in the cone (and each LED's own safe time
  // is at least the one computed here, centre_cone.hpp; the directional bound is not
  // used for it).
  const Vec2 dc = s.pose.p - me.p;
  const double dcc = norm(dc);
  if (dcc > 3 * rho_) {
    const double bc = wrap_angle(std::atan2(dc.y, dc.x) - me.theta - rec.axis);
    const double pad = std::asin(rho_ / dcc);
    const double u = rec.half_angle - std::abs(bc) + pad;
    // Pruned only well outside, so that near the edge the search follows the LEDs'
    // own margins rather than this bound's.
    if (u < -pad) {
      best.add(u, centre_cone_safe_time({u, dcc - rho_, true}, rec_cone_, w_r, v_r));
      return;
    }
  }
  const Vec2 dr = R - s.pose.p;
  const double d_r = norm(dr);
  const double over = source_range(params_, s.leds) - (d_r - rho_);
  if (over < 0) {
    best.add(over, safe_time(over, v_range));
    return;
  }
  const Link l{s, x, w_e, w_r, v_e, v_r, v_range, v_line, b_e, b_r, Frame(s.pose)};
  if (!(d_r > rho_)) {  // overlapping bodies only: no rate bound, minimum steps
    auto direct = [&](const OpticalElement& led, const ConeShape& cone) {
      source(l, led, centre_cone(s.pose, led.axis, cone, R).margin, 0, best);
    };
    for (int j = 0; j < kLeds; ++j)
      if (s.leds.quadrants & LedState::bit(OpticalArray::quadrant_of(j)))
        direct(optics_.led(j), led_cone_);
    if (s.leds.fine) direct(optics_.fine_led(), fine_cone_);
    return;
  }
  const double psi = wrap_angle(std::atan2(dr.y, dr.x) - s.pose.theta);
  if (s.leds.quadrants) ring_leds(l, d_r, psi, best);
  if (s.leds.fine) {
    const OpticalElement& led = optics_.fine_led();
    const double b = wrap_near(psi - led.axis);
    const double m = centre_half_angle(d_r, fine_cone_) - std::abs(b);
    source(l, led, m, centre_cone_safe_time({m, d_r, true, b}, fine_cone_, w_e, v_e, b_e), best);
  }
}

// The ring LEDs of an emitter at distance d_r > rho from R, which lies at bearing psi in the
// emitter's frame.
void OpticalSearch::ring_leds(const Link& l, double d_r, double psi, SafeMax& best) const {
  // Every ring LED sees R at the same distance and bearing from the emitter's
  // centre: the LEDs with a positive term (at most two) are evaluated in full; the
  // others enter together as their largest margin with the smallest of their safe
  // times (an LED turning towards R may be farther than one turning away).
  const double star = centre_half_angle(d_r, led_cone_);
  double neg_m = -std::numeric_limits<double>::infinity();
  double neg_safe = std::numeric_limits<double>::infinity();
  int neg_led = -1;
  for (int j = 0; j < kLeds; ++j) {
    if (!(l.s.leds.quadrants & LedState::bit(OpticalArray::quadrant_of(j)))) continue;
    const OpticalElement& led = optics_.led(j);
    const double b = wrap_near(psi - led.axis);
    const double m = star - std::abs(b);
    const double st = centre_cone_safe_time({m, d_r, true, b}, led_cone_, l.w_e, l.v_e, l.b_e);
    if (m > 0) {
      source(l, led, m, st, best);
    } else {
      neg_safe = std::min(neg_safe, st);
      if (m > neg_m) {
        neg_m = m;
        neg_led = j;
      }
    }
  }
  if (neg_led >= 0) source(l, optics_.led(neg_led), neg_m, neg_safe, best);
}

// One source: its emission-cone term is given, the rest is evaluated as needed.
void OpticalSearch::source(const Link& l, const OpticalElement& led, double cone, double cone_safe,
                           SafeMax& best) const {
  const Vec2 R = l.x.R;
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
  const Vec2 E = l.ef.to_world(led.p);
  const double mr = led.range - norm(R - E);
  pair.add(mr, safe_time(mr, l.v_range));
  if (done()) return;
  const CentreCone cr = centre_cone(l.x.me, l.x.rec.axis, rec_cone_, E);
  pair.add(cr.margin, centre_cone_safe_time(cr, rec_cone_, l.w_r, l.v_r, l.b_r));
  if (done()) return;
  for (const Occ& o : occ) {
    if (o.id == l.s.id) continue;
    const double rate = l.v_line + o.speed;
    const double lb = point_segment_distance(o.centre, E, R) - rad_;
    if (lb > 0 && safe_time(lb, rate) >= pair.pos) continue;
    const double c = signed_distance(E, R, o.quad);
    pair.add(c, safe_time(c, rate));
    if (done()) return;
  }
  best.add(pair.value, pair.safe());
}

}  // namespace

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
  emit_.clear();
  occ_.clear();
  for (int k : cand_) {
    if (k == id || !bodies_[k].leds.any()) continue;
    const double gap =
        norm(pose(k, t).p - me0.p) - 2 * rho - source_range(p_.optics, bodies_[k].leds);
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

  OpticalSearch search(optics_, p_.optics, rad, ring_me, turn_rate(id), centre_speed(id),
                       -bodies_[bodies_[id].root].seg.omega);
  search.src.reserve(emit_.size());
  for (int k : emit_)
    search.src.push_back({k, bodies_[k].leds, bodies_[k].root == bodies_[id].root, turn_rate(k),
                          centre_speed(k), ring_speed(k), -bodies_[bodies_[k].root].seg.omega});
  search.occ.reserve(occ_.size());
  for (int k : occ_) search.occ.push_back({k, speed_bound(k)});

  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    ++stats_.optical_evaluations;
    out.clear();
    safe.clear();
    const Pose me = pose(id, tau);
    const Frame mf(me);
    for (Src& s : search.src) s.pose = pose(s.id, tau);
    for (Occ& o : search.occ) {
      const Pose q = pose(o.id, tau);
      o.centre = q.p;
      o.quad = fp_.quad(q);
    }
    for (int r = 0; r < kReceivers; ++r) {
      if (!(listen & (1u << r))) continue;
      const SafeMax best = search.margin(r, me, mf);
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

}  // namespace gremlins::world
