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

}  // namespace gremlins::world
