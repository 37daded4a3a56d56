#pragma once
// What the motivational behaviours sense (ALLIANCE's sensory feedback, 3.2.2) and the
// actions they switch. The layer never reads the plant or the world; experiments and the
// mission implement these interfaces over whatever they simulate (ARGoS style), and tests
// use fakes.

#include "behavior/board.hpp"
#include "behavior/comms.hpp"

namespace gremlins::behavior {

class Sensors {
 public:
  virtual ~Sensors() = default;
  // sensory_feedback for the set through which `task` is entered: true if sensing says
  // the task needs doing and this robot can do it now. (Later sets of a class are
  // applicable only through the ordering mechanism, never through this.)
  virtual bool applicable(TaskId task, SetId entry) const = 0;
  // True if whoever changes what applicable() answers calls Controller::inputs_changed()
  // at that instant (from an ordinary event, before the robot's update at that instant).
  // Event-driven controllers need it; with false they update every period.
  virtual bool notifies() const { return false; }
};

class Controller;

// The action half of a behaviour set: what the robot does while the set is active. It is
// activated and deactivated by the Controller and reports its end through it
// (Controller::complete / Controller::fail), from a kernel event of its own.
class BehaviorSet {
 public:
  virtual ~BehaviorSet() = default;
  virtual void activate(Controller& c) = 0;
  virtual void deactivate() = 0;
};

}  // namespace gremlins::behavior
