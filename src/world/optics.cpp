#include "world/optics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gremlins::world {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

OpticalElement element(Vec2 p, double axis, double half, double range) {
  const double pi2 = std::numbers::pi / 2;
  return {p, axis, half, range, unit(axis + half - pi2), unit(axis - half + pi2)};
}

OpticalArray::OpticalArray(OpticsParams p) : p_(p) {
  for (int j = 0; j < kLeds; ++j) {
    const double a = (11.25 + 22.5 * j) * kDeg;
    leds_[j] = element(unit(a) * p.ring_radius_m, a, p.led_half_angle_deg * kDeg, p.led_range_m);
  }
  fine_ = element({-p.ring_radius_m, 0}, std::numbers::pi, p.fine_led_half_angle_deg * kDeg,
                  p.fine_led_range_m);
  const double axes[kReceivers] = {0, std::numbers::pi, std::numbers::pi / 2,
                                   -std::numbers::pi / 2};
  for (int r = 0; r < kReceivers; ++r)
    receivers_[r] =
        element(unit(axes[r]) * p.ring_radius_m, axes[r], p.receiver_half_angle_deg * kDeg, 0);
}

Quadrant OpticalArray::quadrant_of(int led) {
  // LEDs 0, 1 (11.25, 33.75 deg) and 14, 15 (-33.75, -11.25) face the front; 2..5 port;
  // 6..9 rear; 10..13 starboard.
  const int k = (led + 2) % kLeds / 4;
  constexpr Quadrant order[4] = {Quadrant::front, Quadrant::port, Quadrant::rear,
                                 Quadrant::starboard};
  return order[k];
}

double OpticalArray::max_range() const {
  return std::max(p_.led_range_m, p_.fine_led_range_m);
}

double OpticalArray::cone_margin(const OpticalElement& e, const Pose& ep, const OpticalElement& r,
                                 const Pose& rp) {
  return cone_margin(e, Frame(ep), r, Frame(rp));
}

double OpticalArray::cone_margin(const OpticalElement& e, const Frame& ef, const OpticalElement& r,
                                 const Frame& rf) {
  const Vec2 d = rf.to_world(r.p) - ef.to_world(e.p);
  double m = e.range - norm(d);
  m = std::min(m, dot(d, ef.rot(e.n1)));
  m = std::min(m, dot(d, ef.rot(e.n2)));
  m = std::min(m, -dot(d, rf.rot(r.n1)));
  m = std::min(m, -dot(d, rf.rot(r.n2)));
  return m;
}

}  // namespace gremlins::world
