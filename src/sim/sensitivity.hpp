#pragma once
// Sobol' indices, Morris measures and the replications' noise share as JSON (the
// estimators: analysis/sensitivity.hpp, analysis/morris.hpp, analysis/statistics.hpp).

#include <string>
#include <vector>

#include "analysis/morris.hpp"
#include "analysis/sensitivity.hpp"
#include "analysis/statistics.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

using analysis::analyse_sobol;
using analysis::sobol_indices;
using analysis::SobolAnalysis;
using analysis::SobolEstimate;

// {key: {"first", "total", "first_ci95": [lo, hi], "total_ci95": [lo, hi]}}; NaN as null.
Json to_json(const SobolAnalysis& a, const std::vector<std::string>& keys);

// {key: {"mu", "mu_star", "sigma", "mu_ci95": [lo, hi], "mu_star_ci95", "sigma_ci95"}};
// NaN as null.
Json to_json(const analysis::MorrisAnalysis& a, const std::vector<std::string>& keys);

// {"within_variance", "total_variance", "share", "share_of_means"}; NaN as null.
Json to_json(const analysis::ReplicationNoise& n);

}  // namespace gremlins::sim
