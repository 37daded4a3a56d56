#pragma once
// Behaviour set docking-align (thesis 5.3.1 step 7): both front-plate switches pressed
// completes the set. With one pressed the robot reverses align_back_m, turns
// align_turn_rad toward the pressed switch and drives forward to contact again, at most
// align_tries times; with none pressed (contact elsewhere than the plate) or out of
// tries it fails.

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class DockingAlign final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void motion_done() override;
  void contact() override;

 protected:
  void start() override;
  void stop() override;

 private:
  enum class Step { idle, back, turn, approach };
  void check();
  Step step_ = Step::idle;
  int tries_ = 0;
  bool left_ = false;
};

}  // namespace gremlins::behavior
