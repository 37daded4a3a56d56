#include "mission/climb/table_c1_validation.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <utility>

#include "mission/climb/climb_validation.hpp"
#include "mission/climb/table_c1.hpp"

namespace gremlins::mission {

const char* method_name(FitMethod m) {
  return m == FitMethod::exact_multinomial ? "exact multinomial" : "Kolmogorov-Smirnov, bootstrap";
}

TableC1Validation validate_against_table_c1(const std::vector<TrialSummary>& model,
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
  TableC1Validation out;
  auto& tests = out.tests;
  FitTest stairs;
  stairs.name = "failed_stair_reached";
  stairs.method = FitMethod::exact_multinomial;
  stairs.p = failed > 0 ? exact_multinomial_p(thesis_stairs, probs) : 0.0;
  stairs.thesis_counts = thesis_stairs;
  stairs.model_shares = probs;
  tests.push_back(std::move(stairs));
  for (const char* cls : {"mechanical", "sensor", "success"}) {
    const auto obs = times(kTableC1, cls);
    const auto mod = times(model, cls);
    const double p = mod.empty() ? 0.0 : ks_bootstrap_p(obs, mod, kTableC1TimeStep_s, draws, rng);
    std::vector<double> grid;
    for (double t : mod) grid.push_back(to_grid(t, kTableC1TimeStep_s));
    std::sort(grid.begin(), grid.end());
    FitTest ks;
    ks.name = std::string(cls) + "_times";
    ks.method = FitMethod::ks_bootstrap;
    ks.p = p;
    ks.thesis_n = obs.size();
    ks.model_n = mod.size();
    ks.statistic = ks_statistic(obs, grid);
    tests.push_back(std::move(ks));
  }
  std::vector<double> ps;
  for (const auto& t : tests) ps.push_back(t.p);
  const auto holm = holm_adjust(ps);
  for (std::size_t i = 0; i < tests.size(); ++i) {
    tests[i].p_holm = holm[i];
    tests[i].rejected_at_5pct = holm[i] < 0.05;
    out.any_rejected_at_5pct = out.any_rejected_at_5pct || holm[i] < 0.05;
  }
  // Calibrated, so reported but outside the family: the power failures' times (the
  // charge bounds were set from them).
  out.calibrated_power_p = ks_bootstrap_p(times(kTableC1, "power"), times(model, "power"),
                                          kTableC1TimeStep_s, draws, rng);
  out.draws = draws;
  return out;
}

}  // namespace gremlins::mission
