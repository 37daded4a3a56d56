#pragma once
// Summary statistics of a sample, as reported per grid point and metric by sweeps.
//   mean, sd (sample standard deviation, n-1), a 95% confidence interval of the mean
//   from Student's t with n-1 degrees of freedom (absent for n < 2), min/max and the
//   quantiles p05, p25, p50, p75, p95 (linear interpolation between order statistics,
//   "type 7", the default of R and numpy).

#include <array>
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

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

// The 2.5 % and 97.5 % quantiles (type 7) of the non-NaN values of `v` (a percentile
// bootstrap interval); NaN, NaN if none. `v` is filtered and sorted in place.
std::array<double, 2> percentile_ci95(std::vector<double>& v);

// How much of a metric's spread is run-to-run noise, from `rows` design rows of `reps`
// replications each (values row-major: row k's replication j at k * reps + j; reps >= 2):
//   within_variance  the pooled within-row variance, sum_k sum_j (y_kj - ybar_k)^2 /
//                    (rows (reps - 1)): the noise variance of a single run
//   total_variance   the sample variance of all rows x reps values
//   share            within_variance / total_variance: the noise's share of the variance
//                    of single runs
//   share_of_means   (within_variance / reps) / (sample variance of the row means): the
//                    noise's share of the variance of the row means, on which indices are
//                    computed (its expectation for additive noise independent between rows)
// A ratio with a zero denominator is NaN.
struct ReplicationNoise {
  double within_variance = 0, total_variance = 0, share = 0, share_of_means = 0;
};
ReplicationNoise replication_noise(std::span<const double> values, std::size_t rows,
                                   std::size_t reps);

// Counts per value of a categorical metric (ids, outcomes, names), the values as text:
// numbers first, by value ("2" before "10"), then other text in byte order.
struct CategoryLess {
  bool operator()(const std::string& a, const std::string& b) const;
};
using Tally = std::map<std::string, std::size_t, CategoryLess>;

// A number as the shortest text that reads back to it ("2" for 2.0, "0.1").
std::string number_text(double v);

// Wilson score interval of a binomial share, k successes in n trials, at the normal
// quantile z (1.959964: 95 %). n == 0 gives [0, 1].
struct Interval {
  double low = 0, high = 1;
};
Interval wilson_interval(long k, long n, double z = 1.959963984540054);

}  // namespace gremlins::analysis
