#pragma once
// Kind "climb-trials": `trials` independent trials (trial t draws from the streams
// "trial/<t>/robot/<k>/variation", ".../faults" and "trial/<t>/chain/faults" of (seed,
// run)); metrics.outcomes counts the outcome classes of appendix C, metrics.trials lists
// each trial's outcome, cause, stair reached and time, metrics.mean_success_time_s is the
// mean time of the successful climbs (thesis: 4:31-4:32).

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_climb_trials_experiment();

}  // namespace gremlins::sim
