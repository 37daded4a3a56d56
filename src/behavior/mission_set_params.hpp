#pragma once
// Every number of the mission's eight behaviour sets (thesis 5.3.1), in one place. The
// thesis gives the steps and no numbers; each default is an assumption with its reason.
// Experiment keys: group "sets" of a mission experiment (sim/experiments/mission.cpp);
// docs/behavior.md, "Mission", has the table.

#include <string>

namespace gremlins::behavior {

// navigate-to-rear's procedure (MissionSetParams::navigate).
enum class NavigateMethod { estimate, sweep };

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
  // After reversing off a contact, step this far aside (a quarter turn, the step, the
  // quarter turn back; alternately left and right) before planning again [m] (0: no step;
  // assumption: the planned route is straight, so without a step the new plan runs into
  // the same waiting robot).
  double nav_sidestep_m = 0;
  // The docking leader serves one partner at a time and answers a simultaneous claimant
  // "busy" (leader.hpp; an extension: the thesis's leader answers "the docking robot" and
  // names no message for the others). Default off, every claimant is answered: at 30
  // robots arbitration made fewer docks (docs/behavior.md).
  bool leader_arbitrates = false;
  // With leader_arbitrates, determine-relative-position waits at most this long after its
  // look for the leader's "accept" [s]; the mission raises it to two frame periods when
  // docking starts (the answer goes out in the leader's next data slot).
  double accept_wait_s = 2;
  // navigate-to-rear's procedure: "estimate" (navigate_to_rear.hpp: steps 1-3 of figure
  // 5.9 by their outcome, the leader estimate) or "sweep" (navigate_sweep.hpp: the four
  // steps driven by the receivers and the encoders). Default "estimate": docs/behavior.md
  // gives the docking-trials figures of both and why.
  NavigateMethod navigate = NavigateMethod::estimate;
  // sweep: a watched leg (parallel run, drive-around, sweep) longer than this means the
  // beam was missed and the set fails [m] (assumption: the 5' arena's side, 1.5 m).
  double sweep_max_m = 1.5;
  // sweep: the fine beam is looked for this far either way across the line of sight
  // after closing in [m] (assumption: three times the beam's 4 cm half-width at 0.25 m).
  double sweep_search_m = 0.15;
  // sweep: when a sweep leg reaches the arena's boundary the robot closes in on the leader
  // by sweep_close_m and sweeps again, at most sweep_closes times (assumption: a fifth
  // of the 1.2 m ring LED range; three closes span most of it).
  double sweep_close_m = 0.2;
  int sweep_closes = 3;
  // sweep: the rear quadrant's emission half-angle as the controller knows the leader's
  // array, for the distance from the chord [deg] (the outer rear LEDs at 33.75 degrees
  // from the axis plus their 15 degree half-angle, world::OpticsParams defaults).
  double rear_beam_half_angle_deg = 48.75;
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
