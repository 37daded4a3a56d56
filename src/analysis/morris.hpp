#pragma once
// Morris elementary-effects screening (Morris 1991), with Campolongo et al.'s (2007) mu*.
//
// Design: r trajectories of d + 1 points each on the p-level grid {0, 1/(p-1), ..., 1} of
// the unit cube [0, 1]^d (p even). A trajectory starts at a base point x* whose every
// coordinate is drawn uniformly from the lower levels {0, ..., (p/2 - 1)/(p-1)}; each
// coordinate i independently starts at x*_i or at x*_i + Delta (a fair coin: the
// direction of its step), with
//   Delta = p / (2 (p - 1))        (p/2 levels; 2/3 for p = 4)
// and the coordinates then change one at a time, in a uniformly random order, each once,
// to the other of its two values (up by Delta if it started at x*_i, down otherwise).
// This is the B* = (J x* + (Delta/2)((2B - J) D* + J)) P* construction of Morris 1991:
// every level of every coordinate is equally likely, and every step stays on the grid.
// Random numbers come from the des::RandomStreams stream "sweep/design" of (seed, run 0).
// Layout: trajectory t's point j (j = 0..d) is row t (d + 1) + j, d coordinates per row.
// Not done: Campolongo et al.'s (2007) improved spread (choosing r of many candidate
// trajectories to maximise their distances); the r trajectories are drawn independently.
//
// Elementary effect of the coordinate that changes between points j and j + 1 of a
// trajectory: EE = (y_{j+1} - y_j) / (u_{j+1} - u_j), u the unit-scale coordinate, so
// +-Delta in the denominator: effects are per unit of the unit scale, whatever the
// parameter's own range (a linear function a u has EE = a exactly).
// Measures per coordinate over the r trajectories:
//   mu       mean of the EE
//   mu_star  mean of |EE|                              (Campolongo et al. 2007)
//   sigma    sample standard deviation of the EE (r - 1 in the denominator; NaN for r = 1)
// Intervals: percentile bootstrap over the trajectories (each resample draws r trajectory
// indices with replacement, des::RandomStreams(seed, 0) stream "sweep/bootstrap"; the
// 95 % interval is the 2.5 % and 97.5 % quantiles, type 7).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gremlins::analysis {

// Delta = p / (2 (p - 1)) for p levels.
double morris_delta(std::size_t levels);

// The unit points of r trajectories over d coordinates (r (d + 1) rows of d, row-major).
// Preconditions: levels even and >= 2, d >= 1.
std::vector<double> morris_trajectories(std::size_t r, std::size_t d, std::size_t levels,
                                        std::uint64_t seed);

// The elementary effects, r x d row-major (trajectory t's effect of coordinate i at
// t * d + i), from the design's unit points and one output per row. Precondition: `unit`
// is a trajectory design (consecutive rows of a trajectory differ in one coordinate).
std::vector<double> elementary_effects(std::span<const double> unit, std::span<const double> y,
                                       std::size_t d);

struct MorrisEstimate {
  std::vector<double> mu, mu_star, sigma;  // per coordinate
};

struct MorrisAnalysis {
  MorrisEstimate estimate;
  // Per coordinate; NaN without bootstrap.
  std::vector<std::array<double, 2>> mu_ci95, mu_star_ci95, sigma_ci95;
};

// The measures from the elementary effects (r x d, r >= 1).
MorrisEstimate morris_measures(std::span<const double> effects, std::size_t d);

// The measures and their bootstrap intervals over `bootstrap` resamples of trajectories.
MorrisAnalysis analyse_morris(std::span<const double> unit, std::span<const double> y,
                              std::size_t d, std::size_t bootstrap, std::uint64_t seed);

}  // namespace gremlins::analysis
