#pragma once
// Hooks through which experiments and tests watch a team's MAC events (ground truth; no
// robot can see these). All default to no-ops; times are simulated instants.

#include "des/time.hpp"
#include "mac/sign_board.hpp"

namespace gremlins::mac {

class MacObserver {
 public:
  virtual ~MacObserver() = default;
  virtual void became_leader(RobotId, des::Time) {}
  // A leader heard a leader with a higher id and yielded to it (lower id yields).
  virtual void yielded(RobotId, RobotId /*to*/, des::Time) {}
  virtual void frame_started(RobotId /*leader*/, des::Time, std::size_t /*members*/) {}
  virtual void member_added(RobotId /*leader*/, RobotId, des::Time) {}
  virtual void member_removed(RobotId /*leader*/, RobotId, des::Time) {}
  // A member's leave request reached its leader, which dropped it.
  virtual void member_left(RobotId /*leader*/, RobotId, des::Time) {}
  virtual void join_sent(RobotId, des::Time) {}
  virtual void join_failed(RobotId, des::Time) {}
  virtual void joined(RobotId, RobotId /*leader*/, des::Time) {}
  virtual void leader_lost(RobotId, des::Time) {}
  virtual void board_received(RobotId /*receiver*/, RobotId /*sender*/, des::Time) {}
  // The robot's MAC was powered on (power_on, start_as_leader, start_as_follower) or off.
  virtual void powered(RobotId, bool /*on*/, des::Time) {}
  // A leader stopped leading (yield, hand-over, a lone leader relinquishing, power-off):
  // the end of what became_leader (or a warm start's first frame) began.
  virtual void stopped_leading(RobotId, des::Time) {}
};

}  // namespace gremlins::mac
