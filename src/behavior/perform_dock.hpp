#pragma once
// Behaviour set perform-dock (thesis 5.3.1 step 8): tell the leader "I will dock" and run
// the docking mechanism (raise the lift, lower the plate, drive the coupling screw); it
// completes when the plates coupled and fails when they were not aligned.

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class PerformDock final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void dock_result(bool ok) override;

 protected:
  void start() override;
};

}  // namespace gremlins::behavior
