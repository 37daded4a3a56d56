// World::next_motion_event (world.hpp): the first contact, switch or boundary change of a
// chain, by conservative advancement over its margins (crossing.hpp).
#include "world/world.hpp"

#include <algorithm>
#include <vector>

#include "world/crossing.hpp"

namespace gremlins::world {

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
    // The chain's positions and speed bounds, once for every candidate.
    chain_p_.resize(ch.size());
    chain_b_.resize(ch.size());
    for (std::size_t i = 0; i < ch.size(); ++i) {
      chain_p_[i] = pose(ch[i], t).p;
      chain_b_[i] = speed_bound(ch[i]);
    }
    std::erase_if(cand_, [&](int k) {
      const Vec2 pk = pose(k, t).p;
      const double sk = speed_bound(k);
      for (std::size_t i = 0; i < ch.size(); ++i)
        if (norm(chain_p_[i] - pk) - gap <= (chain_b_[i] + sk) * pp.horizon_s) return false;
      return true;
    });
    bool near_moving = false;
    for (const double b : chain_b_) near_moving = near_moving || b > 0;
    for (int k : cand_) near_moving = near_moving || speed_bound(k) > 0;
    if (!near_moving) return {t + pp.horizon_s, t + pp.horizon_s, WorldEventKind::horizon};
  }
  // Switch points see the chain mates as well as the candidates.
  // (Scratch members, so that a prediction allocates nothing once they have grown.)
  std::vector<int>& all = all_;
  all.assign(ch.begin(), ch.end());
  all.insert(all.end(), cand_.begin(), cand_.end());
  std::vector<Pose>& poses = poses_;
  std::vector<Quad>& quads = quads_;
  std::vector<double>& speed = speed_;
  poses.assign(all.size(), Pose{});
  quads.assign(all.size(), Quad{});
  speed.assign(all.size(), 0.0);
  for (std::size_t k = 0; k < all.size(); ++k) speed[k] = speed_bound(all[k]);
  // Bodies at rest keep their pose and corners over the whole search: computed once.
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (speed[k] > 0) continue;
    poses[k] = pose(all[k], t);
    quads[k] = fp_.quad(poses[k]);
  }
  const std::size_t nc = ch.size();
  std::vector<Frame>& frames = frames_;
  frames.assign(nc, Frame{});
  const double t1 = t + pp.horizon_s;
  const double rad = p_.footprint.radius_m();
  auto eval = [&](double tau, std::vector<double>& out, std::vector<double>& safe) {
    ++stats_.motion_evaluations;
    out.assign(2 + 3 * nc, 0);
    safe.assign(2 + 3 * nc, 0);
    // The chain's frames serve its corners and its switch points alike.
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (k < nc) {
        if (speed[k] != 0) poses[k] = pose(all[k], tau);
        frames[k] = Frame(poses[k]);
        quads[k] = fp_.quad(frames[k]);
        continue;
      }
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
      const Frame& mf = frames[m];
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

}  // namespace gremlins::world
