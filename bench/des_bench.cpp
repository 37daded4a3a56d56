// Micro-benchmarks of the event kernel's three hot operations at several queue sizes:
// schedule (insert into a queue holding `n` events), cancel (tombstone a pending event)
// and dispatch (pop + invoke + reschedule, the classic "hold" model).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "des/simulator.hpp"

namespace {

using gremlins::des::EventId;
using gremlins::des::Simulator;
using gremlins::des::Time;

void fill(Simulator& sim, std::int64_t n, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::int64_t> t(0, 1'000'000'000);
  for (std::int64_t i = 0; i < n; ++i) sim.schedule(Time::ns(t(rng)), [] {});
}

// Schedule into a queue of n pending events; the batch is drained (untimed) to keep n steady.
void BM_Schedule(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  std::mt19937_64 rng(1);
  Simulator sim;
  fill(sim, n, rng);
  std::uniform_int_distribution<std::int64_t> t(0, 1'000'000'000);
  constexpr int kBatch = 1024;
  std::vector<EventId> ids(kBatch);
  for (auto _ : state) {
    for (int i = 0; i < kBatch; ++i) ids[i] = sim.schedule(Time::ns(t(rng)), [] {});
    state.PauseTiming();
    for (const auto& id : ids) sim.cancel(id);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_Schedule)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);

// Cancel pending events in a queue of n.
void BM_Cancel(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  std::mt19937_64 rng(2);
  Simulator sim;
  fill(sim, n, rng);
  std::uniform_int_distribution<std::int64_t> t(0, 1'000'000'000);
  constexpr int kBatch = 1024;
  std::vector<EventId> ids(kBatch);
  for (auto _ : state) {
    state.PauseTiming();
    for (int i = 0; i < kBatch; ++i) ids[i] = sim.schedule(Time::ns(t(rng)), [] {});
    state.ResumeTiming();
    for (const auto& id : ids) benchmark::DoNotOptimize(sim.cancel(id));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_Cancel)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);

// Hold model: n events circulate; each dispatch reschedules itself at a random delay.
struct Hold {
  Simulator sim;
  std::mt19937_64 rng{3};
  std::exponential_distribution<double> delay{1.0};
  void fire() {
    sim.schedule(Time::ns(static_cast<std::int64_t>(delay(rng) * 1e9)), [this] { fire(); });
  }
};

void BM_Dispatch(benchmark::State& state) {
  Hold h;
  for (std::int64_t i = 0; i < state.range(0); ++i) h.fire();
  for (auto _ : state) benchmark::DoNotOptimize(h.sim.step());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Dispatch)->Arg(1 << 10)->Arg(1 << 14)->Arg(1 << 18);

// Dispatch when every event of a batch shares one timestamp (TDMA slot edges).
void BM_DispatchTies(benchmark::State& state) {
  Simulator sim;
  const std::int64_t n = state.range(0);
  struct Tick {
    Simulator* sim;
    void operator()() const { sim->schedule(Time::ms(1), Tick{sim}); }
  };
  for (std::int64_t i = 0; i < n; ++i) sim.schedule(Time::ms(1), Tick{&sim});
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DispatchTies)->Arg(1 << 10)->Arg(1 << 14);

}  // namespace

BENCHMARK_MAIN();
