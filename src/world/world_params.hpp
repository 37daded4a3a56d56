#pragma once
// Every number of the 2-D docking world, in one place (DESIGN.md: one place per layer for
// parameters). Each field gives its unit, default and reason; "thesis" cites J. Gaston
// (2005), "assumption" marks a number the thesis does not give. docs/world.md has the
// table, sim/experiments/world_params.cpp the experiment-file schema ("world" group) and
// the cross-field constraints checked when an experiment is resolved.

namespace gremlins::world {

// The mission area (thesis 7.1: "a 5'x5' area in front of the staircase"). World frame:
// the arena is [0, side] x [0, side] with physical walls on its four edges; the first riser
// of the staircase is the part of the +x wall with |y - side/2| <= stairs_width/2.
struct ArenaParams {
  double side_m = 1.524;  // 5 ft (thesis 7.1)
  // Area per robot [m^2] for teams larger than the thesis's: the side is
  // max(side_m, sqrt(robots * area_per_robot_m2)). Default 5' x 5' / 3 robots, so three
  // robots get exactly the thesis arena and 50..1000 robots the same density.
  double area_per_robot_m2 = 0.774192;
  // The side is also at least robots x the docked pitch (FootprintParams::pitch_m) +
  // chain_margin_m, so the straight chain the team forms fits between the riser and the
  // far wall (at the density above a 100-robot chain of 9.9 m would not fit in an 8.8 m
  // arena). 1 m (assumption): the placed leader's gap to the riser, the approach
  // standoff behind the rear and room to drive round it. Below 0: no such floor.
  double chain_margin_m = 1.0;
  // Width of the first riser along the +x wall [m] (assumption: the thesis gives the rise
  // and tread, 20 cm each, not the width; 0.5 m fits a chain of 10 cm robots with room
  // for heading errors).
  double stairs_width_m = 0.5;
  // The boundary of the mission area is reported as a sensor event when the footprint
  // comes this close to a wall [m] (assumption: the thesis says robots turn "at the
  // boundary" (5.3.1) but not how they detect it).
  double boundary_margin_m = 0.05;
};

// The footprint and docking plates of one Gremlin (thesis 6.2, figures 6.2, 6.7, 6.8). The
// thesis prints no dimensions; the numbers are assumptions consistent with the climbing
// model's 10 cm front-to-front pitch of coupled robots (mission::ClimbParams::pitch_m).
// Body frame: x forward, y to port; the origin is the midpoint of the drive axle, taken to
// be the centre of the rectangle.
struct FootprintParams {
  double length_m = 0.12;  // base length including the front docking plate (assumption)
  double width_m = 0.10;   // base width (assumption)
  // The front plate slides over the partner's rear plate by this much when docked
  // (assumption); the docked pitch is length_m - plate_overlap_m = 0.10 m.
  double plate_overlap_m = 0.02;
  // The two front-plate bumper switches sit at y = +-front_switch_offset_m on the front
  // edge (thesis 6.2.2: "bumper switches on the front docking plate"; offset assumed).
  double front_switch_offset_m = 0.03;
  // A switch closes when its obstacle is within this distance (actuation travel of a
  // miniature lever switch; assumption). Against a flat plate the front corner touches
  // first, so both switches close only if (width/2 + offset) |sin(heading error)| <=
  // travel - contact_slop: about 1.8 degrees by default.
  double switch_travel_m = 0.003;
  // Width of the tapered rear docking plate (assumption: the full base width, so both
  // front switches still land on it at the taper's 2 cm offset, 2 (0.03 + 0.02) = 0.10).
  double rear_plate_width_m = 0.10;
  // Largest lateral offset of the follower's front plate from the leader's centre line
  // that the rear plate's taper corrects (thesis 6.2.2: "a maximum of 2 cm of off-center
  // misalignment in either direction").
  double taper_tolerance_m = 0.02;
  double pitch_m() const { return length_m - plate_overlap_m; }
  // Distance from the origin to a corner.
  double radius_m() const;
};

// The optical array of the top tier (thesis 6.3.3, figures 6.17-6.20): 16 LEDs on a circle,
// electrically four quadrants (front, rear, port, starboard) of four LEDs each, switched
// individually; one narrow fine-docking LED in the middle pointing backwards; four IR
// receiver modules facing front, rear, port and starboard. The 38 kHz modulation is a
// detection model: a receiver detects an LED when it is inside the LED's emission cone,
// the LED is inside the receiver's reception cone, within range, and no other robot's
// footprint cuts the line between them. (The waveform, the receivers' AGC and ambient
// light are not modelled; misses and false detections are parameters of the latch, see
// robot/ir_latch.hpp.)
struct OpticsParams {
  double ring_radius_m = 0.04;  // radius of the LED circle and of the receivers (assumption)
  // LED j (0..15) points at 11.25 + 22.5 j degrees from the front, so quadrant front holds
  // the four LEDs within +-45 degrees of the front, and so on (figure 6.17 layout).
  double led_half_angle_deg = 15;  // emission half-angle of a superbright 5 mm LED (assumption)
  double led_range_m = 1.2;        // detection range of a ring LED (assumption)
  // "Narrow beam" (6.3.3); the thesis gives no part. 10 degrees is the half-intensity
  // half-angle of a narrow-angle 5 mm IR emitter (the TSAL6100 class); assumption. The
  // beam must be wider than the navigation's own error at the approach point (about
  // 12 mm at 0.25 m, docs/world.md), or the approach rarely finds it.
  double fine_led_half_angle_deg = 10;
  double fine_led_range_m = 0.6;        // assumption
  double receiver_half_angle_deg = 45;  // reception half-angle of a 38 kHz module (assumption)
};

// Numerics of the event prediction (docs/world.md, "Next-event prediction").
struct PredictionParams {
  // A prediction looks this far ahead; without an event the caller re-predicts then [s].
  double horizon_s = 2.0;
  // Smallest step of the conservative advancement [s]: two crossings closer than this
  // may be merged. 0.1 ms is 16 um of travel at full speed.
  double min_step_s = 1e-4;
  // Crossing times are refined to this precision [s].
  double time_tolerance_s = 1e-7;
  // Bodies stop this far from what they touch [m] (a contact is "distance <= slop").
  double contact_slop_m = 5e-4;
  // Cell size of the spatial grid [m].
  double grid_cell_m = 0.5;
};

// Exact shortcuts of the world's queries (docs/world.md, "Exact shortcuts"): each gives the
// same answers as the reference path it replaces, bit for bit, and can be switched off.
struct ShortcutParams {
  // visible(): one neighbour query and one pose and footprint per neighbour for all four
  // receivers (instead of one per receiver), each receiver decided by sign only, and no
  // query at all when no emitter is within the query's radius (visible() is then 0).
  bool shared_polls = true;
  // affected_by(): when the changed chain emits nothing and is beyond an occluder's reach
  // of every emitter over the horizon, its optical list is the chain alone, found without
  // the wide neighbour query (the tests it would run all fail).
  bool dark_affected = true;
  // pose(): each body remembers its last pose and time until a segment or chain changes,
  // so the predictions and the neighbour tests of one instant compute it once.
  bool pose_memo = true;
};

struct WorldParams {
  ArenaParams arena{};
  FootprintParams footprint{};
  OpticsParams optics{};
  PredictionParams prediction{};
  ShortcutParams shortcuts{};
};

// The arena side for a team of `robots` [m].
double arena_side_m(const ArenaParams& p, int robots, double chain_pitch_m);

}  // namespace gremlins::world
