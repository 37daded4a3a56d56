#include "sim/experiments/phold.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"

namespace gremlins::sim {

namespace {

class PholdModel {
 public:
  PholdModel(const PholdConfig& cfg, std::uint64_t engine_seed)
      : rng_(engine_seed),
        delay_(1.0 / cfg.mean_delay_s),
        dest_(0, static_cast<std::uint64_t>(cfg.lps - 1)),
        lookahead_ns_(std::llround(cfg.lookahead_s * 1e9)),
        quantum_ns_(std::llround(cfg.quantum_s * 1e9)),
        counts_(static_cast<std::size_t>(cfg.lps), 0) {}

  void start(std::int64_t events_per_lp) {
    for (std::uint64_t lp = 0; lp < counts_.size(); ++lp) {
      for (std::int64_t k = 0; k < events_per_lp; ++k) {
        const auto t = des::Time::ns(quantize(des::round_half_away(delay_(rng_) * 1e9)));
        sim_.schedule_at(t, [this, lp] { handle(lp); });
      }
    }
  }

  des::Simulator& sim() { return sim_; }
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  std::int64_t quantize(std::int64_t ns) const {
    return quantum_ns_ > 0 ? (ns + quantum_ns_ - 1) / quantum_ns_ * quantum_ns_ : ns;
  }

  void handle(std::uint64_t lp) {
    ++counts_[lp];
    fingerprint_ = des::detail::splitmix64(
        fingerprint_ ^ (static_cast<std::uint64_t>(sim_.now().count_ns()) * 1000003u + lp));
    const std::uint64_t to = dest_(rng_);
    const std::int64_t inc = quantize(lookahead_ns_ + des::round_half_away(delay_(rng_) * 1e9));
    sim_.schedule(des::Time::ns(inc), [this, to] { handle(to); });
  }

  des::Simulator sim_;
  std::mt19937_64 rng_;
  std::exponential_distribution<double> delay_;
  std::uniform_int_distribution<std::uint64_t> dest_;
  std::int64_t lookahead_ns_;
  std::int64_t quantum_ns_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t fingerprint_ = 0;
};

std::string hex64(std::uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

class PholdExperiment final : public TypedExperiment<PholdConfig> {
 public:
  std::string name() const override { return "phold"; }
  std::string summary() const override {
    return "PHOLD synthetic benchmark of the event kernel (events per second)";
  }

 protected:
  const Schema<PholdConfig>& schema() const override {
    static const Schema<PholdConfig> s = [] {
      Schema<PholdConfig> s;
      s.integer("lps", &PholdConfig::lps, std::int64_t{1000}, std::int64_t{1},
                std::int64_t{100'000'000}, "1", "number of logical processes");
      s.integer("events_per_lp", &PholdConfig::events_per_lp, std::int64_t{16}, std::int64_t{1},
                std::int64_t{1'000'000}, "1", "initial events per logical process");
      // An increment is lookahead + up to ~37 means (the largest exponential draw of a
      // 53-bit uniform): 1e6 s each keeps now + increment inside des::Time's int64 ns.
      s.number("lookahead_s", &PholdConfig::lookahead_s, 0.1, Bounds::between(0, 1.0e6), "s",
               "fixed part of every increment");
      s.number("mean_delay_s", &PholdConfig::mean_delay_s, 1.0, Bounds{0, 1.0e6, true, false}, "s",
               "mean of the exponential part of every increment (and of the initial times)");
      s.number("end_time_s", &PholdConfig::end_time_s, 200.0, Bounds::between(0, kMaxTimeS), "s",
               "events with time <= end_time run; the default gives about 2.9 million "
               "events at the default lps");
      s.number("quantum_s", &PholdConfig::quantum_s, 0.0, Bounds::between(0, 1.0e6), "s",
               "if > 0, increments are rounded up to whole multiples of it (tie-heavy variant)");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const PholdConfig& cfg, const RunContext& ctx) const override {
    const des::RandomStreams streams(ctx.seed, ctx.run);
    const PholdOutcome o = run_phold(cfg, streams.key("phold"));
    RunResult r;
    r.metrics["events"] = o.events;
    r.metrics["fingerprint"] = hex64(o.fingerprint);
    r.metrics["pending_at_end"] = o.pending_at_end;
    r.metrics["min_lp_events"] = o.min_lp_events;
    r.metrics["max_lp_events"] = o.max_lp_events;
    r.metrics["events_per_simulated_s"] = static_cast<double>(o.events) / cfg.end_time_s;
    r.timing["run_s"] = o.wall_s;
    r.timing["events_per_s"] = o.wall_s > 0 ? static_cast<double>(o.events) / o.wall_s : 0.0;
    r.timing["real_time_factor"] = o.wall_s > 0 ? cfg.end_time_s / o.wall_s : 0.0;
    return r;
  }
};

}  // namespace

PholdOutcome run_phold(const PholdConfig& cfg, std::uint64_t engine_seed) {
  PholdModel model(cfg, engine_seed);
  const auto t0 = std::chrono::steady_clock::now();
  model.start(cfg.events_per_lp);
  model.sim().run_until(des::Time::from_seconds(cfg.end_time_s));
  const auto t1 = std::chrono::steady_clock::now();
  PholdOutcome o;
  o.wall_s = std::chrono::duration<double>(t1 - t0).count();
  o.events = model.sim().stats().executed;
  o.fingerprint = model.fingerprint();
  o.pending_at_end = model.sim().pending();
  const auto [mn, mx] = std::minmax_element(model.counts().begin(), model.counts().end());
  o.min_lp_events = *mn;
  o.max_lp_events = *mx;
  return o;
}

std::unique_ptr<ExperimentKind> make_phold_experiment() {
  return std::make_unique<PholdExperiment>();
}

}  // namespace gremlins::sim
