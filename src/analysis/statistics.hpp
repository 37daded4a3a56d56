#pragma once
// Summary statistics of a sample, as reported per grid point and metric by sweeps.
//   mean, sd (sample standard deviation, n-1), a 95% confidence interval of the mean
//   from Student's t with n-1 degrees of freedom (absent for n < 2), min/max and the
//   quantiles p05, p25, p50, p75, p95 (linear interpolation between order statistics,
//   "type 7", the default of R and numpy).

#include <cstddef>
#include <span>

namespace gremlins::analysis {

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

// Wilson score interval of a binomial share, k successes in n trials, at the normal
// quantile z (1.959964: 95 %). n == 0 gives [0, 1].
struct Interval {
  double low = 0, high = 1;
};
Interval wilson_interval(long k, long n, double z = 1.959963984540054);

}  // namespace gremlins::analysis
