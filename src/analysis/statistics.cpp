#include "analysis/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <charconv>
#include <cmath>
#include <limits>

namespace gremlins::analysis {

double quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return 0;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::array<double, 2> percentile_ci95(std::vector<double>& v) {
  std::erase_if(v, [](double x) { return std::isnan(x); });
  if (v.empty()) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  std::sort(v.begin(), v.end());
  return {quantile_sorted(v, 0.025), quantile_sorted(v, 0.975)};
}

ReplicationNoise replication_noise(std::span<const double> values, std::size_t rows,
                                   std::size_t reps) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ReplicationNoise n;
  const double count = static_cast<double>(rows * reps);
  double sum = 0;
  for (const double v : values) sum += v;
  const double grand = sum / count;
  double ss_within = 0, ss_total = 0, ss_means = 0;
  for (std::size_t k = 0; k < rows; ++k) {
    const auto row = values.subspan(k * reps, reps);
    double s = 0;
    for (const double v : row) s += v;
    const double mean = s / static_cast<double>(reps);
    for (const double v : row) {
      ss_within += (v - mean) * (v - mean);
      ss_total += (v - grand) * (v - grand);
    }
    ss_means += (mean - grand) * (mean - grand);
  }
  n.within_variance = ss_within / (static_cast<double>(rows) * static_cast<double>(reps - 1));
  n.total_variance = count > 1 ? ss_total / (count - 1) : kNaN;
  const double var_means = rows > 1 ? ss_means / static_cast<double>(rows - 1) : kNaN;
  n.share = n.total_variance > 0 ? n.within_variance / n.total_variance : kNaN;
  n.share_of_means =
      var_means > 0 ? n.within_variance / static_cast<double>(reps) / var_means : kNaN;
  return n;
}

Summary summarize(std::span<double> values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  std::sort(values.begin(), values.end());
  // Two-pass mean and variance: sums of a few thousand values, no cancellation issue.
  double sum = 0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n > 1) {
    double ss = 0;
    for (const double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
    const boost::math::students_t t(static_cast<double>(s.n - 1));
    const double half =
        boost::math::quantile(t, 0.975) * s.sd / std::sqrt(static_cast<double>(s.n));
    s.ci95_low = s.mean - half;
    s.ci95_high = s.mean + half;
  } else {
    s.ci95_low = s.ci95_high = s.mean;
  }
  s.min = values.front();
  s.max = values.back();
  s.p05 = quantile_sorted(values, 0.05);
  s.p25 = quantile_sorted(values, 0.25);
  s.p50 = quantile_sorted(values, 0.50);
  s.p75 = quantile_sorted(values, 0.75);
  s.p95 = quantile_sorted(values, 0.95);
  return s;
}

bool CategoryLess::operator()(const std::string& a, const std::string& b) const {
  double x = 0, y = 0;
  const auto ra = std::from_chars(a.data(), a.data() + a.size(), x);
  const auto rb = std::from_chars(b.data(), b.data() + b.size(), y);
  const bool na = ra.ec == std::errc() && ra.ptr == a.data() + a.size();
  const bool nb = rb.ec == std::errc() && rb.ptr == b.data() + b.size();
  if (na != nb) return na;
  if (na && x != y) return x < y;
  return a < b;
}

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Interval wilson_interval(long k, long n, double z) {
  if (n <= 0) return {};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace gremlins::analysis
