#include "behavior/mission_fsm.hpp"

#include <string>

namespace gremlins::behavior {

const char* state_name(MissionState s) {
  static const char* const names[kMissionStates] = {
      "power_up", "election", "placement", "docking", "climbing", "decoupling", "done", "failed"};
  return names[static_cast<int>(s)];
}

bool allowed(MissionState a, MissionState b) {
  using S = MissionState;
  if (a == S::done || a == S::failed) return false;
  if (b == S::failed) return true;
  if (a == S::election && b == S::docking) return true;  // not the docking leader
  return static_cast<int>(b) == static_cast<int>(a) + 1;
}

void MissionFsm::enter(MissionState next) {
  if (!allowed(s_, next))
    throw std::logic_error(std::string("mission FSM: no transition from ") + state_name(s_) +
                           " to " + state_name(next));
  s_ = next;
}

}  // namespace gremlins::behavior
