#pragma once
// Goodness-of-fit tests for comparing the climbing model's predictions with the thesis's
// 34 trials (table C.1), small samples with ties included:
// - an exact multinomial test for counts (every outcome of the observed size is
//   enumerated; the p-value is the probability, under the model's cell probabilities, of
//   an outcome no more probable than the observed one);
// - a Kolmogorov-Smirnov test of an observed sample of times against the model's
//   distribution, both put on the observed data's time grid (the thesis gives times to
//   15 s), with the p-value by parametric bootstrap (samples of the observed size drawn
//   from the model's times), so ties and small n need no asymptotic formula;
// - Holm's step-down adjustment of a family of p-values.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

namespace gremlins::mission {

// Exact multinomial test. `observed` counts per cell, `probabilities` the model's cell
// probabilities (summing to 1). Requires at most 4 cells and sum(observed) <= 200 (at
// most 1.4 million outcomes to enumerate).
double exact_multinomial_p(std::span<const std::int64_t> observed,
                           std::span<const double> probabilities);

// Rounds t to the nearest multiple of `step` (> 0).
double to_grid(double t, double step);

// The KS statistic sup_x |F_obs(x) - F_model(x)| of a sample against the empirical
// distribution of `sorted_model` (ascending), exact with ties in either.
double ks_statistic(std::vector<double> observed, std::span<const double> sorted_model);

// KS test of `observed` against the distribution of `model` (times in s; the model's
// times are put on the `step` grid first). `draws` bootstrap samples from `rng`; the
// p-value is (1 + #{D* >= D}) / (1 + draws). Empty inputs give p = 1 (nothing to test).
double ks_bootstrap_p(std::span<const double> observed, std::span<const double> model, double step,
                      int draws, std::mt19937_64& rng);

// Holm-adjusted p-values, in the input order.
std::vector<double> holm_adjust(std::span<const double> p);

}  // namespace gremlins::mission
