#pragma once
// What a UART reads from an error-free stretch of one transmission, shared by every
// receiver of that transmission (UartParams::acquire_shortcut).
//
// Byte-level decoding (transceiver.hpp) starts once a receiver's UART has read a frame
// that began on the boundary of cell `locked` with no bit error from there on. From then
// on the frames it reads are fixed by the transmitted cells: each next frame starts at the
// next falling edge after the previous frame's stop cell and reads its 10 cells. Only the
// instants depend on the receiver: frame j starts at the first tick of its sample grid at
// or after that edge B_j, and since each frame start is a whole number of ticks after the
// previous one, st_j = B_j + ((st_0 - B_j) mod tick) in closed form (st_0: the lock
// frame's start). Nor does the deframer depend on the receiver once a SOM without a
// framing error has been read: it starts (or restarts) a packet, whatever came before.
//
// A CleanTail holds, per cell of such a SOM frame, the frames from it on and everything
// the deframer does from there on from that SOM: the packets it completes (with its state
// after each) and its state after the last frame. A receiver walks the few frames from its
// lock to that SOM itself (an idle deframer ignores them: only the counters move), then
// jumps from completion to completion; the counters, bytes, packets, their instants and
// the states left behind are those of feeding every byte
// (tests/phy/acquire_shortcut_test.cpp). A receiver whose deframer is inside a packet at
// the lock (noise read as a SOM) feeds every byte as before.

#include <cstdint>
#include <span>
#include <vector>

#include "phy/bit_vector.hpp"
#include "phy/framing.hpp"

namespace gremlins::phy {

struct CleanFrame {
  std::int64_t cell = 0;  // the start bit's cell (a falling edge)
  std::uint8_t value = 0;
  bool framing_error = false;  // stop cell 0
};

struct CleanTail {
  struct Completion {
    int index = 0;  // frame that completed the packet (an EOM)
    DeframedPacket packet;
    Deframer after;  // state after that frame
  };
  std::int64_t som_cell = 0;
  std::vector<CleanFrame> frames;       // frame 0: the SOM; then while a whole frame fits
  std::vector<int> errors_before;       // framing errors among frames [0, j), j <= size
  std::vector<Completion> completions;  // in order
  Deframer end;                         // state after the last frame

  explicit CleanTail(const FramingParams* f) : end(f) {}
  // Framing errors among frames [from, to).
  int errors(int from, int to) const {
    return errors_before[static_cast<std::size_t>(to)] -
           errors_before[static_cast<std::size_t>(from)];
  }
};

// The walk from a lock frame on cell `locked` to the first SOM frame without a framing
// error (som_cell < 0: none with a whole frame), with the frames before it.
struct CleanLock {
  std::int64_t locked = 0;
  std::int64_t som_cell = -1;
  std::uint64_t frames_before = 0;
  std::uint64_t errors_before = 0;
};
CleanLock find_clean_som(const BitVector& cells, std::int64_t locked, const FramingParams& f);

// The frame after the one that started on cell c (its start cell, value and stop bit), or
// false if no whole frame follows; `cells` is padded with one zero word.
bool next_clean_frame(const BitVector& cells, std::int64_t c, CleanFrame* next);

// The same from the bytes whose 8N1 cells (uart_line_bits) `cells` are, for a lock
// frame on a byte's first cell (locked a multiple of 10): the frames that follow it are
// the bytes that follow, none with a framing error, so no cell is scanned.
CleanLock find_clean_som_in_bytes(std::span<const std::uint8_t> wire, std::int64_t locked,
                                  const FramingParams& f);

// The tail from a SOM frame (no framing error) starting on cell som_cell of `cells`, into
// `out` (its framing replaced by f, its storage kept).
void build_clean_tail_into(CleanTail& out, const BitVector& cells, std::int64_t som_cell,
                           const FramingParams& f);
// The same from the bytes of `cells` (as above) for a SOM on a byte's first cell.
void build_clean_tail_from_bytes(CleanTail& out, std::span<const std::uint8_t> wire,
                                 std::int64_t som_cell, const FramingParams& f);

}  // namespace gremlins::phy
