#pragma once
// Behaviour set determine-relative-position (thesis 5.3.1 step 4, first set of the docking
// class): tell the docking leader "partner found", then ask it to light port,
// starboard, front and rear in turn; after each request has gone on the air
// (MissionSensors::requests_sent) wait look_s/2, reset the latch,
// wait look_s/2 and read it. The first quadrant seen is noted (MissionMemory::side) and
// all quadrants are relit; if none is seen the set fails (the robot acquiesces). With
// sets.leader_arbitrates the set completes only once the leader has answered "accept"
// (leader.hpp): a robot the leader does not serve never starts to move towards the rear;
// it waits up to accept_wait_s after its look, then fails ("busy" ends it at once).

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class DetermineRelativePosition final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void request(RobotId from, MissionRequest what, int arg) override;

 protected:
  void start() override;

 private:
  void ask();
  void look();
  void seen();
  int k_ = 0;
  bool accepted_ = false;
  bool seen_ = false;
};

}  // namespace gremlins::behavior
