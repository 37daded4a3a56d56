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
//     F in the deadline is the longest frame (SlotTiming::frame_longest), and so is the
//     frame the leader dies in at worst: min = fixed - F_longest (the first version took
//     F, the frame with one join slot, and a 1000-robot trial came in 2.1 s below it).
//   * sync_loss q > 0 (ar_tdma): each follower loses the dying leader's last sync with
//     probability q (the PHY's packet loss). Such a follower times out one frame early
//     and, being in the poll list, claims after listen_s + r sync slots (r its rank):
//     before rank 0 whenever r L(sync) < F, which always holds. The mean drops by
//     sum_r q (1 - q)^r (F - r L(sync)); the min becomes fixed - 2 F_longest. Traced at
//     N = 1000 (docs/mac.md): that, not a longer frame, was the 1000-robot shortfall.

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
                                           std::int64_t members, double sync_loss = 0);

// Probability that the election after a leader's death (n surviving members) has two
// claimants in the first claim slot. ar_tdma ranks the claims by the poll list: 0 (a
// tie needs two members that heard different lists). sync_assigned draws n claim slots
// U{0..K-1}: P(the minimum is shared) = sum_s [((K-s)/K)^n - ((K-s-1)/K)^n
// - n (1/K) ((K-s-1)/K)^(n-1)], about 0.12 for n = 49, K = 196 (not 1 - e^(-1/4), the
// chance that one given robot shares its slot).
double predict_claim_conflict(const MacParams& p, std::int64_t members);

}  // namespace gremlins::mac
