#pragma once
// Summary statistics of a sample, as reported per grid point and metric by sweeps.
//   mean, sd (sample standard deviation, n-1), a 95% confidence interval of the mean
//   from Student's t with n-1 degrees of freedom (absent for n < 2), min/max and the
//   quantiles p05, p25, p50, p75, p95 (linear interpolation between order statistics,
//   "type 7", the default of R and numpy).

#include <cstddef>
#include <map>
#include <span>
#include <string>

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

// Counts per value of a categorical metric (ids, outcomes, names), the values as text:
// numbers first, by value ("2" before "10"), then other text in byte order.
struct CategoryLess {
  bool operator()(const std::string& a, const std::string& b) const;
};
using Tally = std::map<std::string, std::size_t, CategoryLess>;

// A number as the shortest text that reads back to it ("2" for 2.0, "0.1").
std::string number_text(double v);

}  // namespace gremlins::analysis
