#pragma once
// One motion segment of a differential-drive body: between two motor commands the body
// moves with constant forward speed v [m/s] and turn rate omega [rad/s] (DESIGN.md, "The
// world in a discrete-event simulator"), so its pose is closed-form:
//
//   omega != 0:  theta(t) = theta0 + omega s,  p(t) = p0 + (v/omega) (sin theta - sin theta0,
//                                                                  cos theta0 - cos theta)
//   omega == 0:  p(t) = p0 + v s (cos theta0, sin theta0)
//
// with s = t - t0 >= 0 (an arc, a straight line, or a turn in place when v == 0). It is
// evaluated as the chord v s sinc(omega s / 2) along theta0 + omega s / 2, which is the
// same expression, well-conditioned for every omega (the difference of sines is not).

#include "world/geometry.hpp"

namespace gremlins::world {

struct MotionSegment {
  Pose start{};      // pose at t0
  double t0 = 0;     // start time [s]
  double v = 0;      // forward speed of the body origin [m/s]
  double omega = 0;  // turn rate [rad/s]

  // Pose at time t >= t0.
  Pose pose_at(double t) const;
  // Velocity of the body-frame point `local` (world frame) at time t.
  Vec2 point_velocity(double t, Vec2 local) const;
  bool moving() const { return v != 0 || omega != 0; }
  // Upper bound on the speed of any body point within `radius` of the origin [m/s].
  double speed_bound(double radius) const;
};

}  // namespace gremlins::world
