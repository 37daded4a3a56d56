#pragma once
// Predictions of the MAC's timing from slot airtimes (slot_timing.hpp), for comparison
// with measurements (docs/mac.md derives each):
//   frame period, full team of n members:  F = SlotTiming::frame_full(n)
//   dead follower (missed_polls = k): the leader removes it at the end of its k-th
//     unanswered poll; with a death uniform in the frame, latency ~ U((k-1) F, k F).
//   dead leader: followers time out missed_syncs * F + guard after the last sync, listen
//     listen_s + X sync slots, X = the least of n draws U{0..K-1},
//     K = max(claim_slots_min, claim_slots_per_member * n); with a death uniform in the
//     frame, latency ~ (missed_syncs F - U(0, F)) + guard + listen_s + X L(sync); with
//     ranked claims (ar_tdma) X = 0: the first member of the poll list claims.
//     F in the deadline is the longest frame (join_slots_max join slots).

#include <cstdint>

#include "mac/params.hpp"
#include "mac/slot_timing.hpp"

namespace gremlins::mac {

struct LatencyPrediction {
  double min_s = 0, mean_s = 0, max_s = 0;
};

LatencyPrediction predict_follower_detection(const SlotTiming& t, const MacParams& p,
                                             std::int64_t members);
LatencyPrediction predict_leader_detection(const SlotTiming& t, const MacParams& p,
                                           std::int64_t members);

// Probability that the election after a leader's death (n surviving members) has two
// claimants in the first claim slot. ar_tdma ranks the claims by the poll list: 0 (a
// tie needs two members that heard different lists). sync_assigned draws n claim slots
// U{0..K-1}: P(the minimum is shared) = sum_s [((K-s)/K)^n - ((K-s-1)/K)^n
// - n (1/K) ((K-s-1)/K)^(n-1)], about 0.12 for n = 49, K = 196 (not 1 - e^(-1/4), the
// chance that one given robot shares its slot).
double predict_claim_conflict(const MacParams& p, std::int64_t members);

}  // namespace gremlins::mac
