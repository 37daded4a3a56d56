#pragma once
// The mission's finite state machine (thesis figure 5.2), one per robot: power-up and
// monitor, leader election, the leader placed in front of the stairs (a scripted drive:
// the thesis used remote control), autonomous docking, climbing, decoupling; "done" and
// "failed" end it. Transitions follow the figure's arrows only: forward one state, or to
// "failed" from any state but "done" (a fault, a dead battery, a named failure).
// Placement is passed by robots other than the docking leader (they wait in election
// until it is over and enter docking directly).

#include <cstdint>
#include <stdexcept>

namespace gremlins::behavior {

enum class MissionState : std::uint8_t {
  power_up,
  election,
  placement,
  docking,
  climbing,
  decoupling,
  done,
  failed
};
inline constexpr int kMissionStates = 8;
const char* state_name(MissionState s);

// Whether the figure has an arrow from `a` to `b`.
bool allowed(MissionState a, MissionState b);

class MissionFsm {
 public:
  MissionState state() const { return s_; }
  // Throws std::logic_error on a transition the figure does not have.
  void enter(MissionState next);

 private:
  MissionState s_ = MissionState::power_up;
};

}  // namespace gremlins::behavior
