#include "sim/experiments/climb_trials.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <optional>
#include <thread>

#include "des/parallel_for.hpp"
#include "des/progress.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mission/climb/table_c1.hpp"
#include "mission/climb/table_c1_validation.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/statistics.hpp"

namespace gremlins::sim {

namespace {

const char* const kClasses[] = {"success", "power", "mechanical", "sensor", "stalled"};

using mission::TrialSummary;

// Runs trials [0, n) on `threads` threads. Trial t always draws from the streams
// "trial/<t>/..." and lands in slot t, so the result does not depend on the thread count.
// With `reuse`, each thread runs its trials on one kernel and one solver memory
// (mission::ClimbWorkspace) instead of a fresh kernel and solver per trial: the same
// results (a trial's times are relative to its start, and it cancels its pending events
// when it ends), without the allocations.
std::vector<TrialSummary> run_trials(const ClimbParams& p, const des::RandomStreams& streams,
                                     std::int64_t n, unsigned threads, bool progress, bool reuse) {
  std::vector<TrialSummary> out(static_cast<std::size_t>(n));
  des::ProgressLine line("climb-trials", progress);
  std::atomic<std::size_t> done{0}, next{0};
  des::parallel_for(threads, threads, [&](std::size_t) {
    std::optional<des::Simulator> kernel;
    mission::ClimbWorkspace workspace;
    try {
      for (std::size_t t; (t = next.fetch_add(1)) < out.size();) {
        if (!reuse || !kernel) kernel.emplace();
        const auto r = run_climb_trial(*kernel, p, streams, "trial/" + std::to_string(t) + "/",
                                       false, reuse ? &workspace : nullptr);
        out[t] = {mission::outcome_name(r.outcome),
                  r.mechanism,
                  r.cause,
                  r.stair_reached,
                  r.time_s,
                  r.solver.steps,
                  r.failed_robot,
                  r.exposure};
        line.count(++done, out.size());
      }
    } catch (...) {
      next.store(out.size());  // the other threads take no new trial
      throw;
    }
  });
  return out;
}

// Where in a chain of n robots robot k (1-based) is: its front, middle or rear third
// (robot 1 of 3 is the front, 2 the middle, 3 the rear); 0: the chain as a whole.
const char* chain_position(int k, int n) {
  if (k <= 0) return "chain";
  const double at = static_cast<double>(k - 1) / std::max(1, n - 1);  // 0 front .. 1 rear
  return at < 1.0 / 3 ? "front" : (at > 2.0 / 3 ? "rear" : "middle");
}

// The scale-study block: the success share with its Wilson interval, the success times'
// mean and p95, each mechanism's share, where failures happened, and the exposure per
// climb (the hazards' opportunities, mean over the trials).
Json scale_metrics(const std::vector<TrialSummary>& all, int robots) {
  const auto n = static_cast<long>(all.size());
  long ok = 0;
  std::vector<double> times;
  std::map<std::string, long> mech, where;
  for (const char* w : {"front", "middle", "rear", "chain"}) where[w] = 0;
  double moves = 0, limits = 0, switches = 0, contacts = 0, drives = 0;
  for (const auto& r : all) {
    ++mech[r.mechanism];
    if (r.outcome == "success") {
      ++ok;
      times.push_back(r.time_s);
    } else {
      ++where[chain_position(r.failed_robot, robots)];
    }
    moves += static_cast<double>(r.exposure.lift_moves);
    limits += static_cast<double>(r.exposure.limit_events);
    switches += static_cast<double>(r.exposure.switch_events);
    contacts += static_cast<double>(r.exposure.riser_contacts);
    drives += static_cast<double>(r.exposure.drive_starts);
  }
  const double dn = std::max<double>(1, static_cast<double>(n));
  const auto w = analysis::wilson_interval(ok, n);
  Json out = {{"robots", robots},
              {"trials", n},
              {"success_share", static_cast<double>(ok) / dn},
              {"success_wilson95_low", w.low},
              {"success_wilson95_high", w.high}};
  std::sort(times.begin(), times.end());
  double sum = 0;
  for (const double t : times) sum += t;
  out["mean_success_time_s"] = times.empty() ? Json() : Json(sum / static_cast<double>(ok));
  out["p95_success_time_s"] = times.empty() ? Json() : Json(analysis::quantile_sorted(times, 0.95));
  Json ms = Json::object(), fs = Json::object();
  for (const auto& [k, v] : mech) ms[k] = static_cast<double>(v) / dn;
  const double failed = std::max<double>(1, static_cast<double>(n - ok));
  for (const auto& [k, v] : where) fs[k] = static_cast<double>(v) / failed;
  out["mechanism_shares"] = ms;
  out["failure_position_shares"] = fs;
  out["exposure_per_climb"] = {{"lift_moves", moves / dn},
                               {"limit_events", limits / dn},
                               {"switch_events", switches / dn},
                               {"riser_contacts", contacts / dn},
                               {"drive_starts", drives / dn}};
  return out;
}

Json table_c1_reference() {
  Json trials = Json::array();
  std::map<std::string, std::int64_t> counts;
  for (const auto& t : mission::kTableC1) {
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
    shares[k] = static_cast<double>(v) / static_cast<double>(mission::kTableC1.size());
  }
  return Json{{"source", "thesis appendix C, table C.1 (34 trials, times to 15 s)"},
              {"outcomes", outcomes},
              {"shares", shares},
              {"trials", trials}};
}

// The model's predictions against table C.1 (mission/climb/table_c1_validation.hpp) as the
// metrics' "validation" block.
Json validation_json(const mission::TableC1Validation& v) {
  Json out = Json::object();
  for (const auto& t : v.tests) {
    Json d =
        t.method == mission::FitMethod::exact_multinomial
            ? Json{{"thesis_counts", t.thesis_counts}, {"model_shares", t.model_shares}}
            : Json{{"thesis_n", t.thesis_n}, {"model_n", t.model_n}, {"statistic", t.statistic}};
    d["method"] = mission::method_name(t.method);
    d["p"] = t.p;
    d["p_holm"] = t.p_holm;
    d["rejected_at_5pct"] = t.rejected_at_5pct;
    out[t.name] = d;
  }
  out["calibrated_power_times"] =
      Json{{"method", mission::method_name(mission::FitMethod::ks_bootstrap)},
           {"p", v.calibrated_power_p},
           {"in_family", false}};
  out["any_rejected_at_5pct_family_wise"] = v.any_rejected_at_5pct;
  out["bootstrap_draws"] = v.draws;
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
      s.boolean("reuse_workspace", &ClimbTrialsConfig::reuse_workspace, true,
                "each worker thread runs its trials on one event kernel and one CVODE/KLU "
                "solver memory instead of fresh ones per trial (exact: the results are "
                "identical either way; false = fresh per trial)");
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
    const auto all = run_trials(p, streams, c.trials, used, ctx.progress, c.reuse_workspace);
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
                            {"time_s", r.time_s},
                            {"robot", r.failed_robot},
                            {"lift_moves", r.exposure.lift_moves}});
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
    res.metrics["scale"] = scale_metrics(all, p.robots);
    // Table C.1 is the thesis's three robots on three stairs; other chains have no reference.
    const bool thesis_setup = p.robots == 3 && p.stairs.count == 3;
    if (thesis_setup && c.validation_draws > 0)
      res.metrics["validation"] = validation_json(
          mission::validate_against_table_c1(all, streams, static_cast<int>(c.validation_draws)));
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
