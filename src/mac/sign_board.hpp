#pragma once
// Sign-boards (thesis section 5.4.1, figure 5.16): each robot posts its board and reads
// the latest board of each peer. This is ALLIANCE's comm_received input; the behaviour
// layer sees only SignBoardView, never the MAC (DESIGN principle 6).
//
// Fields are 8-bit as in the thesis. Simplification: one impatience and one acquiescence
// level per board (figure 5.16 shows one level per motivational activity; a wider board
// is a change of this struct and of the data message layout in messages.hpp).

#include <cstdint>
#include <optional>
#include <vector>

#include "des/time.hpp"

namespace gremlins::mac {

using RobotId = std::uint16_t;

struct SignBoard {
  std::uint8_t active_set = 0;         // id of the active behaviour set (0 = idle)
  std::uint8_t inhibited_classes = 0;  // bit mask of behaviour classes this robot inhibits
  std::uint8_t impatience = 0;
  std::uint8_t acquiescence = 0;
  friend bool operator==(const SignBoard&, const SignBoard&) = default;
};

struct BoardCopy {
  SignBoard board;
  des::Time received;         // arrival time of the data packet that carried it
  std::uint64_t updates = 0;  // data packets from this peer received so far
};

class SignBoardView {
 public:
  virtual ~SignBoardView() = default;
  // Posts this robot's own board; it is sent in the robot's next data slot.
  virtual void post(const SignBoard& b) = 0;
  virtual const SignBoard& own() const = 0;
  // The latest board received from `peer`, or nullopt if none was ever received.
  virtual std::optional<BoardCopy> latest(RobotId peer) const = 0;
  // Peers of which a board was received, ascending.
  virtual std::vector<RobotId> peers() const = 0;
};

}  // namespace gremlins::mac
