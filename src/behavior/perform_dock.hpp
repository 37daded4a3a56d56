#pragma once
// Behaviour set perform-dock (thesis 5.3.1 step 8): tell the leader "I will dock" and run
// the docking mechanism (raise the lift, lower the plate, drive the coupling screw); it
// completes when the plates coupled and fails when they were not aligned. A "busy" from the
// leader (a takeover arrived while the plates were being coupled) is ignored: the
// mechanism is already committed.

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class PerformDock final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void dock_result(bool ok) override;
  void request(RobotId, MissionRequest, int) override {}

 protected:
  void start() override;
};

}  // namespace gremlins::behavior
