#include "sim/experiments/uart_sync.hpp"

#include <chrono>
#include <optional>

#include "phy/data_slicer.hpp"
#include "phy/sync_analysis.hpp"
#include "sim/experiments/phy_params.hpp"

namespace gremlins::sim {

namespace {

struct SearchConfig {
  std::int64_t max_len = 2;
  double rc_min_success = 0.95;
  std::int64_t list_limit = 20000;
};

struct UartSyncConfig {
  phy::PhyParams phy;
  std::vector<std::uint8_t> data = {0x41, 0x42};
  double snr_db = 20;
  std::optional<SearchConfig> search;
};

Json sequence_json(const std::vector<std::uint8_t>& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i) out += ' ';
    out += hex_byte(s[i]);
  }
  return out;
}

class UartSyncExperiment final : public TypedExperiment<UartSyncConfig> {
 public:
  std::string name() const override { return "uart-sync"; }
  std::string summary() const override {
    return "UART byte alignment by preamble and sync bytes (thesis table B.1), with a search";
  }

 protected:
  const Schema<UartSyncConfig>& schema() const override {
    static const Schema<UartSyncConfig> s = [] {
      Schema<UartSyncConfig> s;
      s.group("phy", &UartSyncConfig::phy, phy_schema(), "PHY parameters");
      s.custom(
          "data", &UartSyncConfig::data, std::vector<std::uint8_t>{0x41, 0x42}, "list of bytes", "",
          "",
          [](const Json& v, const ConfigSource& src, const std::string& p) {
            return parse_bytes(v, src, p);
          },
          [](const std::vector<std::uint8_t>& b) { return bytes_json(b); },
          "data bytes of the test packet (after SOM and sender id)");
      s.number("snr_db", &UartSyncConfig::snr_db, 20.0, Bounds::between(-20, 300), "dB",
               "SNR for the RC-slicer check (before the detector loss)");
      Schema<SearchConfig> q;
      q.integer("max_len", &SearchConfig::max_len, std::int64_t{2}, std::int64_t{1},
                std::int64_t{3}, "1", "longest sync sequence searched (256^L candidates)");
      q.number("rc_min_success", &SearchConfig::rc_min_success, 0.95, Bounds::between(0, 1), "1",
               "a sequence survives the RC slicer if p_all_correct >= this");
      q.integer("list_limit", &SearchConfig::list_limit, std::int64_t{20000}, std::int64_t{0},
                std::int64_t{100'000'000}, "1", "at most this many sequences listed per list");
      s.optional_group("search", &UartSyncConfig::search, q,
                       "search mode: list every sync sequence up to max_len bytes that aligns");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const UartSyncConfig& cfg, const RunContext&) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const auto& r = cfg.phy.radio;
    const double sigma = phy::sigma_for_snr_db(cfg.snr_db - r.detector_loss_db);
    const auto line = phy::make_sync_line(cfg.phy.framing, cfg.data, r.bit_rate_bps,
                                          cfg.phy.uart.clock_offset_ppm);
    RunResult out;
    Json states = Json::array();
    bool all = true;
    for (int k = 0; k <= 8; k += 2) {
      const auto w = phy::decode_from_wake(line, phy::state_wake_ps(line, k));
      all = all && w.aligned;
      Json st;
      st["offset_bits"] = k;
      st["thesis_state"] = phy::thesis_state(k);
      st["entered_state"] = w.state;
      st["aligned"] = w.aligned;
      st["framing_errors"] = w.framing_errors;
      st["fe_in_sync_byte"] = w.fe_in_sync_byte;
      st["bytes"] = bytes_json(w.bytes);
      // Table B.1 state of each byte the UART framed (1 = aligned), to follow figure B.1.
      Json trace = Json::array();
      for (const int c : w.start_cells) trace.push_back(phy::thesis_state(c % 10));
      st["thesis_state_per_byte"] = trace;
      states.push_back(st);
    }
    out.metrics["states"] = states;
    out.metrics["all_states_aligned"] = all;
    Json wakes = Json::array();
    int aligned_wakes = 0;
    for (int c = 0; c < cfg.phy.framing.preamble_len * 10; ++c) {
      const auto w = phy::decode_from_wake(line, c * line.cell_ps + line.cell_ps / 2);
      aligned_wakes += w.aligned ? 1 : 0;
      wakes.push_back({{"cell", c}, {"state", w.state}, {"aligned", w.aligned}});
    }
    out.metrics["wake_cells"] = wakes;
    out.metrics["aligned_wake_cells"] = aligned_wakes;
    const auto rc = phy::rc_sync_quality(line, cfg.phy.slicer, sigma);
    out.metrics["rc"] = {{"p_all_correct", rc.p_all_correct}, {"min_margin", rc.min_margin}};

    if (cfg.search) {
      const SearchConfig& q = *cfg.search;
      Json seqs = Json::array(), seqs_rc = Json::array(), counts = Json::array();
      std::uint64_t n_ideal = 0, n_rc = 0;
      phy::FramingParams f = cfg.phy.framing;
      for (std::int64_t len = 1; len <= q.max_len; ++len) {
        std::uint64_t c_ideal = 0, c_rc = 0;
        const std::uint64_t total = std::uint64_t{1} << (8 * len);
        std::vector<std::uint8_t> seq(static_cast<std::size_t>(len));
        for (std::uint64_t v = 0; v < total; ++v) {
          for (std::int64_t i = 0; i < len; ++i)
            seq[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * (len - 1 - i)));
          f.sync = seq;
          const auto l =
              phy::make_sync_line(f, cfg.data, r.bit_rate_bps, cfg.phy.uart.clock_offset_ppm);
          if (!phy::aligns_all_states(l)) continue;
          ++c_ideal;
          if (static_cast<std::int64_t>(seqs.size()) < q.list_limit)
            seqs.push_back(sequence_json(seq));
          if (phy::rc_sync_quality(l, cfg.phy.slicer, sigma).p_all_correct >= q.rc_min_success) {
            ++c_rc;
            if (static_cast<std::int64_t>(seqs_rc.size()) < q.list_limit)
              seqs_rc.push_back(sequence_json(seq));
          }
        }
        counts.push_back(
            {{"length", len}, {"candidates", total}, {"aligning", c_ideal}, {"aligning_rc", c_rc}});
        n_ideal += c_ideal;
        n_rc += c_rc;
      }
      out.metrics["sequence_counts"] = counts;
      out.metrics["sequences_total"] = n_ideal;
      out.metrics["sequences_rc_total"] = n_rc;
      out.metrics["sequences"] = seqs;
      out.metrics["sequences_rc"] = seqs_rc;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.timing["run_s"] = wall;
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_uart_sync_experiment() {
  return std::make_unique<UartSyncExperiment>();
}

}  // namespace gremlins::sim
