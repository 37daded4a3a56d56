#pragma once
// What a mission reports while it runs, for a trace or any other listener. The mission
// calls each method at the point where the event happens, in simulated-time order; a
// listener must not call back into the mission or the kernel. With no observer nothing
// is formatted. docs/trace.md lists the records sim/experiments/mission_trace.cpp makes
// of these calls.
//
// The ALLIANCE events (activations, motivations, boards heard) arrive through the
// behavior::AllianceObserver part.

#include <cstdint>
#include <string>
#include <vector>

#include "behavior/mission_actuators.hpp"
#include "behavior/mission_fsm.hpp"
#include "behavior/mission_sensors.hpp"
#include "behavior/observer.hpp"
#include "behavior/task_table.hpp"
#include "mac/sign_board.hpp"
#include "mission/climb/climb_trial.hpp"
#include "mission/result.hpp"
#include "world/world.hpp"

namespace gremlins::mission {

struct MissionConfig;

// The roles a robot takes and leaves (docs/behavior.md, "Mission").
enum class Role { docking_leader, mac_leader };
const char* role_name(Role r);

class MissionObserver : public behavior::AllianceObserver {
 public:
  // Before anything else: the configuration, the table and the arena's side [m].
  virtual void started(const MissionConfig&, const behavior::TaskTable&, double /*side_m*/) {}
  // A robot's pose and motion at t (when its motion changes, and at the sample rate).
  virtual void pose(double /*t*/, int /*robot*/, const world::Pose&, double /*v*/,
                    double /*omega*/) {}
  // Its charge drawn [Ah] and bus voltage [V].
  virtual void battery(double /*t*/, int /*robot*/, double /*charge_ah*/, double /*v*/) {}
  // The receivers latched at a read changed (bit r: receiver r).
  virtual void ir(double /*t*/, int /*robot*/, std::uint8_t /*receivers*/) {}
  virtual void leds(double /*t*/, int /*robot*/, std::uint8_t /*quadrants*/, bool /*fine*/) {}
  virtual void fsm(double /*t*/, int /*robot*/, behavior::MissionState) {}
  // The bumpers changed at a switch event.
  virtual void bumpers(double /*t*/, int /*robot*/, const behavior::BumperState&) {}
  // A request delivered to a robot that hears.
  virtual void request(double /*t*/, int /*from*/, int /*to*/, behavior::MissionRequest,
                       int /*arg*/) {}
  // A coupling attempt ended: ok, and the plates' alignment.
  virtual void dock_attempt(double /*t*/, int /*follower*/, int /*leader*/, bool /*ok*/,
                            const world::Alignment&) {}
  virtual void couple(double /*t*/, int /*follower*/, int /*leader*/) {}
  virtual void role(double /*t*/, int /*robot*/, Role, bool /*on*/) {}
  virtual void power(double /*t*/, int /*robot*/, bool /*on*/) {}
  // A MAC frame started: its leader, the poll list and the mean frame period so far.
  virtual void mac_frame(double /*t*/, int /*leader*/, const std::vector<mac::RobotId>& /*slots*/,
                         double /*period_s*/) {}
  // The climb's samples so far (r.trace), on the mission's clock (sample time t0 + s.t,
  // never past now); called after every kernel step of the climb and once at its end.
  // start_charge_ah: each chain robot's charge drawn when the climb started.
  virtual void climb_progress(const ClimbResult& /*r*/, double /*t0*/, double /*now*/,
                              const behavior::GaitTable&, const std::vector<int>& /*chain*/,
                              const std::vector<double>& /*start_charge_ah*/) {}
  virtual void climb_end(double /*t*/, const std::string& /*outcome*/,
                         const std::string& /*mechanism*/) {}
  virtual void decouple(double /*t*/, int /*robot*/) {}
  // Docking starts with these ALLIANCE parameters (MissionResult::alliance_as_run).
  virtual void alliance_as_run(double /*t*/, const AllianceAsRun&) {}
  // A fault's outcome (MissionResult::fault_events), as it happens.
  virtual void fault(const FaultEvent&) {}
  // The mission ended with `reason` (MissionResult::result).
  virtual void ended(double /*t*/, const std::string& /*reason*/) {}
};

}  // namespace gremlins::mission
