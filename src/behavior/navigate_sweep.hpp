#pragma once
// Behaviour set navigate-to-rear by the counted sweep of figure 5.9 (thesis 5.3.1 step 5;
// option sets.navigate = "sweep", the default "estimate" is navigate_to_rear.hpp). It uses
// only the receivers (MissionSensors::receivers), requests to the docking leader,
// turn/drive primitives and the wheel encoders (MissionSensors::odometer_m); it never
// reads the leader estimate.
//
// The thesis's steps (starboard side): (a) parallel run with the side receiver until the
// starboard LEDs are lost; (b) rear LEDs on, right turn, count wheel rotations through
// the rear beam until it is lost; (c) back to the start and forward half the count: on
// the centre line; (d) fine LED on, turn by it to face the leader. What is built, and why
// it differs:
//  1. The leader lights the quadrant determine-relative-position saw (MissionMemory::
//     side). The robot faces it ("face", below), turns right (left on the port side:
//     mirrored) and sweeps that quadrant's beam: on until it is lost, then back counting
//     the encoder distance from where it is seen again to where it is lost (the chord),
//     then forward to the chord's midpoint - steps (b)-(c), done on whichever quadrant the
//     robot is in (front and sides too; the thesis drives around first).
//  2. It faces the leader again; the turn from the chord's direction and the chord
//     length, with the quadrant's known half-angle (rear_beam_half_angle_deg, the same for
//     every quadrant), give the leader's distance and heading: the chord is seen from the
//     leader under twice the half-angle, and the quadrant's axis bisects it.
//     Why not the midpoint alone: the midpoint of a chord through a wedge of half-angle b
//     at distance D, at angle a from the perpendicular to the wedge's axis, is off the axis
//     by about D tan^2(b) sin(a); with b = 48.75 degrees that is 0.24 D at a = 10 degrees,
//     and a face puts the chord at right angles to the line of sight, not to the axis
//     (the thesis's "parallel" run assumes the robot knows the axis). The parallel run
//     itself is left out for the same reason (from the cone's edge it leaves by range).
//  3. Waypoints around the leader on the side the robot is on, to standoff_m behind the
//     leader's centre, facing it (as navigate_to_rear.hpp plans them).
//  4. Step (d): the fine LED is lit; the robot turns right, looks for the fine beam within
//     sweep_search_m either way and sweeps it as in 1 (its 10 degree half-angle makes
//     the midpoint error negligible), turns left and faces the fine LED. Then complete.
//
// Face: spin counter-clockwise, note the encoder distance where the receiver starts and
// stops seeing the LEDs, halt, and turn back to the middle of that arc (converted to an
// angle with the wheel track). Its resolution is the encoder's (half a count of distance)
// and the poll period times the turn rate.
//
// A sweep leg that reaches the arena's boundary (the boundary event) before the beam ends
// backs off sweep_close_m, faces the leader, closes in by sweep_close_m and sweeps again, at most
// sweep_closes times (an addition: the thesis's arena is no wider than the rear beam).
//
// A watched leg ends in failure (the robot acquiesces: abort to the leader) when it
// exceeds sweep_max_m, a face when the spin exceeds 1.5 turns without an arc, a
// geometry that has no solution fails likewise, and any contact fails the set.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "behavior/mission_set.hpp"
#include "behavior/rear_route.hpp"

namespace gremlins::behavior {

class NavigateSweep final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void motion_done() override;
  void contact() override;
  void boundary() override;

  // Step 2's geometry: the leader's pose in the frame of a robot at the midpoint of a chord
  // of length `chord` [m] that faces the leader after turning gamma [rad] (counter-
  // clockwise) from the chord's direction, the chord cut from quadrant `side`'s wedge of
  // half-angle beta [rad] with its apex at the leader's centre. nullopt without a solution.
  static std::optional<RelativePose> solve(double chord, double gamma, std::uint8_t side,
                                           double beta);

 protected:
  void start() override;
  void stop() override;

 private:
  using Step = std::function<void()>;
  using Leg = RouteLeg;
  void light(MissionRequest what, std::uint8_t quadrants, Step then);
  void face(std::uint8_t receiver, Step then);
  // Step 1's sweep with the first leg in direction dir (+1 forward, -1 reverse); sets
  // chord_.
  void sweep(double dir, Step then);
  void locate();
  void plan(const RelativePose& est);
  void next_leg();
  void fine_search();
  void finish();
  // An unwatched motion: then runs at its motion_done.
  void move(bool spin, double amount, Step then);
  // A watched motion: started here, ended by an until() (or it fails the set at its end).
  void go(bool spin, double amount);
  // Polls the receivers every poll_s while the current motion runs; calls then once
  // (receivers() & mask) != 0 equals `seen`. If the motion ends first, on_end runs, or
  // without one the set fails.
  void until(std::uint8_t mask, bool seen, Step then, Step on_end = nullptr);
  void give_up();
  double right() const { return side_ == kPort ? 1.0 : -1.0; }  // sign of a "right" turn

  std::uint8_t side_ = 0;
  bool watching_ = false;
  Step done_, on_end_;
  double o1_ = 0, o2_ = 0;
  double chord_ = 0;       // the last sweep's chord [m of odometer]
  double face_mid_ = 0;    // the odometer at the middle of the last face's arc [m]
  bool sweeping_ = false;  // a sweep's watched legs run
  Step sweep_then_;
  int closes_ = 0;      // boundary restarts of this activation
  double leg_dir_ = 1;  // sign of the last watched drive
  std::vector<Leg> legs_;
  std::size_t k_ = 0;
};

}  // namespace gremlins::behavior
