#include "analysis/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/statistics.hpp"
#include "des/random_streams.hpp"

namespace gremlins::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The estimators over the samples `rows` (indices into the N samples, repeats allowed).
SobolEstimate estimate(std::span<const double> y, std::size_t d,
                       std::span<const std::uint32_t> rows) {
  const std::size_t w = d + 2;
  const auto n = static_cast<double>(rows.size());
  SobolEstimate e;
  e.first.assign(d, kNaN);
  e.total.assign(d, kNaN);
  double sum_all = 0, sum_a = 0;
  for (const std::uint32_t k : rows) {
    const double* yk = y.data() + std::size_t{k} * w;
    for (std::size_t b = 0; b < w; ++b) sum_all += yk[b];
    sum_a += yk[0];
  }
  const double m = sum_all / (n * static_cast<double>(w));
  const double mean_a = sum_a / n;
  double ss_a = 0;
  for (const std::uint32_t k : rows) {
    const double da = y[std::size_t{k} * w] - mean_a;
    ss_a += da * da;
  }
  e.variance = ss_a / (n - 1);
  if (!(e.variance > 0)) return e;
  for (std::size_t i = 0; i < d; ++i) {
    double s_first = 0, s_total = 0;
    for (const std::uint32_t k : rows) {
      const double* yk = y.data() + std::size_t{k} * w;
      const double ga = yk[0] - m, gb = yk[1] - m, ge = yk[2 + i] - m;
      s_first += gb * (ge - ga);
      s_total += (ga - ge) * (ga - ge);
    }
    e.first[i] = s_first / (n - 1) / e.variance;
    e.total[i] = s_total / (2 * n - 1) / e.variance;
  }
  return e;
}

}  // namespace

SobolEstimate sobol_indices(std::span<const double> y, std::size_t d) {
  std::vector<std::uint32_t> rows(y.size() / (d + 2));
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = static_cast<std::uint32_t>(k);
  return estimate(y, d, rows);
}

SobolAnalysis analyse_sobol(std::span<const double> y, std::size_t d, std::size_t bootstrap,
                            std::uint64_t seed) {
  SobolAnalysis a;
  a.estimate = sobol_indices(y, d);
  a.first_ci95.assign(d, {kNaN, kNaN});
  a.total_ci95.assign(d, {kNaN, kNaN});
  if (bootstrap == 0) return a;
  const std::size_t n = y.size() / (d + 2);
  auto rng = des::RandomStreams(seed, 0).stream("sweep/bootstrap");
  std::vector<std::uint32_t> rows(n);
  std::vector<std::vector<double>> first(d), total(d);
  for (std::size_t r = 0; r < bootstrap; ++r) {
    for (auto& k : rows) {
      k = static_cast<std::uint32_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
    }
    const SobolEstimate e = estimate(y, d, rows);
    for (std::size_t i = 0; i < d; ++i) {
      first[i].push_back(e.first[i]);
      total[i].push_back(e.total[i]);
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    a.first_ci95[i] = percentile_ci95(first[i]);
    a.total_ci95[i] = percentile_ci95(total[i]);
  }
  return a;
}

}  // namespace gremlins::analysis
