#pragma once
// Summary statistics of a sample, as reported per grid point and metric by sweeps.
//   mean, sd (sample standard deviation, n-1), a 95% confidence interval of the mean
//   from Student's t with n-1 degrees of freedom (absent for n < 2), min/max and the
//   quantiles p05, p25, p50, p75, p95 (linear interpolation between order statistics,
//   "type 7", the default of R and numpy).

#include <cstddef>
#include <span>

#include "sim/json.hpp"

namespace gremlins::sim {

struct Summary {
  std::size_t n = 0;
  double mean = 0, sd = 0;
  double ci95_low = 0, ci95_high = 0;
  double min = 0, p05 = 0, p25 = 0, p50 = 0, p75 = 0, p95 = 0, max = 0;
};

// `values` is sorted in place. n == 0 gives a zero Summary.
Summary summarize(std::span<double> values);

// Quantile q in [0, 1] of sorted values (type 7).
double quantile_sorted(std::span<const double> sorted, double q);

// {"n", "mean", "sd", "ci95_low", "ci95_high", "min", "p05", ..., "max"}; the interval is
// null when n < 2.
Json to_json(const Summary& s);

// The compact distribution {"mean", "p50", "p95", "max", "n"} used in model metrics.
Json distribution_json(std::span<double> values);

}  // namespace gremlins::sim
