#pragma once
// MAC message formats (thesis section 5.4.2, figure 5.17) as byte layouts. A message is
// the data part of one Gremlin packet (phy/framing.hpp); the PHY adds preamble, sync
// bytes, SOM, a sender byte and EOM.
//
// Logical layout (before line coding), W = id_bytes (1 by default; 2 for teams of more
// than 254 robots), multi-byte fields big-endian, ids 0..2^(8W)-2, all-ones = "none":
//
//   sync        type=1 | leader (W) | seq (1) | members (W)
//               sync_assigned schedule only, appended:
//                 | accept_id (W) | accept_slot (W) | removed_id (W) | slots (W)
//   poll        type=2 | target (W) | data_slot (W)   data slot the target gets if it
//                                                     answers "has data"
//   poll reply  type=3 | sender (W) | has_data (1: 0 or 1)
//   join query  type=4 | leader (W) | members (W) | join slots (1: 1..255) |
//               permit (1: participation probability x 255)
//               [| bursts (1: join bursts that follow this one, 0..255)]
//                                                 if Layout::join_bursts (join scheme
//                                                 "bursts", params.hpp)
//   join reply  type=5 | sender (W)
//   data        type=6 | sender (W) | active_set | inhibited_classes
//               [| impatience | acquiescence]     if Layout::levels (default on)
//               [| completed | instance (W)]      if Layout::progress (ALLIANCE runs)
//                                                 (the sign-board, sign_board.hpp)
//               [| to (W) | what | arg] x Layout::requests   addressed requests; an
//                                                 unused field has to = none
//   leave       type=7 | sender (W)             a member leaving the team, sent in a
//                                               join slot (thesis figure 4.5: reservation
//                                               slots carry join and leave requests)
//
// Layout changes against the first version: the join query gained its last two bytes
// (adaptive join scheme, params.hpp; the thesis scheme sends 1 and 255), the leave
// request is new, and the data message's levels became optional and its ALLIANCE
// progression fields and the addressed request fields were added. decode() also rejects a join
// query announcing 0 join slots.
//
// Line coding ("7-in-8"): the logical bytes are read as one bit string, most significant
// bit first, cut into 7-bit groups (the last one zero-padded) and each group is sent as
// 0x80 | group. Every byte on the wire therefore has bit 7 set and can never be a framing
// marker (SOM 0x02, EOM 0x03, ESC 0x10 by default): without the PHY's escaping option a
// sign-board level or an id equal to a marker would otherwise truncate the packet. The
// code has a fixed length, ceil(8 n / 7) for n logical bytes, so slot lengths stay
// exact; it costs one byte in eight. decode() rejects any packet whose bytes lack bit 7,
// whose padding is not zero, whose type is unknown or whose length does not match its
// type: a cheap integrity check that catches most bit errors (the thesis has no CRC).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mac/sign_board.hpp"

namespace gremlins::mac {

enum class MsgType : std::uint8_t {
  sync = 1,
  poll = 2,
  poll_reply = 3,
  join_query = 4,
  join_reply = 5,
  data = 6,
  leave = 7
};

// An addressed request carried in a data message: `what` and `arg` are the behaviour
// layer's (the MAC only delivers them to `to`).
struct MacRequest {
  RobotId to = 0;
  std::uint8_t what = 0;
  std::uint8_t arg = 0;
  bool operator==(const MacRequest&) const = default;
};
inline constexpr int kMaxRequestFields = 4;

struct Layout {
  int id_bytes = 1;
  bool assignments = false;  // sync carries slot assignments (sync_assigned schedule)
  bool levels = true;        // data carries the impatience / acquiescence levels
  bool progress = false;     // data carries the ALLIANCE completed mask and instance
  int requests = 0;          // addressed request fields per data message (0..kMaxRequestFields)
  bool join_bursts = false;  // join query carries the number of join bursts that follow
  RobotId none() const { return id_bytes == 1 ? RobotId{0xFF} : RobotId{0xFFFF}; }
  // Largest robot id the layout can carry.
  RobotId max_id() const { return static_cast<RobotId>(none() - 1); }
};

struct Message {
  MsgType type = MsgType::sync;
  RobotId id = 0;           // sync, join query: leader; poll: target; others: sender
  std::uint8_t seq = 0;     // sync: frame sequence number (mod 256)
  std::uint32_t count = 0;  // sync, join query: members; poll: data slot
  bool has_data = false;    // poll reply
  // sync in the sync_assigned schedule
  RobotId accept_id = 0xFFFF;  // layout.none() when nobody is accepted
  std::uint32_t accept_slot = 0;
  RobotId removed_id = 0xFFFF;
  // sync (sync_assigned): member slots in this frame (slot 0, the leader's, excluded);
  // join query: join slots that follow it
  std::uint32_t slots = 0;
  std::uint8_t permit = 255;  // join query: participation probability x 255
  std::uint8_t bursts = 0;    // join query (Layout::join_bursts): join bursts after this one
  SignBoard board;            // data
  // data: the addressed requests carried (the first `request_count` of `requests`)
  std::array<MacRequest, kMaxRequestFields> requests{};
  int request_count = 0;
};

// Logical size (bytes before line coding) of a message of this type.
std::size_t logical_size(MsgType t, const Layout& l);
// Bytes on the wire after the 7-in-8 code: ceil(8 n / 7).
constexpr std::size_t coded_size(std::size_t logical) {
  return (8 * logical + 6) / 7;
}
inline std::size_t wire_size(MsgType t, const Layout& l) {
  return coded_size(logical_size(t, l));
}

void encode(const Message& m, const Layout& l, std::vector<std::uint8_t>& out);
std::optional<Message> decode(std::span<const std::uint8_t> wire, const Layout& l);

// The 7-in-8 line code alone.
void code_7in8(std::span<const std::uint8_t> logical, std::vector<std::uint8_t>& out);
bool decode_7in8(std::span<const std::uint8_t> wire, std::vector<std::uint8_t>& out);

}  // namespace gremlins::mac
