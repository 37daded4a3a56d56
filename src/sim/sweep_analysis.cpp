#include "sim/sweep_analysis.hpp"

#include "analysis/morris.hpp"
#include "sim/sensitivity.hpp"

namespace gremlins::sim {

namespace {

Json method_json(const SweepSpec& spec) {
  const DesignSpec& d = *spec.design;
  if (d.sensitivity) {
    return {{"scheme", "Saltelli et al. 2010: A, B and A_B^i, samples x (keys + 2) runs"},
            {"first", "Saltelli et al. 2010 (Sobol' 2007, Mauntz-Kucherenko)"},
            {"total", "Jansen 1999"},
            {"replications", "indices on each design row's mean over its replications"},
            {"ci95", "percentile bootstrap over the samples (approximate over quasi-random rows)"},
            {"bootstrap", d.bootstrap},
            {"samples", d.samples}};
  }
  return {{"design", "Morris 1991: trajectories of keys + 1 points, one key changed per step"},
          {"trajectories", d.trajectories},
          {"levels", d.levels},
          {"delta", analysis::morris_delta(d.levels)},
          {"effects", "(y after - y before) / (u after - u before), u the unit-scale coordinate"},
          {"mu", "mean of the effects"},
          {"mu_star", "mean of their absolute values (Campolongo et al. 2007)"},
          {"sigma", "sample standard deviation of the effects (r - 1)"},
          {"replications", "effects on each design row's mean over its replications"},
          {"ci95", "percentile bootstrap over the trajectories"},
          {"bootstrap", d.bootstrap}};
}

}  // namespace

void add_design_analysis(const SweepSpec& spec, const std::vector<std::string>& metrics,
                         const PointValues& values, Json& summary) {
  if (!spec.design || !(spec.design->sensitivity || spec.design->screening)) return;
  const bool sobol = spec.design->sensitivity;
  const std::string name = sobol ? "sensitivity" : "screening";
  const std::size_t rows = spec.design_rows(), d = spec.ranges.size();
  std::vector<std::string> keys;
  for (const auto& r : spec.ranges) keys.push_back(r.path);
  Json by_point = Json::array();
  bool replicated = false;
  for (std::size_t g = 0; g < spec.grid_points(); ++g) {
    // A design sweep has no arms; replications_by varies only with grid keys, so every
    // row of a grid point has the same count.
    const std::size_t reps = spec.replications_of_point(g * rows);
    replicated = replicated || reps > 1;
    Json block = Json::object(), noise = Json::object();
    for (const auto& k : metrics) {
      std::vector<double> y(rows), all;
      std::size_t missing = 0;
      for (std::size_t r = 0; r < rows; ++r) {
        const std::vector<double>* v = values(g * rows + r, k);
        const std::size_t have = v ? v->size() : 0;
        missing += spec.replications_of_point(g * rows + r) - have;
        if (have == 0) continue;
        double sum = 0;
        for (const double x : *v) sum += x;
        y[r] = sum / static_cast<double>(have);
        all.insert(all.end(), v->begin(), v->end());
      }
      if (missing > 0) {
        block[k] = {{"nulls", missing}};
        continue;
      }
      const std::size_t boot = spec.design->bootstrap;
      block[k] = sobol ? to_json(analyse_sobol(y, d, boot, spec.seed), keys)
                       : to_json(analysis::analyse_morris(spec.unit, y, d, boot, spec.seed), keys);
      if (reps > 1) noise[k] = to_json(analysis::replication_noise(all, rows, reps));
    }
    if (spec.grid.empty()) {
      summary[name] = std::move(block);
      if (reps > 1) summary[name + "_noise"] = std::move(noise);
    } else {
      Json entry{{"grid_point", g}, {"point", spec.grid_point(g)}, {name, std::move(block)}};
      if (reps > 1) entry["noise"] = std::move(noise);
      by_point.push_back(std::move(entry));
    }
  }
  if (!spec.grid.empty()) {
    if (spec.grid_points() == 1) {
      summary[name] = by_point[0][name];
      if (replicated) summary[name + "_noise"] = by_point[0]["noise"];
    }
    summary[name + "_by_point"] = std::move(by_point);
  }
  summary[name + "_method"] = method_json(spec);
}

}  // namespace gremlins::sim
