#pragma once
// Kind "election": N robots power up, one by one (the thesis's procedure, section 7:
// `interval_s` apart) or all at random instants within `window_s`; the run ends when the
// team is formed (one leader, every robot its member) or at duration_s.
// Metrics: formed, formation_time_s (from the first power-up), formation_after_last_s
// (from the last power-up), leaders_elected, leadership_conflicts (leaders that yielded),
// join_attempts, join_collisions (join slots answered by two or more robots),
// join_failures, frames, frame_period_s (distribution).

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_election_experiment();

}  // namespace gremlins::sim
