#pragma once
// Cone membership of an optical element measured from its body's centre, in angle
// (thesis 6.3.3; used by World's optical predictions, docs/world.md "Next-event
// prediction").
//
// Every element of the array is radial: it sits at ring radius rho on its own axis
// (p = rho u(axis) in the body frame; LEDs, the fine LED and the receivers alike). For a
// point P at distance D > rho from the body centre C, with bearing beta = angle(P - C) -
// theta - axis relative to the element's axis, the bearing of P seen from the element is a
// strictly increasing function of beta (the element lies inside the circle of radius D), so
//
//   P inside the element's cone of half-angle h  <=>  |wrap(beta)| < beta*(D),
//   beta*(D) = h - asin(rho sin h / D)           (law of sines; beta* -> h as D -> inf),
//
// and the margin m = beta*(D) - |wrap(beta)| [rad] has exactly the sign of the linear
// cone-edge margins of optics.hpp. Its rate is bounded by
//
//   |dm/dt| <= |omega| + V / D + V rho sin h / (D sqrt(D^2 - rho^2 sin^2 h)),
//
// with omega the body's turn rate and V a bound on |v_P - v_C| (so |dD/dt| <= V and
// |d angle(P - C)/dt| <= V / D). Over a step in which D stays above D_lo = (D + rho) / 2
// (at most (D - D_lo) / V long) the bound at D_lo holds, which gives the safe time below.
// When the body turns in place and P is at rest (V = 0), D is constant and beta linear in
// time: the safe time |m| / |omega| is then the exact time of the cone-edge crossing (the
// closed form of a turn in place), not a bound.

#include <limits>
#include <numbers>

#include "world/geometry.hpp"

namespace gremlins::world {

// An element's cone as this header needs it: half-angle h [rad], ring radius rho [m] and
// rho sin h, evaluated once.
struct ConeShape {
  double half_angle = 0;
  double ring_radius = 0;
  double q = 0;  // ring_radius sin(half_angle)
  ConeShape() = default;
  ConeShape(double half, double ring);
};

// beta*(D) above [rad], for D > rho sin h.
double centre_half_angle(double dist, const ConeShape& cone);

struct CentreCone {
  double margin = 0;  // beta*(D) - |wrap(beta)| [rad]; its sign is cone membership
  double dist = 0;    // D = |P - C| [m]
  // False when D <= rho (P within the ring: only for overlapping bodies); margin is then
  // the angle margin seen from the element itself and has no rate bound.
  bool regular = true;
  double beta = 0;  // wrap(beta) [rad]
};

// The margin of point `p` against the element on `axis` (body frame) of a body at `body`.
CentreCone centre_cone(const Pose& body, double axis, const ConeShape& cone, Vec2 p);

// A lower bound on the time the margin of `c` needs to change sign [s], for a body turning at
// most at `turn_rate` [rad/s] and a relative speed of P and the centre of at most
// `rel_speed` [m/s] (+inf when neither moves; 0 when !c.regular).
//
// With rel_speed == 0 and the signed rate of beta given (`beta_rate` = -omega of the body,
// P and C at rest: a turn in place against a body at rest), the result is the exact time of
// the next sign change instead: beta moves linearly, so the margin reaches 0 after
// |m| / |beta_rate| when |beta| grows from inside or shrinks from outside, after
// (2 |beta| + m) / |beta_rate| from inside while |beta| shrinks (through the axis), and
// after (2 pi - |beta| - beta*) / |beta_rate| from outside while |beta| grows (round the back).
// With rel_speed > 0, the same two "moving away" cases still give a bound when the turn
// dominates (|beta_rate| > rel_speed / D_lo, so beta's rate keeps its sign over the step):
// beta must travel |beta| + beta*(D_lo), resp. 2 pi - |beta| - h, at a rate of at most
// |beta_rate| + rel_speed / D_lo. The larger of the two bounds is returned.
double centre_cone_safe_time(const CentreCone& c, const ConeShape& cone, double turn_rate,
                             double rel_speed,
                             double beta_rate = std::numeric_limits<double>::quiet_NaN());

// wrap_angle (geometry.hpp) for |a| < 3 pi, without a division.
inline double wrap_near(double a) {
  constexpr double pi = std::numbers::pi, two_pi = 2 * std::numbers::pi;
  if (a > pi) a -= two_pi;
  if (a <= -pi) a += two_pi;
  return a;
}

}  // namespace gremlins::world
