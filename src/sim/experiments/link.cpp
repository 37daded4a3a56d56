#include "sim/experiments/link.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/channel.hpp"
#include "phy/framing.hpp"
#include "phy/path_loss.hpp"
#include "phy/transceiver.hpp"
#include "sim/experiments/phy_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

struct LinkConfig {
  phy::PhyParams phy;
  std::vector<double> distances_m;
  std::vector<double> snr_db = {8, 11, 14, 17, 20, 25, 30};
  std::vector<double> time_constants_s = {0.004};
  std::vector<double> preamble_lens = {5};
  std::int64_t packets = 500;
  std::int64_t data_bytes = 8;
  std::string payload = "random";
  double gap_s = 0.02;
};

struct PointResult {
  std::uint64_t ok = 0, flagged = 0, undetected = 0, phantom = 0, framing_errors = 0;
  double airtime_s = 0;
  double sim_s = 0;
};

std::vector<std::uint8_t> payload(const LinkConfig& cfg, des::Engine& rng) {
  std::vector<std::uint8_t> d(static_cast<std::size_t>(cfg.data_bytes));
  const auto& f = cfg.phy.framing;
  for (auto& b : d) {
    if (cfg.payload == "zeros") {
      b = 0x00;
    } else if (cfg.payload == "ones") {
      b = 0xFF;
    } else {
      do {
        b = static_cast<std::uint8_t>(rng() >> 56);
      } while (!f.escaping && (b == f.som || b == f.eom));
    }
  }
  return d;
}

PointResult run_point(const LinkConfig& cfg, const phy::PhyParams& p, double distance,
                      const RunContext& ctx) {
  des::Simulator sim;
  const des::RandomStreams streams(ctx.seed, ctx.run);
  phy::Channel ch(sim, p, streams);
  auto& tx = ch.add_transceiver({0, 0});
  auto& rx = ch.add_transceiver({distance, 0});
  des::Engine rng = streams.stream("link/payload");
  std::vector<std::vector<std::uint8_t>> sent;
  std::vector<bool> matched;
  PointResult res;
  rx.on_receive([&](const phy::ReceivedPacket& r) {
    const bool ours = r.sender == tx.address() && !sent.empty();
    if (!ours) {
      ++res.phantom;
      return;
    }
    const std::size_t k = sent.size() - 1;
    if (r.corrupt) {
      ++res.flagged;
    } else if (r.data == sent[k] && !matched[k]) {
      matched[k] = true;
      ++res.ok;
    } else {
      ++res.undetected;
    }
  });
  auto send_next = [&] {
    sent.push_back(payload(cfg, rng));
    matched.push_back(false);
    const auto wire = phy::encode_packet(p.framing, tx.address(), sent.back());
    res.airtime_s += static_cast<double>(wire.size() * 10) / p.radio.bit_rate_bps;
    tx.send(sent.back());
  };
  tx.on_sent([&] {
    if (static_cast<std::int64_t>(sent.size()) < cfg.packets)
      sim.schedule(des::Time::from_seconds(cfg.gap_s), [&] { send_next(); });
  });
  tx.power_on();
  rx.power_on();
  sim.schedule(des::Time::ms(20), [&] { send_next(); });
  // Run until the last packet has been sent and the receiver had time to deliver it.
  while (static_cast<std::int64_t>(sent.size()) < cfg.packets || tx.state() != phy::RadioState::rx)
    sim.run_until(sim.now() + des::Time::ms(100));
  sim.run_until(sim.now() + des::Time::ms(5));
  res.framing_errors = rx.stats().framing_errors;
  res.airtime_s /= static_cast<double>(cfg.packets);
  res.sim_s = sim.now().to_seconds();
  return res;
}

class LinkExperiment final : public TypedExperiment<LinkConfig> {
 public:
  std::string name() const override { return "link"; }
  std::string summary() const override {
    return "packet success rate vs distance/SNR, slicer time constant and preamble length";
  }

