#pragma once
// Sign-boards (thesis section 5.4.1, figure 5.16): each robot posts its board and reads
// the latest board of each peer. This is ALLIANCE's comm_received input; the behaviour
// layer sees only SignBoardView, never the MAC (DESIGN principle 6).
//
// Fields are 8-bit as in the thesis. Simplification: one impatience and one acquiescence
// level per board (figure 5.16 shows one level per motivational activity; a wider board
// is a change of this struct and of the data message layout in messages.hpp). The levels
// are optional (MacParams::board_levels) and the ALLIANCE progression fields are added
// when MacParams::board_progress is on.
//
// SignBoardView::set_receive_hook: the behaviour layer's medium adapter is told of every
// board as it arrives, so it can index claims by task instead of scanning all peers.

#include <cstdint>
#include <functional>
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
  // ALLIANCE progression (sent when MacParams::board_progress is on): the sets of the
  // active class completed in this task instance (bit n = (n+1)-th set) and the task
  // instance (id-width on the wire; behavior/board.hpp).
  std::uint8_t completed = 0;
  std::uint16_t instance = 0;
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
  // Called with (sender, copy) for every board received, after it is stored.
  using ReceiveHook = std::function<void(RobotId, const BoardCopy&)>;
  virtual void set_receive_hook(ReceiveHook hook) = 0;
};

}  // namespace gremlins::mac
