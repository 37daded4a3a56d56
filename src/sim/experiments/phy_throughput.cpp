#include "sim/experiments/phy_throughput.hpp"

#include <cmath>
#include <numbers>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/channel.hpp"
#include "phy/path_loss.hpp"
#include "phy/transceiver.hpp"
#include "sim/experiments/phy_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

struct ThroughputConfig {
  phy::PhyParams phy;
  std::int64_t receivers = 100;
  double duration_s = 10;
  double snr_db = 20;
  std::int64_t data_bytes = 8;
};

class PhyThroughputExperiment final : public TypedExperiment<ThroughputConfig> {
 public:
  std::string name() const override { return "phy-throughput"; }
  std::string summary() const override {
    return "PHY benchmark: one sender, N receivers, back-to-back packets (real-time factor)";
  }

 protected:
  const Schema<ThroughputConfig>& schema() const override {
    static const Schema<ThroughputConfig> s = [] {
      Schema<ThroughputConfig> s;
      s.group("phy", &ThroughputConfig::phy, phy_schema(), "PHY parameters");
      s.integer("receivers", &ThroughputConfig::receivers, std::int64_t{100}, std::int64_t{1},
                std::int64_t{100'000}, "1", "number of receivers");
      s.number("duration_s", &ThroughputConfig::duration_s, 10.0, Bounds::between(0, 1e6), "s",
               "simulated time");
      s.number("snr_db", &ThroughputConfig::snr_db, 20.0, Bounds::between(-20, 300), "dB",
               "SNR at every receiver");
      s.integer("data_bytes", &ThroughputConfig::data_bytes, std::int64_t{8}, std::int64_t{0},
                std::int64_t{200}, "1", "payload bytes per packet");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const ThroughputConfig& cfg, const RunContext& ctx) const override {
    des::Simulator sim;
    const des::RandomStreams streams(ctx.seed, ctx.run);
    phy::Channel ch(sim, cfg.phy, streams);
    auto& tx = ch.add_transceiver({0, 0});
    const double d = phy::distance_for_snr_db(cfg.phy.radio, cfg.snr_db);
    const auto n = static_cast<std::size_t>(cfg.receivers);
    std::vector<phy::Transceiver*> rx;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
      rx.push_back(&ch.add_transceiver({d * std::cos(a), d * std::sin(a)}));
    }
    des::Engine rng = streams.stream("phy-throughput/payload");
    const auto& f = cfg.phy.framing;
    std::vector<std::uint8_t> current;
    std::uint64_t sent = 0, ok = 0, corrupt = 0, other = 0;
    auto next = [&] {
      current.resize(static_cast<std::size_t>(cfg.data_bytes));
      for (auto& b : current) {
        do {
          b = static_cast<std::uint8_t>(rng() >> 56);
        } while (!f.escaping && (b == f.som || b == f.eom));
      }
      ++sent;
      tx.send(current);
    };
    for (auto* r : rx) {
      r->on_receive([&](const phy::ReceivedPacket& p) {
        if (p.corrupt) {
          ++corrupt;
        } else if (p.sender == tx.address() && p.data == current) {
          ++ok;
        } else {
          ++other;
        }
      });
    }
    tx.on_sent([&] { next(); });
    const RunTimer timer;
    tx.power_on();
    for (auto* r : rx) r->power_on();
    sim.schedule(des::Time::ms(5), [&] { next(); });
    sim.run_until(des::Time::from_seconds(cfg.duration_s));
    const Elapsed elapsed = timer.elapsed();
    const double wall = elapsed.wall_s;
    std::uint64_t bytes = 0, fe = 0, redecodes = 0;
    for (auto* r : rx) {
      bytes += r->stats().bytes;
      fe += r->stats().framing_errors;
      redecodes += r->stats().redecodes;
    }
    RunResult out;
    out.metrics["distance_m"] = d;
    out.metrics["packets_sent"] = sent;
    out.metrics["deliveries_ok"] = ok;
    out.metrics["deliveries_corrupt"] = corrupt;
    out.metrics["deliveries_other"] = other;
    out.metrics["success_rate"] =
        sent > 0 ? static_cast<double>(ok) / static_cast<double>(sent * n) : 0.0;
    out.metrics["uart_bytes"] = bytes;
    out.metrics["framing_errors"] = fe;
    out.metrics["redecodes"] = redecodes;
    out.metrics["kernel_events"] = sim.stats().executed;
    report_clock(out.timing, elapsed, cfg.duration_s);
    out.timing["receiver_bits_per_s"] =
        wall > 0 ? cfg.duration_s * cfg.phy.radio.bit_rate_bps * static_cast<double>(n) / wall
                 : 0.0;
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_phy_throughput_experiment() {
  return std::make_unique<PhyThroughputExperiment>();
}

}  // namespace gremlins::sim
