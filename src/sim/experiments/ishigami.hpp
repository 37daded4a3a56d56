#pragma once
// Kind "ishigami": the Ishigami-Homma test function (Ishigami and Homma 1990), a model
// with known variance-based sensitivity indices, used to test sweep designs and the
// Sobol analysis (sim/sensitivity.hpp) against exact values.
//
//   y = sin(x1) + a sin^2(x2) + b x3^4 sin(x1)
//
// With x1, x2, x3 independent and uniform on [-pi, pi] and a = 7, b = 0.1 the indices are
// (first order) S1 = 0.3139, S2 = 0.4424, S3 = 0 and (total) T1 = 0.5576, T2 = 0.4424,
// T3 = 0.2437, from the closed forms V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
// V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50).
// With noise_sd = 0 (the default) the model is deterministic: it draws no random numbers,
// so seed and run do not matter. With noise_sd > 0 it adds Gaussian noise of that standard
// deviation (Box-Muller from two uniform draws of the des::RandomStreams stream
// "ishigami/noise/<x1>,<x2>,<x3>" of (seed, run), the inputs written as the hexadecimal
// bit patterns of their doubles): the same (seed, run, point) repeats exactly, while two
// points draw independent noise even at the same run index, as in a model whose every
// event a parameter change reshuffles. It tests how sweeps treat replications (the noise
// is an effect of no key: docs/sweeps.md). The indices above are those of the noise-free
// part; the noise adds noise_sd^2 to V.
// It has no clock and no events; metrics.y is its only output.

#include <cstdint>
#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

struct IshigamiConfig {
  double x1 = 0, x2 = 0, x3 = 0;
  double a = 7.0;
  double b = 0.1;
  double noise_sd = 0;  // additive Gaussian noise (0: none)
};

// y of the Ishigami function at cfg's point (without the noise).
double ishigami(const IshigamiConfig& cfg);

// The noise term of run (seed, run) at cfg's point: noise_sd times a standard normal draw.
double ishigami_noise(const IshigamiConfig& cfg, std::uint64_t seed, std::uint64_t run);

std::unique_ptr<ExperimentKind> make_ishigami_experiment();

}  // namespace gremlins::sim
