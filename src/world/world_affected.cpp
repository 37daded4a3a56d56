// World::affected_by (world.hpp): the bodies whose motion or optical predictions are stale
// after a change of a body's segment, LEDs or coupling.
#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace gremlins::world {

void World::affected_by(int id, double t, std::vector<int>& out) {
  affected_by(id, t, out, aff2_);
  merged_.clear();
  std::set_union(out.begin(), out.end(), aff2_.begin(), aff2_.end(), std::back_inserter(merged_));
  out.swap(merged_);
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
  // The chain's positions and bounds, once for every candidate.
  const std::size_t nc = ch.size();
  chain_p_.resize(nc);
  chain_b_.resize(2 * nc);
  for (std::size_t i = 0; i < nc; ++i) {
    chain_p_[i] = pose(ch[i], t).p;
    chain_b_[2 * i] = bound(ch[i], rad);
    chain_b_[2 * i + 1] = bound(ch[i], rho);
  }
  motion.clear();
  for (int k : near_) {
    bool keep = bodies_[k].root == r;
    if (!keep) {
      const Vec2 pk = pose(k, t).p;
      const double sk = speed_bound(k);
      for (std::size_t i = 0; i < nc && !keep; ++i)
        keep = norm(chain_p_[i] - pk) - gap <= (chain_b_[2 * i] + sk) * horizon;
    }
    if (keep) motion.push_back(k);
  }
  optics.clear();
  if (emitters_.empty() && !lit) {
    optics = ch;
    std::sort(optics.begin(), optics.end());
    return;
  }
  const double range = optics_.max_range();
  const double radius = range + 2 * rad + drift;
  const bool few = emitters_.size() <= 32;
  // The emitters outside the chain with their positions and ring speeds, once.
  aff_emit_.clear();
  emit_p_.clear();
  emit_s_.clear();
  if (few) {
    for (int e : emitters_) {
      if (bodies_[e].root == r) continue;
      aff_emit_.push_back(e);
      emit_p_.push_back(pose(e, t).p);
      emit_s_.push_back(ring_speed(e));
    }
  }
  if (few && !lit && p_.shortcuts.dark_affected && dark_and_far(nc, range, rad, rho, horizon)) {
    // No body outside the chain can pass the tests below: the list is the chain members
    // the neighbour query would return, without the query.
    const double rq = radius + reach(t, t + horizon);
    for (int k : ch) {
      bool found = false;
      for (std::size_t i = 0; i < nc && !found; ++i) found = grid_.returns(k, chain_p_[i], rq);
      if (found) optics.push_back(k);
    }
    std::sort(optics.begin(), optics.end());
    return;
  }
  neighbours(id, t, radius, near_);
  for (int k : near_) {
    if (bodies_[k].root == r) {
      optics.push_back(k);
      continue;
    }
    if (bodies_[k].listen == 0) continue;
    bool needed = !few;
    if (needed) {
      optics.push_back(k);
      continue;
    }
    const Vec2 pk = pose(k, t).p;
    const double rk = ring_speed(k);
    for (std::size_t i = 0; i < nc && !needed; ++i) {
      const Vec2 pm = chain_p_[i];
      // ch[i] as an emitter that can come within range of k,
      if (lit && norm(pm - pk) - 2 * rho - range <= (chain_b_[2 * i + 1] + rk) * horizon)
        needed = true;
      // or as an occluder that can reach a line between k and an emitter in its reach.
      for (std::size_t j = 0; j < aff_emit_.size() && !needed; ++j) {
        if (aff_emit_[j] == k) continue;
        const Vec2 pe = emit_p_[j];
        const double re = emit_s_[j];
        if (norm(pe - pk) - 2 * rho - range > (re + rk) * horizon) continue;
        needed =
            point_segment_distance(pm, pe, pk) - rho - rad <= (chain_b_[2 * i] + re + rk) * horizon;
      }
    }
    if (needed) optics.push_back(k);
  }
}

// Whether id's chain (unlit) is too far from every emitter outside it (aff_emit_) for any
// listener k to need a new optical prediction. The occlusion test below needs, for some
// member m and emitter e, |e - k| <= range + 2 rho + (s_e + s_k) h and the distance of m
// to the segment e-k at most rho + rad + (b_m + s_e + s_k) h; that distance is at least
// |m - e| - |e - k|, and every ring speed s_k is at most vcap_ (the bound of every body's
// footprint, whose radius is at least the ring's), so it needs
// |m - e| <= range + 3 rho + rad + (b_m + 2 s_e + 2 vcap_) h. The test keeps a margin of
// 1e-9 m for the rounding of both sides.
bool World::dark_and_far(std::size_t nc, double range, double rad, double rho,
                         double horizon) const {
  if (rho > rad) return false;
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < aff_emit_.size(); ++j) {
      const double reach_m =
          range + 3 * rho + rad + (chain_b_[2 * i] + 2 * emit_s_[j] + 2 * vcap_) * horizon + 1e-9;
      if (norm(chain_p_[i] - emit_p_[j]) <= reach_m) return false;
    }
  return true;
}

}  // namespace gremlins::world
