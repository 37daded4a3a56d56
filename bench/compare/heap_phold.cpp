// PHOLD on a bare std::priority_queue of 16-byte events: the floor for what any
// event kernel can do on this workload (no handlers, no cancellation, no allocation).
//
// Same model, draws and fingerprint as src/sim/experiments/phold.cpp with the settings
// of experiments/phold.json (16 events per LP, lookahead 0.1 s, mean delay 1 s,
// seed 1, run 0). Ties run FIFO: events are ordered by (time, insertion sequence).
//
// Usage: heap_phold LPS END_TIME_S QUANTUM_S
// Prints one JSON object: events, fingerprint, min/max events per LP, run_s, events_per_s.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <random>
#include <vector>

#include "des/random_streams.hpp"
#include "des/time.hpp"

namespace {

constexpr std::int64_t kEventsPerLp = 16;
constexpr double kLookaheadS = 0.1;
constexpr double kMeanDelayS = 1.0;
constexpr std::uint64_t kSeed = 1;
constexpr std::uint64_t kRun = 0;

struct Event {
  std::int64_t t_ns;
  std::uint32_t lp;
  std::uint32_t seq;
};
static_assert(sizeof(Event) == 16);

// priority_queue is a max-heap: "less" means "runs later".
struct Later {
  bool operator()(const Event& a, const Event& b) const {
    return a.t_ns != b.t_ns ? a.t_ns > b.t_ns : a.seq > b.seq;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s LPS END_TIME_S QUANTUM_S\n", argv[0]);
    return 2;
  }
  const std::uint64_t lps = std::strtoull(argv[1], nullptr, 10);
  const std::int64_t end_ns = std::llround(std::strtod(argv[2], nullptr) * 1e9);
  const std::int64_t quantum_ns = std::llround(std::strtod(argv[3], nullptr) * 1e9);
  const std::int64_t lookahead_ns = std::llround(kLookaheadS * 1e9);

  std::mt19937_64 rng(gremlins::des::RandomStreams(kSeed, kRun).key("phold"));
  std::exponential_distribution<double> delay(1.0 / kMeanDelayS);
  std::uniform_int_distribution<std::uint64_t> dest(0, lps - 1);
  const auto quantize = [quantum_ns](std::int64_t ns) {
    return quantum_ns > 0 ? (ns + quantum_ns - 1) / quantum_ns * quantum_ns : ns;
  };

  std::vector<std::uint64_t> counts(lps, 0);
  std::uint64_t fingerprint = 0;
  std::uint64_t events = 0;
  std::uint32_t seq = 0;
  std::vector<Event> storage;
  storage.reserve(lps * kEventsPerLp);
  std::priority_queue<Event, std::vector<Event>, Later> queue(Later{}, std::move(storage));

  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t lp = 0; lp < lps; ++lp) {
    for (std::int64_t k = 0; k < kEventsPerLp; ++k) {
      queue.push({quantize(gremlins::des::round_half_away(delay(rng) * 1e9)),
                  static_cast<std::uint32_t>(lp), seq++});
    }
  }
  while (!queue.empty() && queue.top().t_ns <= end_ns) {
    const Event e = queue.top();
    queue.pop();
    ++events;
    ++counts[e.lp];
    fingerprint = gremlins::des::detail::splitmix64(
        fingerprint ^ (static_cast<std::uint64_t>(e.t_ns) * 1000003u + e.lp));
    const auto to = static_cast<std::uint32_t>(dest(rng));
    const std::int64_t inc =
        quantize(lookahead_ns + gremlins::des::round_half_away(delay(rng) * 1e9));
    queue.push({e.t_ns + inc, to, seq++});
  }
  const auto t1 = std::chrono::steady_clock::now();

  const double run_s = std::chrono::duration<double>(t1 - t0).count();
  const auto [mn, mx] = std::minmax_element(counts.begin(), counts.end());
  std::printf(
      "{\"events\": %llu, \"fingerprint\": \"0x%016llx\", \"min_lp_events\": %llu, "
      "\"max_lp_events\": %llu, \"run_s\": %.9f, \"events_per_s\": %.1f}\n",
      static_cast<unsigned long long>(events), static_cast<unsigned long long>(fingerprint),
      static_cast<unsigned long long>(*mn), static_cast<unsigned long long>(*mx), run_s,
      static_cast<double>(events) / run_s);
  return 0;
}
