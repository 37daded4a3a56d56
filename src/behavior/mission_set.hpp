#pragma once
// The base of the mission's eight behaviour sets (thesis 5.3.1): a BehaviorSet that
// commands MissionActuators, reads MissionSensors and receives the events of its
// primitives from the assembly while it is active. One timer per set (after()); every
// timer and event of an earlier activation is dropped. A set ends itself through
// complete() / fail() (Controller::complete / fail), which deactivates it: nothing of the
// set may be touched after those calls.

#include <cstdint>
#include <functional>

#include "behavior/controller.hpp"
#include "behavior/mission_actuators.hpp"
#include "behavior/mission_sensors.hpp"
#include "behavior/mission_set_params.hpp"
#include "des/simulator.hpp"

namespace gremlins::behavior {

// What one robot's sets hand on to each other.
struct MissionMemory {
  bool found = false;     // find-leader saw the docking leader's LEDs
  std::uint8_t side = 0;  // determine-relative-position: the leader quadrant seen
  RobotId partner = 0;    // the docking leader of this attempt
  std::uint8_t request_mask = kAllQuadrants;  // leader set: quadrants as last requested
};

struct MissionContext {
  des::Simulator& sim;
  MissionSensors& sense;
  MissionActuators& act;
  const MissionSetParams& p;
  MissionMemory& mem;
};

class MissionSet : public BehaviorSet {
 public:
  MissionSet(const MissionContext& ctx, SetId id) : x_(ctx), id_(id) {}
  SetId id() const { return id_; }
  bool active() const { return c_ != nullptr; }

  void activate(Controller& c) final;
  void deactivate() final;

  // Events from the assembly, delivered only to the active set.
  virtual void motion_done() {}
  virtual void contact() {}
  virtual void boundary() {}
  virtual void dock_result(bool) {}
  virtual void request(RobotId, MissionRequest, int) {}

 protected:
  virtual void start() = 0;
  virtual void stop() {}
  void after(double s, std::function<void()> f);
  // Calls f once every request this robot sent has gone on the air
  // (MissionSensors::requests_sent), checking every poll_s; at once if it has. Uses the
  // set's one timer.
  void after_sent(std::function<void()> f);
  void complete();
  void fail();

  MissionContext x_;

 private:
  SetId id_;
  Controller* c_ = nullptr;
  des::EventId timer_;
};

}  // namespace gremlins::behavior
