#pragma once
// The waypoint route of navigate-to-rear (thesis 5.3.1 step 5, figure 5.9) from a leader
// estimate, shared by both navigations (navigate_to_rear.hpp, navigate_sweep.hpp): in the
// robot's own dead-reckoned frame (origin here, heading 0), around the leader on one side
// when the robot is not already behind it, to the approach point standoff_m behind the
// leader's centre on its centre line, then a turn to face the leader. Turn-in-place and
// straight legs only, as the drive primitives.

#include <vector>

#include "behavior/mission_sensors.hpp"

namespace gremlins::behavior {

struct RouteLeg {
  bool turn;      // true: turn in place by amount [rad, counter-clockwise]
  double amount;  // false: drive straight by amount [m]
};

// side: +1 passes the leader on its port side, -1 on its starboard side, 0 on the side
// the robot is on. The waypoints keep clearance_m off the leader's centre line until the
// robot is behind its rear; a waypoint closer than 1 mm to the previous one is skipped.
std::vector<RouteLeg> rear_route(const RelativePose& est, double standoff_m, double clearance_m,
                                 int side);

}  // namespace gremlins::behavior
