#pragma once
// Every number of the mission's eight behaviour sets (thesis 5.3.1), in one place. The
// thesis gives the steps and no numbers; each default is an assumption with its reason.
// Experiment keys: group "sets" of a mission experiment (sim/experiments/mission.cpp);
// docs/behavior.md, "Mission", has the table.

namespace gremlins::behavior {

struct MissionSetParams {
  // Receivers are read this often while a set watches them [s] (assumption: the
  // controller polls the CPLD latch at 20 Hz).
  double poll_s = 0.05;
  // find-leader-methodical: spin in steps of spin_step_rad, reading the receivers after
  // each; then drive search_leg_m and spin again (assumption: a 30 degree step keeps the
  // 45 degree reception cones overlapping; a leg of 0.3 m is a fifth of the arena).
  double spin_step_rad = 0.5236;
  double search_leg_m = 0.3;
  // find-leader-wander: a straight leg of at most wander_leg_m, then a turn.
  double wander_leg_m = 1.0;
  // Both searches: on a contact the robot first reverses contact_back_m, then turns
  // (assumption: a turn in place with a corner against another robot or a wall only
  // presses harder in the contact model, which neither slides nor pushes, so two searching
  // robots that touched would turn against each other for ever; 5 cm clears a corner).
  double contact_back_m = 0.05;
  // determine-relative-position: after each request the robot waits this long for the
  // quadrant change to arrive and the latch to fill (assumption: two frames of 0.5 s).
  double look_s = 1.0;
  // navigate-to-rear: the point on the leader's centre line where the approach starts,
  // behind its rear face [m] (assumption: half the fine LED's 0.6 m range), and the side
  // offset of the waypoint that keeps a robot from cutting across the leader [m].
  double standoff_m = 0.25;
  double side_clearance_m = 0.25;
  // Planning passes: the first from where the leader was found, the later ones from the
  // approach point (assumption: two, one sweep through the beam to correct the drift).
  int nav_passes = 2;
  // A contact on the way: reverse contact_back_m and plan again from a new estimate, at
  // most nav_contact_replans times per activation, then fail (assumption: a robot that
  // started pressed against a wall or a waiting robot would otherwise fail every attempt
  // at its first leg).
  int nav_contact_replans = 2;
  // docking-approach: the beam may be lost for this long before the set gives up [s]
  // (assumption: the beam narrows to millimetres at the plate, so the last 6 cm at the
  // drive speed are driven blind).
  double beam_lost_s = 0.8;
  // docking-align: reverse by align_back_m, turn align_turn_rad toward the pressed switch,
  // approach again; at most align_tries times (assumption).
  double align_back_m = 0.02;
  double align_turn_rad = 0.035;
  int align_tries = 3;
};

}  // namespace gremlins::behavior