 protected:
  const Schema<LinkConfig>& schema() const override {
    static const Schema<LinkConfig> s = [] {
      Schema<LinkConfig> s;
      const LinkConfig d;
      s.group("phy", &LinkConfig::phy, phy_schema(), "PHY parameters (swept ones are overridden)");
      const auto list = [](Bounds b, bool allow_empty) {
        return [=](const Json& v, const ConfigSource& src, const std::string& p) {
          if (allow_empty && v.is_array() && v.empty()) return std::vector<double>{};
          return parse_numbers(v, src, p, b);
        };
      };
      const auto emit = [](const std::vector<double>& v) { return Json(v); };
      s.custom("distances_m", &LinkConfig::distances_m, d.distances_m, "list of numbers", "m",
               "each > 0; [] = use snr_db", list(Bounds::above(0), true), emit,
               "receiver distances; if non-empty they replace snr_db");
      s.custom("snr_db", &LinkConfig::snr_db, d.snr_db, "list of numbers", "dB", "in [-20, 300]",
               list(Bounds::between(-20, 300), false), emit,
               "link SNRs (the receiver is placed at the distance giving each)");
      s.custom("time_constants_s", &LinkConfig::time_constants_s, d.time_constants_s,
               "list of numbers", "s", "each > 0", list(Bounds::above(0), false), emit,
               "slicer time constants");
      s.custom("preamble_lens", &LinkConfig::preamble_lens, d.preamble_lens, "list of integers",
               "1", "each in [0, 64]", list(Bounds::between(0, 64), false), emit,
               "preamble lengths in bytes");
      s.integer("packets", &LinkConfig::packets, d.packets, std::int64_t{1},
                std::int64_t{10'000'000}, "1", "packets per grid point");
      s.integer("data_bytes", &LinkConfig::data_bytes, d.data_bytes, std::int64_t{0},
                std::int64_t{200}, "1", "payload bytes per packet");
      s.choice("payload", &LinkConfig::payload, d.payload, {"random", "zeros", "ones"},
               "payload content");
      s.number("gap_s", &LinkConfig::gap_s, d.gap_s, Bounds::between(0, 100), "s",
               "idle time between the end of one packet and the next send()");
      s.check([](const LinkConfig& c, const ConfigSource& src, const std::string& base) {
        // One grid point runs packets x (airtime + gap) on the PHY's picosecond clock.
        double pre = 0;
        for (const double x : c.preamble_lens) pre = std::max(pre, x);
        const double bytes = pre + static_cast<double>(c.phy.framing.sync.size()) +
                             2.0 * static_cast<double>(c.data_bytes + 3) + 2;
        const double per =
            bytes * 10 / c.phy.radio.bit_rate_bps + 2 * c.phy.radio.turnaround_s + c.gap_s + 0.1;
        if (static_cast<double>(c.packets) * per > phy::kMaxSimulatedS) {
          const Json v = c.packets;
          src.fail(join_path(base, "packets"),
                   "at most " + format_number(std::floor(phy::kMaxSimulatedS / per)) +
                       " packets at this gap_s (one grid point must stay within the PHY "
                       "clock's 100 days)",
                   &v);
        }
      });
      return s;
    }();
    return s;
  }

  RunResult run_typed(const LinkConfig& cfg, const RunContext& ctx) const override {
    const RunTimer timer;
    RunResult out;
    Json points = Json::array();
    double sim_total = 0;
    const bool by_distance = !cfg.distances_m.empty();
    const auto& xs = by_distance ? cfg.distances_m : cfg.snr_db;
    for (const double pre : cfg.preamble_lens) {
      for (const double tau : cfg.time_constants_s) {
        for (const double x : xs) {
          phy::PhyParams p = cfg.phy;
          p.slicer.time_constant_s = tau;
          p.framing.preamble_len = static_cast<int>(pre);
          const double d = by_distance ? x : phy::distance_for_snr_db(p.radio, x);
          const PointResult r = run_point(cfg, p, d, ctx);
          sim_total += r.sim_s;
          const auto n = static_cast<double>(cfg.packets);
          points.push_back(
              {{"distance_m", d},
               {"snr_db", phy::snr_db(p.radio, d)},
               {"time_constant_s", tau},
               {"preamble_len", static_cast<int>(pre)},
               {"packets", cfg.packets},
               {"ok", r.ok},
               {"flagged", r.flagged},
               {"undetected", r.undetected},
               {"lost", cfg.packets - static_cast<std::int64_t>(r.ok + r.flagged + r.undetected)},
               {"phantom", r.phantom},
               {"success_rate", static_cast<double>(r.ok) / n},
               {"framing_errors_per_packet", static_cast<double>(r.framing_errors) / n},
               {"airtime_s", r.airtime_s}});
        }
      }
    }
    out.metrics["points"] = points;
    const Elapsed elapsed = timer.elapsed();
    report_clock(out.timing, elapsed, sim_total);
    out.timing["simulated_s"] = sim_total;
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_link_experiment() {
  return std::make_unique<LinkExperiment>();
}

}  // namespace gremlins::sim
