#pragma once
// The design analyses in a sweep's summary.json: Sobol' indices ("sensitivity", a Saltelli
// design) and Morris elementary effects ("screening", a Morris design), per grid point and
// numeric metric, on each design row's mean over its replications; with replications > 1
// also the replications' noise share per metric (analysis/statistics.hpp,
// ReplicationNoise). The estimators: analysis/sensitivity.hpp, analysis/morris.hpp.
//
// Blocks (NAME "sensitivity" or "screening"):
//   NAME            {metric: {key: {...}}}    without a grid, or with a one-point grid
//   NAME_noise      {metric: {"within_variance", "total_variance", "share",
//                    "share_of_means"}}       likewise, only with replications > 1
//   NAME_by_point   [{"grid_point", "point", NAME, "noise"}]   with a grid ("noise" only
//                                             with replications > 1)
//   NAME_method     the estimators and their parameters
// A metric with a missing value (null, absent, a failed run) in any run of the grid point
// gets only {"nulls": count} and no noise entry.

#include <functional>
#include <string>
#include <vector>

#include "sim/json.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim {

// The values of `metric` over the runs of point p that have one (nullptr: none).
using PointValues =
    std::function<const std::vector<double>*(std::size_t point, const std::string& metric)>;

// Adds the blocks above to `summary` when the sweep asks for an analysis.
void add_design_analysis(const SweepSpec& spec, const std::vector<std::string>& metrics,
                         const PointValues& values, Json& summary);

}  // namespace gremlins::sim
