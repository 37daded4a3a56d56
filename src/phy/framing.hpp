#pragma once
// The Gremlin packet (thesis section 5.4.3, figure 5.19; appendix B) and its 8N1 UART
// line coding.
//
// On the wire, in order:   preamble x preamble_len | sync bytes | SOM | id | data | EOM
// Each byte is one UART frame: a start bit (0), eight data bits least significant first,
// one stop bit (1); frames follow back to back (no idle time). Options beyond the thesis
// (FramingParams): escaping (id, data and CRC bytes equal to SOM, EOM or ESC are sent as
// ESC, byte ^ 0x20) and a CRC-16/CCITT-FALSE of id and data, big-endian, before EOM.
//
// Deframer: consumes the bytes a UART delivers and reassembles packets.
// - A SOM byte received without a framing error starts a packet (and restarts one in
//   progress: the thesis's only way to find a message start is its marker).
// - The next byte is the sender id; the data follow up to an EOM (without escaping an
//   EOM or SOM value inside the data therefore truncates or restarts the packet: the
//   thesis framing has no way around that, the escaping option does).
// - The packet is judged corrupt (delivered with corrupt = true) if any of its bytes had
//   a framing error, an escape sequence is invalid, or the CRC (if enabled) is wrong.
// - A body longer than max_body_bytes is abandoned silently; so is an EOM with no id.
// Framing errors outside a packet are ignored (appendix B relies on them there).

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "phy/bit_vector.hpp"
#include "phy/params.hpp"

namespace gremlins::phy {

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection.
std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

// The bytes of a packet as transmitted (preamble and sync included).
std::vector<std::uint8_t> encode_packet(const FramingParams& f, std::uint8_t sender,
                                        std::span<const std::uint8_t> data);

// 8N1 line cells of `bytes`, one cell per bit time, 10 per byte.
BitVector uart_line_bits(std::span<const std::uint8_t> bytes);
// The same into `out` (cleared first; its storage is kept).
void uart_line_bits_into(std::span<const std::uint8_t> bytes, BitVector& out);

// Index (in bytes) of the SOM of a packet made by encode_packet.
inline int som_index(const FramingParams& f) {
  return f.preamble_len + static_cast<int>(f.sync.size());
}

struct DeframedPacket {
  static constexpr int kCapacity = 256;
  std::uint8_t sender = 0;
  int length = 0;  // data bytes
  bool corrupt = false;
  std::array<std::uint8_t, kCapacity> data{};
};

class Deframer {
 public:
  explicit Deframer(const FramingParams* f) : f_(f) {}
  // Copies copy only the body bytes received so far (receivers copy their decoder state
  // for every speculative decode; the rest of the buffer is never read).
  Deframer(const Deframer& o) { *this = o; }
  Deframer& operator=(const Deframer& o) {
    f_ = o.f_;
    state_ = o.state_;
    escape_ = o.escape_;
    corrupt_ = o.corrupt_;
    len_ = o.len_;
    done_corrupt_ = o.done_corrupt_;
    std::copy_n(o.body_.begin(), len_, body_.begin());
    return *this;
  }

  // Feeds one byte; true when it completed a packet (then packet() returns it, until the
  // next push). Inline for what most bytes are, outside a packet (a UART's reading of
  // the noise between packets): anything but an SOM leaves an idle deframer as it is.
  bool push(std::uint8_t byte, bool framing_error) {
    // One test of both conditions (a noise byte's framing error is a coin toss).
    if (state_ == State::idle && (framing_error | (byte != f_->som))) return false;
    return push_byte(byte, framing_error);
  }
  DeframedPacket packet() const;
  void packet_into(DeframedPacket& out) const;
  bool in_packet() const { return state_ != State::idle; }
  // Fewest bytes that can complete a packet from this state (>= 1): an EOM once the body
  // holds an id and the CRC; idle, a SOM first. Escapes and restarts only add bytes.
  int bytes_to_complete() const {
    const int need = 1 + (f_->crc ? 2 : 0);  // body bytes before an EOM completes
    if (state_ == State::idle) return 1 + need + 1;
    return std::max(need - len_, 0) + 1;
  }
  void reset() { state_ = State::idle; }

 private:
  enum class State : std::uint8_t { idle, body };
  bool push_byte(std::uint8_t byte, bool framing_error);
  bool finish();

  const FramingParams* f_;
  State state_ = State::idle;
  bool escape_ = false;
  bool corrupt_ = false;
  int len_ = 0;  // body bytes so far (id first)
  bool done_corrupt_ = false;
  std::array<std::uint8_t, DeframedPacket::kCapacity + 4> body_{};
};

}  // namespace gremlins::phy
