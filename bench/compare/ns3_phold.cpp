// PHOLD on ns3::Simulator (ns-3 3.37) with a scheduler chosen on the command line.
//
// Same model, draws and fingerprint as src/sim/experiments/phold.cpp with the settings
// of experiments/phold.json (16 events per LP, lookahead 0.1 s, mean delay 1 s,
// seed 1, run 0). ns-3 orders equal timestamps by event uid (insertion order), so ties
// run FIFO as in our kernel.
//
// Usage: ns3_phold SCHEDULER LPS END_TIME_S QUANTUM_S
//   SCHEDULER: MapScheduler (the ns-3 default), HeapScheduler, CalendarScheduler,
//   PriorityQueueScheduler or ListScheduler (an "ns3::" prefix is optional).
// Prints one JSON object: events, fingerprint, min/max events per LP, run_s, events_per_s.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "des/random_streams.hpp"
#include "des/time.hpp"
// Not ns3/core-module.h: its singleton.h does not compile as C++20 in ns-3 3.37.
#include "ns3/nstime.h"
#include "ns3/object-factory.h"
#include "ns3/simulator.h"

namespace {

constexpr std::int64_t kEventsPerLp = 16;
constexpr double kLookaheadS = 0.1;
constexpr double kMeanDelayS = 1.0;
constexpr std::uint64_t kSeed = 1;
constexpr std::uint64_t kRun = 0;

class Phold {
 public:
  Phold(std::uint64_t lps, std::int64_t quantum_ns)
      : rng_(gremlins::des::RandomStreams(kSeed, kRun).key("phold")),
        delay_(1.0 / kMeanDelayS),
        dest_(0, lps - 1),
        lookahead_ns_(std::llround(kLookaheadS * 1e9)),
        quantum_ns_(quantum_ns),
        counts_(lps, 0) {}

  void Start() {
    for (std::uint64_t lp = 0; lp < counts_.size(); ++lp) {
      for (std::int64_t k = 0; k < kEventsPerLp; ++k) {
        const std::int64_t t = Quantize(gremlins::des::round_half_away(delay_(rng_) * 1e9));
        ns3::Simulator::Schedule(ns3::NanoSeconds(t), &Phold::Handle, this, lp);
      }
    }
  }

  const std::vector<std::uint64_t>& counts() const { return counts_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  std::int64_t Quantize(std::int64_t ns) const {
    return quantum_ns_ > 0 ? (ns + quantum_ns_ - 1) / quantum_ns_ * quantum_ns_ : ns;
  }

  void Handle(std::uint64_t lp) {
    ++events_;
    ++counts_[lp];
    const auto now_ns = static_cast<std::uint64_t>(ns3::Simulator::Now().GetNanoSeconds());
    fingerprint_ = gremlins::des::detail::splitmix64(fingerprint_ ^ (now_ns * 1000003u + lp));
    const std::uint64_t to = dest_(rng_);
    const std::int64_t inc =
        Quantize(lookahead_ns_ + gremlins::des::round_half_away(delay_(rng_) * 1e9));
    ns3::Simulator::Schedule(ns3::NanoSeconds(inc), &Phold::Handle, this, to);
  }

  std::mt19937_64 rng_;
  std::exponential_distribution<double> delay_;
  std::uniform_int_distribution<std::uint64_t> dest_;
  std::int64_t lookahead_ns_;
  std::int64_t quantum_ns_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t events_ = 0;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s SCHEDULER LPS END_TIME_S QUANTUM_S\n", argv[0]);
    return 2;
  }
  std::string scheduler = argv[1];
  if (scheduler.find("::") == std::string::npos) scheduler = "ns3::" + scheduler;
  const std::uint64_t lps = std::strtoull(argv[2], nullptr, 10);
  const std::int64_t end_ns = std::llround(std::strtod(argv[3], nullptr) * 1e9);
  const std::int64_t quantum_ns = std::llround(std::strtod(argv[4], nullptr) * 1e9);

  ns3::ObjectFactory factory;
  factory.SetTypeId(scheduler);
  ns3::Simulator::SetScheduler(factory);
  Phold model(lps, quantum_ns);

  const auto t0 = std::chrono::steady_clock::now();
  // Scheduled first, so it precedes every model event at end_ns + 1: events at
  // time <= end_ns run, none after.
  ns3::Simulator::Stop(ns3::NanoSeconds(end_ns + 1));
  model.Start();
  ns3::Simulator::Run();
  const auto t1 = std::chrono::steady_clock::now();
  ns3::Simulator::Destroy();

  const double run_s = std::chrono::duration<double>(t1 - t0).count();
  const auto [mn, mx] = std::minmax_element(model.counts().begin(), model.counts().end());
  std::printf(
      "{\"events\": %llu, \"fingerprint\": \"0x%016llx\", \"min_lp_events\": %llu, "
      "\"max_lp_events\": %llu, \"run_s\": %.9f, \"events_per_s\": %.1f}\n",
      static_cast<unsigned long long>(model.events()),
      static_cast<unsigned long long>(model.fingerprint()), static_cast<unsigned long long>(*mn),
      static_cast<unsigned long long>(*mx), run_s, static_cast<double>(model.events()) / run_s);
  return 0;
}
