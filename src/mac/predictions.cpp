#include "mac/predictions.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::mac {

LatencyPrediction predict_follower_detection(const SlotTiming& t, const MacParams& p,
                                             std::int64_t members) {
  const double f = t.frame_full(members).to_seconds();
  const double k = p.missed_polls;
  return {(k - 1) * f, (k - 0.5) * f, k * f};
}

LatencyPrediction predict_leader_detection(const SlotTiming& t, const MacParams& p,
                                           std::int64_t members, double sync_loss) {
  const double f = t.frame_full(members).to_seconds();
  const double longest = t.frame_longest(members).to_seconds();
  const double fixed = p.missed_syncs * longest + t.guard.to_seconds() + p.listen_s;
  const double slot = t.sync.to_seconds();
  if (p.schedule == Schedule::ar_tdma) {
    // The death falls up to one (longest) frame after the last sync.
    LatencyPrediction r{fixed - longest, fixed - f / 2, fixed};
    const double q = std::clamp(sync_loss, 0.0, 1.0);
    if (q <= 0 || members < 1) return r;
    // Followers that lost the last sync time out one frame early; the first of them in
    // the poll list (rank r, P(r) = q (1 - q)^r) claims after listen_s + r sync slots:
    // E[latency] = fixed - F/2 - sum_r P(r) (F - r L(sync)) (r L(sync) < F: the poll list
    // is shorter than F / L(sync)).
    double gain = 0;
    for (std::int64_t k = 0; k < members; ++k)
      gain += q * std::pow(1 - q, static_cast<double>(k)) *
              std::max(0.0, f - static_cast<double>(k) * slot);
    r.mean_s -= gain;
    r.min_s = fixed - 2 * longest;  // rank 0 lost the sync; death at the end of the frame
    return r;
  }
  const std::int64_t k = std::max<std::int64_t>(
      p.claim_slots_min, static_cast<std::int64_t>(p.claim_slots_per_member) * members);
  // E[min of n draws U{0..K-1}] = sum_{j=1}^{K-1} ((K - j) / K)^n
  double e_min = 0;
  const double n = static_cast<double>(std::max<std::int64_t>(members, 1));
  for (std::int64_t j = 1; j < k; ++j)
    e_min += std::pow(static_cast<double>(k - j) / static_cast<double>(k), n);
  return {fixed - longest, fixed - f / 2 + e_min * slot, fixed + static_cast<double>(k - 1) * slot};
}

double predict_claim_conflict(const MacParams& p, std::int64_t members) {
  if (p.schedule == Schedule::ar_tdma || members < 2) return 0.0;
  const std::int64_t k = std::max<std::int64_t>(
      p.claim_slots_min, static_cast<std::int64_t>(p.claim_slots_per_member) * members);
  const double n = static_cast<double>(members);
  const double kd = static_cast<double>(k);
  double pr = 0;
  for (std::int64_t s = 0; s < k; ++s) {
    const double a = static_cast<double>(k - s) / kd, b = static_cast<double>(k - s - 1) / kd;
    pr += std::pow(a, n) - std::pow(b, n) - n / kd * std::pow(b, n - 1);
  }
  return pr;
}

}  // namespace gremlins::mac
