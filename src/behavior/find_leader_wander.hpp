#pragma once
// Behaviour set find-leader-wander (thesis 5.3.1 step 3, the alternative): drive straight,
// reading the receivers while moving, until the boundary (or a contact, after which it
// reverses contact_back_m first, or the end of a leg), then change direction by a fixed turn of
// 137.5 degrees (the golden angle, so successive legs sweep every direction without a random draw).
// Completes when a receiver sees the docking leader's LEDs. In a jam (consecutive contacts
// with no whole leg between) the turn alternates in sign and every fourth contact drives
// forward instead (jam_back_m, jam_turn_sign in mission_set.hpp).

#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

class FindLeaderWander final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void motion_done() override;
  void contact() override;
  void boundary() override;

 protected:
  void start() override;
  void stop() override;

 private:
  void poll();
  void change_direction();
  bool turning_ = false;
  bool backing_ = false;
  int jams_ = 0;  // contacts since the last whole leg
};

}  // namespace gremlins::behavior
