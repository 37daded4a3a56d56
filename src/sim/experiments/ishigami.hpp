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
// The model is deterministic: it draws no random numbers, so seed and run do not matter.
// It has no clock and no events; metrics.y is its only output.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

struct IshigamiConfig {
  double x1 = 0, x2 = 0, x3 = 0;
  double a = 7.0;
  double b = 0.1;
};

// y of the Ishigami function at cfg's point.
double ishigami(const IshigamiConfig& cfg);

std::unique_ptr<ExperimentKind> make_ishigami_experiment();

}  // namespace gremlins::sim
