#pragma once
// Sobol' indices as JSON (the estimators: analysis/sensitivity.hpp).

#include <string>
#include <vector>

#include "analysis/sensitivity.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

using analysis::analyse_sobol;
using analysis::sobol_indices;
using analysis::SobolAnalysis;
using analysis::SobolEstimate;

// {key: {"first", "total", "first_ci95": [lo, hi], "total_ci95": [lo, hi]}}; NaN as null.
Json to_json(const SobolAnalysis& a, const std::vector<std::string>& keys);

}  // namespace gremlins::sim
