#include "sim/experiments/climb_trials.hpp"

#include <algorithm>
#include <map>
#include <thread>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "sim/experiments/climb_validation.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/experiments/table_c1.hpp"
#include "sim/parallel_for.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

const char* const kClasses[] = {"success", "power", "mechanical", "sensor", "stalled"};

struct TrialSummary {
  std::string outcome, mechanism, cause;
  int stair_reached = 0;
  double time_s = 0;
  long steps = 0;
};

// Runs trials [0, n) on `threads` threads. Trial t always draws from the streams
// "trial/<t>/..." and lands in slot t, so the result does not depend on the thread count.
std::vector<TrialSummary> run_trials(const ClimbParams& p, const des::RandomStreams& streams,
                                     std::int64_t n, unsigned threads) {
  std::vector<TrialSummary> out(static_cast<std::size_t>(n));
  parallel_for(out.size(), threads, [&](std::size_t t) {
    des::Simulator sim;
    const auto r = run_climb_trial(sim, p, streams, "trial/" + std::to_string(t) + "/", false);
    out[t] = {r.outcome, r.mechanism, r.cause, r.stair_reached, r.time_s, r.solver.steps};
  });
  return out;
}

Json table_c1_reference() {
  Json trials = Json::array();
  std::map<std::string, std::int64_t> counts;
  for (const auto& t : kTableC1) {
    trials.push_back(Json{{"trial", t.trial},
                          {"outcome", std::string(t.outcome)},
                          {"stair_reached", t.stair_reached},
                          {"time_s", t.time_s},
                          {"notes", std::string(t.notes)}});
    ++counts[std::string(t.outcome)];
  }
  Json shares = Json::object(), outcomes = Json::object();
  for (const auto& [k, v] : counts) {
    outcomes[k] = v;
    shares[k] = static_cast<double>(v) / static_cast<double>(kTableC1.size());
  }
  return Json{{"source", "thesis appendix C, table C.1 (34 trials, times to 15 s)"},
              {"outcomes", outcomes},
              {"shares", shares},
              {"trials", trials}};
}

// The model's predictions against table C.1 (docs/robot.md, "Validation"): what was not
// calibrated, each with its own test, and a Holm adjustment across them.
Json validate_against_table_c1(const std::vector<TrialSummary>& model,
                               const des::RandomStreams& streams, int draws) {
  std::mt19937_64 rng = streams.stream("validation/bootstrap");
  auto times = [](auto&& range, const std::string& cls) {
    std::vector<double> v;
    for (const auto& t : range)
      if (t.outcome == cls) v.push_back(static_cast<double>(t.time_s));
    return v;
  };
  // Stair reached among failed trials (3 cells).
  std::vector<std::int64_t> thesis_stairs(3, 0), model_stairs(3, 0);
  for (const auto& t : kTableC1)
    if (t.outcome != "success") ++thesis_stairs[static_cast<std::size_t>(t.stair_reached - 1)];
  for (const auto& t : model)
    if (t.outcome != "success" && t.outcome != "stalled" && t.stair_reached >= 1 &&
        t.stair_reached <= 3)
      ++model_stairs[static_cast<std::size_t>(t.stair_reached - 1)];
  const double failed = static_cast<double>(model_stairs[0] + model_stairs[1] + model_stairs[2]);
  std::vector<double> probs;
  for (auto c : model_stairs) probs.push_back(failed > 0 ? static_cast<double>(c) / failed : 0);
  struct Test {
    std::string name, method;
    double p;
    Json detail;
  };
  std::vector<Test> tests;
  tests.push_back({"failed_stair_reached", "exact multinomial",
                   failed > 0 ? exact_multinomial_p(thesis_stairs, probs) : 0.0,
                   Json{{"thesis_counts", thesis_stairs}, {"model_shares", probs}}});
  for (const char* cls : {"mechanical", "sensor", "success"}) {
    const auto obs = times(kTableC1, cls);
    const auto mod = times(model, cls);
    const double p = mod.empty() ? 0.0 : ks_bootstrap_p(obs, mod, kTableC1TimeStep_s, draws, rng);
    std::vector<double> grid;
    for (double t : mod) grid.push_back(to_grid(t, kTableC1TimeStep_s));
    std::sort(grid.begin(), grid.end());
    tests.push_back({std::string(cls) + "_times", "Kolmogorov-Smirnov, bootstrap", p,
                     Json{{"thesis_n", obs.size()},
                          {"model_n", mod.size()},
                          {"statistic", ks_statistic(obs, grid)}}});
  }
  std::vector<double> ps;
  for (const auto& t : tests) ps.push_back(t.p);
  const auto holm = holm_adjust(ps);
  Json out = Json::object();
  bool any = false;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    Json d = tests[i].detail;
    d["method"] = tests[i].method;
    d["p"] = tests[i].p;
    d["p_holm"] = holm[i];
    d["rejected_at_5pct"] = holm[i] < 0.05;
    any = any || holm[i] < 0.05;
    out[tests[i].name] = d;
  }
  // Calibrated, so reported but outside the family: the power failures' times (the
  // charge bounds were set from them).
  const double p_power = ks_bootstrap_p(times(kTableC1, "power"), times(model, "power"),
                                        kTableC1TimeStep_s, draws, rng);
  out["calibrated_power_times"] =
      Json{{"method", "Kolmogorov-Smirnov, bootstrap"}, {"p", p_power}, {"in_family", false}};
  out["any_rejected_at_5pct_family_wise"] = any;
  out["bootstrap_draws"] = draws;
  return out;
}

