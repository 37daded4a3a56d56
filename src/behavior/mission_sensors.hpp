#pragma once
// What the mission's behaviour sets sense (thesis 5.3.1, 6.3): the optical array's
// receivers as the controller reads them from the CPLD latch, the front-plate and stair
// switches, and the docking leader's relative pose as the robot's dead reckoning estimates
// it. The mission assembly (sim/experiments/mission.cpp) implements it over the world and
// the drive plant; tests implement it with fakes. The wheel encoders' odometer serves
// navigate-to-rear's counted sweep (sets.navigate = "sweep", navigate_sweep.hpp).
//
// Simplification (docs/behavior.md, "Mission"): leader_estimate() stands for what the
// parallel run and the counted sweep of figure 5.9 (steps 1-3) tell the robot about the
// leader's rear beam: the true relative pose with Gaussian errors whose sds are
// parameters; it is what sets.navigate = "estimate" (the default) uses. With "sweep" the
// counting itself is simulated (navigate_sweep.hpp) and the estimate is not read.

#include <cstdint>
#include <optional>

#include "behavior/board.hpp"

namespace gremlins::behavior {

// Receiver bits, as the world's quadrants: bit 0 front, 1 rear, 2 port, 3 starboard.
inline constexpr std::uint8_t kFront = 1, kRear = 2, kPort = 4, kStarboard = 8, kAllQuadrants = 15;

struct BumperState {
  bool front_left = false;
  bool front_right = false;
  bool stair = false;
};

// The docking leader's pose in this robot's body frame (x forward, y to port) [m, m, rad].
struct RelativePose {
  double x = 0, y = 0, theta = 0;
};

class MissionSensors {
 public:
  virtual ~MissionSensors() = default;
  // The latched receiver mask (reads and resets the latch): bit r set iff receiver r saw
  // an active LED since the last read.
  virtual std::uint8_t receivers() = 0;
  virtual BumperState bumpers() = 0;
  // The estimate described above; nullopt when no docking leader is known.
  virtual std::optional<RelativePose> leader_estimate() = 0;
  // The robot that currently calls for a partner (the docking leader), heard on the radio.
  virtual RobotId docking_leader() const = 0;
  // True once every request this robot sent has gone on the air (Comms::requests_pending
  // is 0): a set that waits for a request's effect (a quadrant, the fine LED) starts its
  // clock from here, so its timeouts do not depend on the medium's queueing delay.
  virtual bool requests_sent() const { return true; }
  // The wheel encoders (thesis 6.3.1): the mean of the two wheels' encoder distances since
  // power-up [m], counts x 2 pi r / counts per turn, so it moves in steps of half a
  // count's distance. Single-channel encoders count either direction, so it never
  // decreases; an in-place turn by a adds about |a| wheel_track_m() / 2. Wheel slip makes
  // it differ from the ground distance (robot/drive_plant.hpp).
  virtual double odometer_m() = 0;
  // The wheel separation the controller converts turns with [m].
  virtual double wheel_track_m() const = 0;
};

}  // namespace gremlins::behavior
