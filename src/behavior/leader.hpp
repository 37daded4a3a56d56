#pragma once
// Behaviour set leader (thesis 5.3.1 steps 1 and 10): the docking leader lights all four
// quadrants and calls for a partner (its board shows this set: the assembly reads the
// caller's id from it), switches its quadrants as a partner requests (quadrant mask,
// fine LED, attempt over), and goes dark when relieved: a robot docked behind it is the
// new docking leader. It never ends by itself.

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class Leader final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void request(RobotId from, MissionRequest what, int arg) override;
  // The new docking leader has taken over: the set completes.
  void relieve() { complete(); }

 protected:
  void start() override;
  void stop() override;
};

}  // namespace gremlins::behavior