class ClimbTrialsExperiment final : public TypedExperiment<ClimbTrialsConfig> {
 public:
  std::string name() const override { return "climb-trials"; }
  std::string summary() const override {
    return "Monte Carlo of stair-climbing trials against appendix C (table C.1)";
  }
  Json resolve(const Json& params, const ConfigSource& src) const override {
    const auto c = schema().parse(params, src);
    check_climb(c, src);
    return schema().emit(c);
  }

 protected:
  const Schema<ClimbTrialsConfig>& schema() const override {
    static const Schema<ClimbTrialsConfig> s = [] {
      Schema<ClimbTrialsConfig> s = climb_schema<ClimbTrialsConfig>();
      s.integer("trials", &ClimbTrialsConfig::trials, std::int64_t{340}, std::int64_t{1},
                std::int64_t{10'000'000}, "1", "number of trials");
      s.integer("threads", &ClimbTrialsConfig::threads, std::int64_t{0}, std::int64_t{0},
                std::int64_t{256}, "1",
                "worker threads for the independent trials (0 = every hardware thread); the "
                "results do not depend on it");
      s.integer("validation_draws", &ClimbTrialsConfig::validation_draws, std::int64_t{10'000},
                std::int64_t{0}, std::int64_t{10'000'000}, "1",
                "bootstrap samples of each Kolmogorov-Smirnov test against table C.1 (0 = no "
                "validation block)");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const ClimbTrialsConfig& c, const RunContext& ctx) const override {
    auto p = prepared(c);
    p.trace_dt_s = 0;
    p.randomize = true;
    const des::RandomStreams streams(ctx.seed, ctx.run);
    const unsigned threads = c.threads > 0 ? static_cast<unsigned>(c.threads)
                                           : std::max(1u, std::thread::hardware_concurrency());
    const unsigned used =
        static_cast<unsigned>(std::min<std::int64_t>(static_cast<std::int64_t>(threads), c.trials));
    const RunTimer timer;
    const auto all = run_trials(p, streams, c.trials, used);
    const Elapsed trials_elapsed = timer.elapsed();
    std::map<std::string, std::int64_t> counts;
    for (const char* k : kClasses) counts[k] = 0;
    std::map<std::string, std::int64_t> mechanisms;
    Json trials = Json::array(), success_times = Json::array();
    std::map<std::string, Json> failure_times;
    for (const char* k : kClasses)
      if (std::string(k) != "success") failure_times[k] = Json::array();
    double sum_success = 0, sim_time = 0;
    long steps = 0;
    std::vector<std::int64_t> stair_hist(static_cast<std::size_t>(p.stairs.count) + 1, 0);
    std::vector<std::int64_t> failed_hist(static_cast<std::size_t>(p.stairs.count) + 1, 0);
    for (std::size_t t = 0; t < all.size(); ++t) {
      const auto& r = all[t];
      ++counts[r.outcome];
      ++mechanisms[r.mechanism];
      if (r.outcome == "success") {
        sum_success += r.time_s;
        success_times.push_back(r.time_s);
      } else {
        failure_times[r.outcome].push_back(r.time_s);
        ++failed_hist[static_cast<std::size_t>(r.stair_reached)];
      }
      sim_time += r.time_s;
      steps += r.steps;
      ++stair_hist[static_cast<std::size_t>(r.stair_reached)];
      trials.push_back(Json{{"trial", t},
                            {"outcome", r.outcome},
                            {"mechanism", r.mechanism},
                            {"cause", r.cause},
                            {"stair_reached", r.stair_reached},
                            {"time_s", r.time_s}});
    }
    RunResult res;
    Json outcomes = Json::object(), shares = Json::object();
    for (const auto& [k, v] : counts) {
      outcomes[k] = v;
      shares[k] = static_cast<double>(v) / static_cast<double>(c.trials);
    }
    res.metrics["outcomes"] = outcomes;
    res.metrics["shares"] = shares;
    Json mech = Json::object();
    for (const auto& [k, v] : mechanisms) mech[k] = v;
    res.metrics["mechanisms"] = mech;
    const double mean =
        counts["success"] > 0 ? sum_success / static_cast<double>(counts["success"]) : 0.0;
    res.metrics["mean_success_time_s"] = counts["success"] > 0 ? Json(mean) : Json();
    res.metrics["mean_success_time_min_sec"] = min_sec(mean);
    res.metrics["success_times_s"] = success_times;
    Json ft = Json::object();
    for (auto& [k, v] : failure_times) ft[k] = v;
    res.metrics["failure_times_s"] = ft;
    res.metrics["stair_reached_histogram"] = stair_hist;
    res.metrics["failed_stair_reached_histogram"] = failed_hist;
    res.metrics["solver_steps"] = steps;
    // Table C.1 is the thesis's three robots on three stairs; other chains have no reference.
    const bool thesis_setup = p.robots == 3 && p.stairs.count == 3;
    if (thesis_setup && c.validation_draws > 0)
      res.metrics["validation"] =
          validate_against_table_c1(all, streams, static_cast<int>(c.validation_draws));
    res.metrics["trials"] = trials;
    if (thesis_setup) res.reference["table_c1"] = table_c1_reference();
    const Elapsed elapsed = timer.elapsed();
    report_clock(res.timing, elapsed, sim_time);
    res.timing["threads"] = used;
    res.timing["trials_wall_s"] = trials_elapsed.wall_s;
    res.timing["trials_per_s"] =
        trials_elapsed.wall_s > 0 ? static_cast<double>(c.trials) / trials_elapsed.wall_s : 0.0;
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_climb_trials_experiment() {
  return std::make_unique<ClimbTrialsExperiment>();
}

}  // namespace gremlins::sim
