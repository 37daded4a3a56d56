#pragma once
// Byte alignment of the receiving UART during the preamble and sync bytes (thesis
// appendix B, table B.1, figure B.1).
//
// A receiver whose line comes alive during the preamble locks its UART onto some 0 cell
// of the 0x55 frames (start 0, data 1010 1010, stop 1 = an alternating line). It is then
// "shifted by k bit periods" (k = 0, 2, 4, 6, 8; odd k would take a 1 as start bit, which
// a falling-edge detector never does). The sync bytes are meant to turn every k into
// k = 0 through framing errors before the SOM arrives.
//
// Here the ideal slicer is assumed (the line is exactly the transmitted cells), the
// transmitter and receiver clocks are as given, and the line before the packet is idle
// high. State k is entered by waking the UART in the middle of cell k-1 of the first
// preamble frame (k = 0: half a cell before the packet). A wake is "aligned" if the UART
// frames the SOM byte itself: one of its bytes starts within one sample tick of the SOM's
// start bit and has no framing error.

#include <cstdint>
#include <span>
#include <vector>

#include "phy/framing.hpp"
#include "phy/line.hpp"
#include "phy/params.hpp"

namespace gremlins::phy {

struct WakeResult {
  Ps wake_ps = 0;
  int state = -1;  // k of the first start bit the UART took, in bits mod 10 (-1: none)
  bool aligned = false;
  int framing_errors = 0;
  // 1-based indices of the sync bytes in whose frame a framing error's stop bit fell.
  std::vector<int> fe_in_sync_byte;
  std::vector<std::uint8_t> bytes;  // every byte the UART delivered, in order
  std::vector<int> start_cells;     // line cell of each byte's start bit
};

// Table B.1's state number for shift k: the thesis's "shifted by s bit periods" matches
// this model's framing-error pattern exactly when s = (10 - k) mod 10, i.e. a UART that
// takes cell k of a frame as its start bit is s bits *early* for the next frame
// (docs/phy.md). k = 0 -> 1, 8 -> 2, 6 -> 3, 4 -> 4, 2 -> 5.
inline int thesis_state(int k) {
  return k == 0 ? 1 : 1 + (10 - k) / 2;
}

struct SyncLine {
  std::vector<std::uint8_t> wire;  // packet bytes
  int som = 0;                     // index of the SOM byte in wire
  int sync_begin = 0;              // index of the first sync byte
  int sync_len = 0;
  Ps cell_ps = 0;
  Ps tick_ps = 0;
};

SyncLine make_sync_line(const FramingParams& f, std::span<const std::uint8_t> data,
                        double bit_rate_bps, double clock_offset_ppm);

// Decodes the whole packet from a wake at wake_ps (relative to the packet's first cell).
WakeResult decode_from_wake(const SyncLine& line, Ps wake_ps);

// Wake instant that puts the UART in misalignment state k (k even, 0..8).
Ps state_wake_ps(const SyncLine& line, int k);

// True if every state k = 0, 2, 4, 6, 8 is aligned by the SOM.
bool aligns_all_states(const SyncLine& line);

// The RC slicer's view of the sync bytes: with the slicer discharged (threshold 0) when
// the carrier appears at the packet's first cell, the probability that every cell from
// the first sync cell to the SOM's stop bit is read correctly at noise level sigma, and
// the smallest decision margin there (units of the carrier level). All-correct implies
// the ideal-slicer outcome, so p_all_correct is a lower bound on alignment.
struct RcSyncQuality {
  double p_all_correct = 1;
  double min_margin = 0.5;
};
RcSyncQuality rc_sync_quality(const SyncLine& line, const SlicerParams& slicer, double sigma);

}  // namespace gremlins::phy
