#pragma once
// Kind "link": packet success rate of one transmitter -> one receiver link against
// distance (or SNR), slicer time constant and preamble length.
//
// Every point of the grid  (distances_m, or snr_db if distances_m is empty)
//                        x time_constants_s x preamble_lens
// is a fresh simulation: both radios power on, the transmitter sends `packets` packets of
// `data_bytes` payload, each `gap_s` after the previous one left the antenna (the
// receiver stays in rx, so its slicer relaxes toward the noise mean in the gaps), and the
// receiver's deliveries are compared with what was sent. Payloads: "random" (uniform
// bytes, but never SOM/EOM unless escaping is on), "zeros" or "ones" (worst cases for the
// slicer). Random numbers depend on (seed, run) only, so all points see the same payloads.
//
// Per point: ok (delivered intact), flagged (delivered, judged corrupt), undetected
// (delivered with wrong content, judged fine), lost, phantom (packets made of noise or
// wrong sender), success_rate = ok / packets, airtime_s per packet, bit error
// indicators (framing errors per packet).

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_link_experiment();

}  // namespace gremlins::sim
