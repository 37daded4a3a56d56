#pragma once
// The nominal durations behind a climbing trial's watchdogs (behavior/gait_executor.hpp:
// the executor arms margin x these). Used by the trial (climb_trial.cpp) only.
//
// A lift move is timed at the slowest lift motor the robot variation allows
// (robot::slowest_lift_motors: the lift speed factor at its lowest, the resistance and
// torque-constant factors at either end of their supports), under the load the new mode
// puts on the lift (the opposed neighbours' load included, and the coupling fight's slip
// force if the fight is on), at the bus voltage at the start of the move: the pack's
// charge then, sagging under the electronics, the lift at its stall current and, if the
// state drives, the drive motor at its stall current. That is a lower bound of the bus
// while the lift moves; it matters because a lift near its stall torque (at the flat end
// of the scissor, against two opposed neighbours) is very sensitive to the voltage.
// Against opposed neighbours a move lasts at most as long as under their load all the way,
// and at most their moves plus its own move free of them (their load ends when they
// settle; a slow lift at the flat end may not start before): the shorter of the two.
// A move that this motor could not make at that voltage is timed at a full pack (the
// watchdog stands for a healthy robot's move; the classification then finds the low
// voltage), and one it could not make even then, unloaded.
// Simplification: the transients (about 50 ms) and the drain during the move are
// neglected; the margin covers them.

#include <cstddef>
#include <span>
#include <vector>

#include "mission/climb/climb_trial.hpp"
#include "robot/chain_plant.hpp"
#include "robot/dc_motor.hpp"

namespace gremlins::mission::climb_detail {

// Robot k's (0-based) commanded lift move [s] (0 if its lift is not commanded). Refreshes
// the plant's derived mode (load shares, fights) at y first.
double nominal_lift_move_s(robot::ChainPlant& plant, std::span<const double> y,
                           const ClimbParams& p, const std::vector<robot::MotorParams>& slowest,
                           std::size_t k);

// The chain's drive [s] (the body's drive motor, every robot's rolling load, at the lowest
// bus voltage in the chain) over the longer of the first approach and a tread, plus
// extra_m.
double nominal_drive_s(const robot::ChainPlant& plant, std::span<const double> y,
                       const ClimbParams& p, double extra_m);

}  // namespace gremlins::mission::climb_detail
