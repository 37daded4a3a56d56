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
  bool refused = false;                       // the last attempt ended on the partner's "busy"
};

// The searches' way out of a jam (find_leader_methodical.hpp): after the n-th consecutive
// contact (n >= 1) the robot moves jam_back_m(n, back) (reverse `back`, forward every
// fourth contact) and turns jam_turn_sign(n) x its escape angle (the first contact's turn
// as before, then alternating).
inline double jam_back_m(int n, double back) {
  return n % 4 == 0 ? back : -back;
}
inline double jam_turn_sign(int n) {
  return n % 2 == 1 ? 1.0 : -1.0;
}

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
  // A request addressed to this robot. The default: a set of a behaviour class fails when
  // its partner answers "busy" (leader.hpp); every other request is ignored.
  virtual void request(RobotId from, MissionRequest what, int arg);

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
  // The controller running this set; only while it is active.
  const Controller& controller() const { return *c_; }

  MissionContext x_;

 private:
  SetId id_;
  Controller* c_ = nullptr;
  des::EventId timer_;
};

}  // namespace gremlins::behavior
