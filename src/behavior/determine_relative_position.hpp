#pragma once
// Behaviour set determine-relative-position (thesis 5.3.1 step 4, first set of the docking
// class): tell the docking leader "partner found", then ask it to light port,
// starboard, front and rear in turn; after each request has gone on the air
// (MissionSensors::requests_sent) wait look_s/2, reset the latch,
// wait look_s/2 and read it. The first quadrant seen is noted (MissionMemory::side) and
// all quadrants are relit; if none is seen the set fails (the robot acquiesces).

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class DetermineRelativePosition final : public MissionSet {
 public:
  using MissionSet::MissionSet;

 protected:
  void start() override;

 private:
  void ask();
  void look();
  int k_ = 0;
};

}  // namespace gremlins::behavior
