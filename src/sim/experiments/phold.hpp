#pragma once
// Kind "phold": the PHOLD synthetic benchmark of the event kernel (Fujimoto 1990).
//
// `lps` logical processes start with `events_per_lp` events each at Exp(mean) times.
// Each event counts itself, picks a destination LP uniformly and schedules one event
// there at now + lookahead + Exp(mean). With quantum > 0 every increment (and every
// initial time) is rounded up to a whole multiple of the quantum, so thousands of events
// share each timestamp, as at TDMA slot edges. Events with time <= end_time run.
//
// The draws use one std::mt19937_64 (the "phold" stream), std::exponential_distribution
// and std::uniform_int_distribution, in the order (initial: lp-major, then per event:
// destination, then delay), and increments are converted to ns exactly as
//   inc_ns = round(lookahead_s * 1e9) + llround(x * 1e9) (des::round_half_away, an inline
//   llround), then rounded up to the quantum,
// so that the comparison programs in bench/compare process the identical event sequence;
// metrics.fingerprint (a hash of every (time, lp) in execution order) checks that.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

struct PholdConfig {
  std::int64_t lps = 1000;
  std::int64_t events_per_lp = 16;
  double lookahead_s = 0.1;
  double mean_delay_s = 1.0;
  double end_time_s = 200.0;
  double quantum_s = 0.0;
};

struct PholdOutcome {
  std::uint64_t events = 0;
  std::uint64_t fingerprint = 0;
  std::uint64_t pending_at_end = 0;
  std::uint64_t min_lp_events = 0;
  std::uint64_t max_lp_events = 0;
  double wall_s = 0;
};

// Runs PHOLD on the kernel; engine_seed seeds the std::mt19937_64.
PholdOutcome run_phold(const PholdConfig& cfg, std::uint64_t engine_seed);

std::unique_ptr<ExperimentKind> make_phold_experiment();

}  // namespace gremlins::sim
