// World (world.hpp): the sensors at a given time, evaluated directly (no prediction): the
// bumper switches, the boundary zone, the receivers' margins and visibility.
#include "world/world.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace gremlins::world {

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
//
// With `floor` = 0 instead of -infinity the result is > 0 exactly when the full margin is
// (what visible() needs), and a source whose margin cannot exceed 0 costs no occlusion tests.
double receiver_margin_at(const OpticalArray& optics, const Footprint& fp, int r, int self,
                          const Pose& me, const std::vector<int>& ids,
                          const std::vector<Pose>& poses, const std::vector<Quad>& quads,
                          const std::vector<LedState>& leds,
                          double floor = -std::numeric_limits<double>::infinity()) {
  double best = floor;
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
  if (!p_.shortcuts.shared_polls) {
    // The reference path: each receiver's margin on its own.
    for (int r = 0; r < kReceivers; ++r)
      if (receiver_margin(id, r, t) > 0) bits |= static_cast<std::uint8_t>(1u << r);
    return bits;
  }
  // The same query as receiver_margin()'s, made once. Without an emitter among the ids it
  // returns (the same test as SpatialGrid::query's) every margin is -infinity.
  const Pose me = pose(id, t);
  const double radius = optics_.max_range() + p_.footprint.radius_m() + reach(t, t);
  const double r2 = radius * radius;
  const bool any = std::any_of(emitters_.begin(), emitters_.end(), [&](int e) {
    const Vec2 d = grid_.anchor(e) - me.p;
    return e != id && dot(d, d) <= r2;
  });
  if (!any) return 0;
  std::vector<int> near;
  grid_.query(me.p, radius, near);
  std::vector<Pose> poses;
  std::vector<Quad> quads;
  std::vector<LedState> leds;
  poses.reserve(near.size());
  quads.reserve(near.size());
  leds.reserve(near.size());
  for (int k : near) {
    poses.push_back(k == id ? me : pose(k, t));
    quads.push_back(fp_.quad(poses.back()));
    leds.push_back(bodies_[k].leds);
  }
  for (int r = 0; r < kReceivers; ++r)
    if (receiver_margin_at(optics_, fp_, r, id, me, near, poses, quads, leds, 0.0) > 0)
      bits |= static_cast<std::uint8_t>(1u << r);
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

}  // namespace gremlins::world
