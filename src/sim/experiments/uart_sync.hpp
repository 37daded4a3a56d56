#pragma once
// Kind "uart-sync": byte alignment of the receiving UART by the preamble and sync bytes
// (thesis appendix B, table B.1; model in phy/sync_analysis.hpp).
//
// metrics.states: for each misalignment state k = 0, 2, 4, 6, 8 the receiver can wake
//   into during the preamble: {"offset_bits", "aligned" (SOM framed correctly),
//   "framing_errors", "fe_in_sync_byte" (1-based sync bytes whose frame held the stop bit
//   of a framing error), "bytes" (all bytes the UART delivered), "thesis_state" and
//   "thesis_state_per_byte" (table B.1 numbering, see phy::thesis_state)}; ideal slicer.
// metrics.wake_cells: for every preamble cell, where a wake in its middle lands.
// metrics.rc: the configured sync bytes through the RC slicer at snr_db (lower bound on
//   alignment, see rc_sync_quality).
// Search mode ("search": {"max_len": L}): metrics.sequences lists every sync sequence of
//   1..L bytes that aligns all five states with the ideal slicer (up to list_limit of
//   them; metrics.sequence_counts has the totals per length), metrics.sequences_rc those
//   among them whose rc p_all_correct >= rc_min_success.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_uart_sync_experiment();

}  // namespace gremlins::sim
