#pragma once
// Behaviour set docking-approach (thesis 5.3.1 step 6): follow the leader's fine rear LED
// straight ahead to bumper contact. The front receiver is read every poll_s; if it has
// not seen the beam for beam_lost_s (at the start or on the way) the set fails; the time
// counts only once this robot's requests (the fine-LED one) have gone on the air.
// Completes on the contact.

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class DockingApproach final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void contact() override;

 protected:
  void start() override;
  void stop() override;

 private:
  void poll();
  bool moving_ = false;
  double lost_s_ = 0;
};

}  // namespace gremlins::behavior
