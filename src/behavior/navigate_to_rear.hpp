#pragma once
// Behaviour set navigate-to-rear (thesis 5.3.1 step 5, figure 5.9). Steps 1-3 of the
// figure (parallel run with the side receiver, counted sweep through the rear beam, back
// half the count) are represented by their outcome, the leader estimate of
// MissionSensors (a simplification, docs/behavior.md): from it the set plans waypoints in
// its own dead-reckoned frame (around the leader on the side it was seen from when it is
// not already behind it, then to the approach point standoff_m behind the leader's
// centre on its centre line, facing the leader) and drives them with turn/drive
// primitives (wheel slip makes the real path differ). At the approach point it estimates
// again (the sweep through the rear beam happens there) and corrects, nav_passes passes
// in all, so the error left is that of the last, short legs. Step 4: it asks the leader for
// the fine LED and completes. A contact on the way: reverse contact_back_m, step aside
// nav_sidestep_m (a quarter turn, left after odd-numbered contacts, right after even ones,
// then back to the old heading; 0: no step) and plan again, at most nav_contact_replans
// times, then the set fails.

#include <vector>

#include "behavior/mission_set.hpp"
#include "behavior/rear_route.hpp"

namespace gremlins::behavior {

class NavigateToRear final : public MissionSet {
 public:
  using MissionSet::MissionSet;
  void motion_done() override;
  void contact() override;

 protected:
  void start() override;

 private:
  using Leg = RouteLeg;
  void plan();
  void next();
  int pass_ = 0;
  int replans_ = 0;
  bool backing_ = false;  // reversing off a contact, then plan again
  int aside_ = 0;         // sidestep legs left after backing (turn, drive, turn back)
  std::vector<Leg> legs_;
  std::size_t k_ = 0;
};

}  // namespace gremlins::behavior
