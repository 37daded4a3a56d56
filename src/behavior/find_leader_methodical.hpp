#pragma once
// Behaviour set find-leader-methodical (thesis 5.3.1 step 3): spin in place in steps,
// reading the receivers after each step; after a full turn without seeing the docking
// leader drive a short leg and spin again; at the boundary of the mission area turn right
// by 90 degrees, on a contact reverse contact_back_m first. Completes when a receiver sees the
// leader's LEDs (MissionMemory::found). Progress: the spins and legs made (spins(), legs()).
// Jams: a robot wedged between others has every move refused by the contact model, which
// neither slides nor pushes. Consecutive contacts (none of them followed by a whole leg)
// alternate the escape turn between right and left, and every fourth one drives forward
// instead of reversing (jam_escape() in mission_set.hpp).

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class FindLeaderMethodical final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void motion_done() override;
  void contact() override;
  void boundary() override;
  int spins() const { return spins_; }
  int legs() const { return legs_; }

 protected:
  void start() override;

 private:
  enum class Step { turning, leg, back, escape };
  void look();
  void escape();
  Step step_ = Step::turning;
  int in_turn_ = 0;
  int spins_ = 0, legs_ = 0;
  int jams_ = 0;  // contacts since the last whole leg
};

}  // namespace gremlins::behavior
