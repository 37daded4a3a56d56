#pragma once
// The docking plates' alignment predicate (thesis 6.2.2 and 5.3.1 docking-align /
// perform-dock). A follower docks onto a leader's rear plate: its two front-plate bumper
// switches must both touch the leader's rear plate, and the centre of its front plate
// must lie within the taper's tolerance (2 cm) of the leader's centre line. The heading
// error is bounded by the switches: with a front corner touching the flat plate, both
// close only while (width/2 + front_switch_offset) |sin(error)| <= switch_travel -
// contact_slop (1.8 degrees by default).

#include <string>

#include "world/footprint.hpp"

namespace gremlins::world {

struct Alignment {
  bool left_touching = false;    // the follower's front-left switch is on the leader's rear plate
  bool right_touching = false;   // the same for the front-right switch
  double lateral_offset_m = 0;   // follower's front-centre from the leader's centre line (+ = port)
  double heading_error_rad = 0;  // follower heading - leader heading, wrapped
  double gap_m = 0;  // follower's front-centre behind the leader's rear face (<0: overlapping)
  bool aligned = false;
  // Why not aligned: "" when aligned, else "switches", "offset" or "gap".
  std::string reason;
};

Alignment alignment(const Footprint& fp, const Pose& follower, const Pose& leader);

}  // namespace gremlins::world
