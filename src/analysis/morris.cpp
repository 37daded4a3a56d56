#include "analysis/morris.hpp"

#include <cmath>
#include <limits>
#include <numeric>

#include "analysis/statistics.hpp"
#include "des/random_streams.hpp"

namespace gremlins::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A uniform index in [0, n) from one 64-bit draw (multiply-high, as in design.cpp).
std::size_t bounded(std::uint64_t draw, std::size_t n) {
  return static_cast<std::size_t>((static_cast<unsigned __int128>(draw) * n) >> 64);
}

// The measures over the trajectories `rows` (indices into the r trajectories, repeats
// allowed).
MorrisEstimate measures(std::span<const double> ee, std::size_t d,
                        std::span<const std::uint32_t> rows) {
  MorrisEstimate e;
  e.mu.assign(d, 0);
  e.mu_star.assign(d, 0);
  e.sigma.assign(d, kNaN);
  const auto r = static_cast<double>(rows.size());
  for (const std::uint32_t t : rows) {
    for (std::size_t i = 0; i < d; ++i) {
      e.mu[i] += ee[std::size_t{t} * d + i];
      e.mu_star[i] += std::abs(ee[std::size_t{t} * d + i]);
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    e.mu[i] /= r;
    e.mu_star[i] /= r;
  }
  if (rows.size() < 2) return e;
  for (std::size_t i = 0; i < d; ++i) {
    double ss = 0;
    for (const std::uint32_t t : rows) {
      const double dev = ee[std::size_t{t} * d + i] - e.mu[i];
      ss += dev * dev;
    }
    e.sigma[i] = std::sqrt(ss / (r - 1));
  }
  return e;
}

}  // namespace

double morris_delta(std::size_t levels) {
  const auto p = static_cast<double>(levels);
  return p / (2 * (p - 1));
}

std::vector<double> morris_trajectories(std::size_t r, std::size_t d, std::size_t levels,
                                        std::uint64_t seed) {
  std::vector<double> out(r * (d + 1) * d);
  auto rng = des::RandomStreams(seed, 0).stream("sweep/design");
  const std::size_t half = levels / 2;  // Delta in levels
  const auto top = static_cast<double>(levels - 1);
  std::vector<std::size_t> level(d), order(d);
  std::vector<bool> up(d);
  for (std::size_t t = 0; t < r; ++t) {
    for (std::size_t i = 0; i < d; ++i) {
      const std::size_t base = bounded(rng(), half);
      up[i] = (rng() >> 63) != 0;
      level[i] = up[i] ? base : base + half;
    }
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t k = d; k-- > 1;) std::swap(order[k], order[bounded(rng(), k + 1)]);
    double* row = out.data() + t * (d + 1) * d;
    for (std::size_t j = 0; j <= d; ++j, row += d) {
      if (j > 0) {
        const std::size_t i = order[j - 1];
        level[i] = up[i] ? level[i] + half : level[i] - half;
      }
      for (std::size_t i = 0; i < d; ++i) row[i] = static_cast<double>(level[i]) / top;
    }
  }
  return out;
}

std::vector<double> elementary_effects(std::span<const double> unit, std::span<const double> y,
                                       std::size_t d) {
  const std::size_t r = y.size() / (d + 1);
  std::vector<double> ee(r * d, kNaN);
  for (std::size_t t = 0; t < r; ++t) {
    for (std::size_t j = 0; j < d; ++j) {
      const std::size_t row = t * (d + 1) + j;
      const double* a = unit.data() + row * d;
      const double* b = a + d;
      for (std::size_t i = 0; i < d; ++i) {
        if (a[i] != b[i]) {
          ee[t * d + i] = (y[row + 1] - y[row]) / (b[i] - a[i]);
          break;
        }
      }
    }
  }
  return ee;
}

MorrisEstimate morris_measures(std::span<const double> effects, std::size_t d) {
  std::vector<std::uint32_t> rows(effects.size() / d);
  std::iota(rows.begin(), rows.end(), std::uint32_t{0});
  return measures(effects, d, rows);
}

MorrisAnalysis analyse_morris(std::span<const double> unit, std::span<const double> y,
                              std::size_t d, std::size_t bootstrap, std::uint64_t seed) {
  const std::vector<double> ee = elementary_effects(unit, y, d);
  MorrisAnalysis a;
  a.estimate = morris_measures(ee, d);
  a.mu_ci95.assign(d, {kNaN, kNaN});
  a.mu_star_ci95 = a.sigma_ci95 = a.mu_ci95;
  if (bootstrap == 0) return a;
  const std::size_t r = ee.size() / d;
  auto rng = des::RandomStreams(seed, 0).stream("sweep/bootstrap");
  std::vector<std::uint32_t> rows(r);
  std::vector<std::vector<double>> mu(d), mu_star(d), sigma(d);
  for (std::size_t b = 0; b < bootstrap; ++b) {
    for (auto& t : rows) t = static_cast<std::uint32_t>(bounded(rng(), r));
    const MorrisEstimate e = measures(ee, d, rows);
    for (std::size_t i = 0; i < d; ++i) {
      mu[i].push_back(e.mu[i]);
      mu_star[i].push_back(e.mu_star[i]);
      sigma[i].push_back(e.sigma[i]);
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    a.mu_ci95[i] = percentile_ci95(mu[i]);
    a.mu_star_ci95[i] = percentile_ci95(mu_star[i]);
    a.sigma_ci95[i] = percentile_ci95(sigma[i]);
  }
  return a;
}

}  // namespace gremlins::analysis
