#pragma once
// Predictions of the MAC's timing from slot airtimes (slot_timing.hpp), for comparison
// with measurements (docs/mac.md derives each):
//   frame period, full team of n members:  F = SlotTiming::frame_full(n)
//   dead follower (missed_polls = k): the leader removes it at the end of its k-th
//     unanswered poll; with a death uniform in the frame, latency ~ U((k-1) F, k F).
//   dead leader: followers time out missed_syncs * F + guard after the last sync, listen
//     listen_s + X sync slots, X = the least of n draws U{0..K-1},
//     K = max(claim_slots_min, claim_slots_per_member * n); with a death uniform in the
//     frame, latency ~ (missed_syncs F - U(0, F)) + guard + listen_s + X L(sync).

#include <cstdint>

#include "mac/params.hpp"
#include "mac/slot_timing.hpp"

namespace gremlins::sim {

struct LatencyPrediction {
  double min_s = 0, mean_s = 0, max_s = 0;
};

LatencyPrediction predict_follower_detection(const mac::SlotTiming& t, const mac::MacParams& p,
                                             std::int64_t members);
LatencyPrediction predict_leader_detection(const mac::SlotTiming& t, const mac::MacParams& p,
                                           std::int64_t members);

}  // namespace gremlins::sim
