#include "world/docking.hpp"

#include <cmath>

namespace gremlins::world {

Alignment alignment(const Footprint& fp, const Pose& follower, const Pose& leader) {
  const auto& p = fp.params();
  Alignment a;
  // The leader's rear plate: the segment x = -L/2, |y| <= rear_plate_width/2 in its frame.
  const Vec2 pa = leader.to_world({-p.length_m / 2, -p.rear_plate_width_m / 2});
  const Vec2 pb = leader.to_world({-p.length_m / 2, p.rear_plate_width_m / 2});
  auto touching = [&](Vec2 local_switch) {
    const Vec2 s = follower.to_world(local_switch);
    const Vec2 l = leader.to_local(s);
    // On the plate (within its width) and within the switch travel of the plate face,
    // from behind or slightly pressed into it.
    return point_segment_distance(s, pa, pb) <= p.switch_travel_m + 1e-9 &&
           l.x <= -p.length_m / 2 + p.switch_travel_m;
  };
  a.left_touching = touching(fp.front_left_switch());
  a.right_touching = touching(fp.front_right_switch());
  const Vec2 fc = leader.to_local(follower.to_world(fp.front_centre()));
  a.lateral_offset_m = fc.y;
  a.gap_m = -p.length_m / 2 - fc.x;
  a.heading_error_rad = wrap_angle(follower.theta - leader.theta);
  if (!(a.left_touching && a.right_touching)) {
    a.reason = "switches";
  } else if (std::abs(a.lateral_offset_m) > p.taper_tolerance_m + 1e-9) {
    a.reason = "offset";
  } else if (a.gap_m > p.switch_travel_m) {
    a.reason = "gap";
  }
  a.aligned = a.reason.empty();
  return a;
}

}  // namespace gremlins::world
