#include "sim/experiments/mission.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "des/parallel_for.hpp"
#include "des/progress.hpp"
#include "mission/metric_docs.hpp"
#include "mission/overrides.hpp"
#include "sim/experiments/mission_run.hpp"
#include "sim/run_timer.hpp"
#include "sim/statistics.hpp"

namespace gremlins::sim {

namespace {

class MissionExperiment final : public TypedExperiment<MissionConfig> {
 public:
  std::string name() const override { return "mission"; }
  std::vector<std::string> categorical_metrics() const override {
    return {"result",          "mac_leader", "mac_leader_final",          "climb.outcome",
            "climb.mechanism", "climb.gait", "alliance_as_run.acquiesce", "medium"};
  }
  Json resolve(const Json& params, const ConfigSource& src) const override {
    return TypedExperiment<MissionConfig>::resolve(apply_team_rules(params, src), src);
  }
  std::vector<std::pair<std::string, std::string>> metric_docs() const override {
    return {std::begin(mission::kMissionMetricDocs), std::end(mission::kMissionMetricDocs)};
  }
  std::vector<std::string> overridden(const Json& params) const override {
    const ConfigSource src("<params>");
    const Json p = apply_team_rules(params, src);
    std::vector<std::string> out;
    for (const auto& o :
         mission::overridden_keys(schema().parse(p, src), [&](const std::string& k) {
           std::string ptr = "/" + k;
           std::replace(ptr.begin(), ptr.end(), '.', '/');
           return p.contains(Json::json_pointer(ptr));
         }))
      out.push_back(o.key + ": " + o.why);
    return out;
  }
  std::string summary() const override {
    return "the Gremlin mission: power-up, election, placement, docking under ALLIANCE, climb, "
           "decoupling";
  }

 protected:
  const Schema<MissionConfig>& schema() const override {
    static const Schema<MissionConfig> s = [] {
      Schema<MissionConfig> s = mission_schema(false);
      s.check([](const MissionConfig& c, const ConfigSource& src, const std::string&) {
        check_mission(c, src);
      });
      return s;
    }();
    return s;
  }
  RunResult run_typed(const MissionConfig& cfg, const RunContext& ctx) const override {
    RunResult out;
    out.metrics =
        run_mission(cfg, ctx.seed, ctx.run, ctx.trace, &out.timing, ctx.progress, ctx.threads);
    return out;
  }
};

class DockingTrialsExperiment final : public TypedExperiment<MissionConfig> {
 public:
  std::string name() const override { return "docking-trials"; }
  std::string summary() const override {
    return "docking time against failed attempts over many missions (thesis figure 7.9)";
  }

 protected:
  const Schema<MissionConfig>& schema() const override {
    static const Schema<MissionConfig> s = [] {
      Schema<MissionConfig> s = mission_schema(true);
      s.check([](const MissionConfig& c, const ConfigSource& src, const std::string&) {
        check_mission(c, src);
      });
      return s;
    }();
    return s;
  }
  RunResult run_typed(const MissionConfig& c, const RunContext& ctx) const override {
    MissionConfig cfg = c;
    cfg.climb = false;
    const auto n = static_cast<std::size_t>(cfg.trials);
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = static_cast<unsigned>(
        std::min<std::size_t>(cfg.threads > 0 ? static_cast<std::size_t>(cfg.threads) : hw, n));
    const std::uint64_t seed = des::RandomStreams(ctx.seed, ctx.run).key("docking-trials");
    std::vector<mission::MissionResult> results(n);
    std::atomic<std::size_t> done{0};
    const RunTimer timer;
    {
      des::ProgressLine progress(name(), ctx.progress);
      des::parallel_for(n, threads, [&](std::size_t t) {
        results[t] = mission::run_mission(cfg, seed, t);
        progress.count(++done, n);
      });
    }
    const Elapsed elapsed = timer.elapsed();

    std::map<int, std::vector<double>> by_failures;
    std::size_t not_formed = 0, docks = 0, with_takeover = 0, takeovers = 0;
    std::size_t with_redundant = 0, redundant = 0;
    double simulated = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    std::size_t m = 0;
    for (const auto& r : results) {
      simulated += r.simulated_s;
      for (const auto& d : r.docks) {
        ++docks;
        takeovers += static_cast<std::size_t>(d.takeovers);
        with_takeover += d.takeovers > 0;
        redundant += static_cast<std::size_t>(d.redundant_activations);
        with_redundant += d.redundant_activations > 0;
      }
      if (!r.docking_time_s) {
        ++not_formed;
        continue;
      }
      const int f = r.failed_class_activations;
      const double y = *r.docking_time_s;
      by_failures[f].push_back(y);
      sx += f;
      sy += y;
      sxx += static_cast<double>(f) * f;
      sxy += f * y;
      ++m;
    }
    RunResult out;
    auto& mt = out.metrics;
    Json rows = Json::array();
    for (auto& [f, v] : by_failures) {
      const Summary s = summarize(v);
      rows.push_back({{"failed_attempts", f},
                      {"mean", s.mean},
                      {"sd", s.sd},
                      {"ci95", s.n >= 2 ? Json::array({s.ci95_low, s.ci95_high}) : Json(nullptr)},
                      {"p50", s.p50},
                      {"p95", s.p95},
                      {"n", s.n}});
    }
    mt["trials"] = n;
    mt["docking_time_by_failures"] = rows;
    mt["chains_not_formed"] = not_formed;
    mt["docks"] = docks;
    const auto share = [docks](std::size_t k) {
      return docks ? static_cast<double>(k) / static_cast<double>(docks) : 0.0;
    };
    mt["redundant_activations_per_dock"] = share(redundant);
    mt["share_of_docks_with_redundant_activation"] = share(with_redundant);
    mt["takeovers_per_dock"] = share(takeovers);
    mt["share_of_docks_with_takeover"] = share(with_takeover);
    const double md = static_cast<double>(m);
    const double den = md * sxx - sx * sx;
    mt["seconds_per_failed_attempt"] =
        m >= 2 && den > 0 ? Json((md * sxy - sx * sy) / den) : Json(nullptr);
    report_clock(out.timing, elapsed, simulated);
    out.timing["threads"] = threads;
    out.reference["thesis_seconds_per_failed_attempt"] = 30;
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_mission_experiment() {
  return std::make_unique<MissionExperiment>();
}
std::unique_ptr<ExperimentKind> make_docking_trials_experiment() {
  return std::make_unique<DockingTrialsExperiment>();
}

}  // namespace gremlins::sim
