#pragma once
// Variance-based (Sobol') sensitivity indices from the outputs of a Saltelli scheme
// (analysis/design.hpp: N samples, d keys, outputs in the sample-major layout, y[k * (d + 2)]
// = f(A_k), y[k * (d + 2) + 1] = f(B_k), y[k * (d + 2) + 2 + i] = f((A_B^i)_k)).
//
// Estimators (g~ = y - m, m the mean of all N (d + 2) outputs; V the unbiased variance of
// f(A) over the N samples):
//   first order  S_i = 1/(N-1) sum_k g~(B_k) (g~(A_B^i_k) - g~(A_k)) / V
//                (Saltelli et al. 2010, table 2 (b), also Sobol' 2007 / Mauntz-Kucherenko)
//   total        T_i = 1/(2N-1) sum_k (g~(A_k) - g~(A_B^i_k))^2 / V      (Jansen 1999)
// The normalisations (N-1, 2N-1, the centring on all outputs, V from f(A)) are those of
// OpenTURNS 1.20's MauntzKucherenkoSensitivityAlgorithm (first order) and
// JansenSensitivityAlgorithm (total), so that a test can compare the two implementations
// estimator for estimator; they differ from the textbook 1/N and 1/(2N) by O(1/N).
//
// Intervals: percentile bootstrap (Efron) over the N samples: each resample draws N sample
// indices with replacement (des::RandomStreams(seed, 0) stream "sweep/bootstrap", the
// same resamples for every metric) and re-estimates every index; the 95 % interval is the
// 2.5 % and 97.5 % quantiles (type 7) of the resampled estimates. Over quasi-random
// (Sobol') rows the samples are not independent, so these intervals are approximate
// (they are usually conservative: the low-discrepancy estimate is more accurate than an
// i.i.d. bootstrap assumes).
// A metric with zero variance has undefined indices: they are NaN here (null in JSON).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gremlins::analysis {

struct SobolEstimate {
  std::vector<double> first, total;  // per key
  double variance = 0;               // V
};

struct SobolAnalysis {
  SobolEstimate estimate;
  std::vector<std::array<double, 2>> first_ci95, total_ci95;  // per key; NaN if bootstrap 0
};

// Precondition: y.size() == n * (d + 2) with n >= 2, d >= 1.
SobolEstimate sobol_indices(std::span<const double> y, std::size_t d);

// The estimate and its bootstrap intervals over `bootstrap` resamples.
SobolAnalysis analyse_sobol(std::span<const double> y, std::size_t d, std::size_t bootstrap,
                            std::uint64_t seed);

}  // namespace gremlins::analysis
