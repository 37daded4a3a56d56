#include "sim/experiments/climb_trials.hpp"

#include <map>

#include "des/random_streams.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

class ClimbTrialsExperiment final : public TypedExperiment<ClimbTrialsConfig> {
 public:
  std::string name() const override { return "climb-trials"; }
  std::string summary() const override {
    return "Monte Carlo of stair-climbing trials against appendix C (table C.1)";
  }

 protected:
  const Schema<ClimbTrialsConfig>& schema() const override {
    static const Schema<ClimbTrialsConfig> s = [] {
      Schema<ClimbTrialsConfig> s = climb_schema<ClimbTrialsConfig>();
      s.integer("trials", &ClimbTrialsConfig::trials, std::int64_t{340}, std::int64_t{1},
                std::int64_t{10'000'000}, "1", "number of trials");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const ClimbTrialsConfig& c, const RunContext& ctx) const override {
    auto p = prepared(c);
    p.trace_dt_s = 0;
    p.randomize = true;
    const des::RandomStreams streams(ctx.seed, ctx.run);
    const RunTimer timer;
    std::map<std::string, std::int64_t> counts{
        {"success", 0}, {"power", 0}, {"mechanical", 0}, {"sensor", 0}, {"stalled", 0}};
    Json trials = Json::array();
    double sum_success = 0, sim_time = 0;
    long steps = 0;
    std::vector<std::int64_t> stair_hist(static_cast<std::size_t>(p.stairs.count) + 1, 0);
    for (std::int64_t t = 0; t < c.trials; ++t) {
      const auto r = robot::run_climb_trial(p, streams, "trial/" + std::to_string(t) + "/", false);
      ++counts[r.outcome];
      if (r.outcome == "success") sum_success += r.time_s;
      sim_time += r.time_s;
      steps += r.solver.steps;
      ++stair_hist[static_cast<std::size_t>(r.stair_reached)];
      trials.push_back(Json{{"trial", t},
                            {"outcome", r.outcome},
                            {"cause", r.cause},
                            {"stair_reached", r.stair_reached},
                            {"time_s", r.time_s}});
    }
    const Elapsed elapsed = timer.elapsed();
    const double wall = elapsed.wall_s;
    RunResult res;
    Json outcomes = Json::object(), shares = Json::object();
    for (const auto& [k, v] : counts) {
      outcomes[k] = v;
      shares[k] = static_cast<double>(v) / static_cast<double>(c.trials);
    }
    res.metrics["outcomes"] = outcomes;
    res.metrics["shares"] = shares;
    res.metrics["thesis_shares"] = Json{{"success", 8.0 / 34},
                                        {"power", 13.0 / 34},
                                        {"mechanical", 9.0 / 34},
                                        {"sensor", 4.0 / 34}};
    const double mean =
        counts["success"] > 0 ? sum_success / static_cast<double>(counts["success"]) : 0.0;
    res.metrics["mean_success_time_s"] = counts["success"] > 0 ? Json(mean) : Json();
    res.metrics["mean_success_time_min_sec"] = min_sec(mean);
    res.metrics["stair_reached_histogram"] = stair_hist;
    res.metrics["solver_steps"] = steps;
    res.metrics["trials"] = trials;
    report_clock(res.timing, elapsed, sim_time);
    res.timing["trials_per_s"] = wall > 0 ? static_cast<double>(c.trials) / wall : 0.0;
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_climb_trials_experiment() {
  return std::make_unique<ClimbTrialsExperiment>();
}

}  // namespace gremlins::sim
