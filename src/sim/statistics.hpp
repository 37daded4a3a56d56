#pragma once
// Summary statistics as JSON (the numbers: analysis/statistics.hpp).

#include <span>

#include "analysis/statistics.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

using analysis::quantile_sorted;
using analysis::summarize;
using analysis::Summary;

// {"n", "mean", "sd", "ci95_low", "ci95_high", "min", "p05", ..., "max"}; the interval is
// null when n < 2.
Json to_json(const Summary& s);

// The compact distribution {"mean", "p50", "p95", "max", "n"} used in model metrics.
Json distribution_json(std::span<double> values);

}  // namespace gremlins::sim
