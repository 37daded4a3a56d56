#pragma once
// Kind "alliance-takeover": the takeover scenario of mission/alliance/alliance_takeover.hpp
// (a performer stalls in a staged behaviour class; observers watch it over the medium,
// "ideal" or "mac", and take the class over). This file's kind adds the schema and writes
// the result as metrics.
// Metrics: takeover_time_s (first activation of the class by an observer; null if
// none), taker, performer_acquiesce_time_s and performer_end (how its attempt ended),
// class_activations (activations of the class's first set after t = 0: more than one
// means redundant takeovers), max_in_class (most robots in the class at once),
// overlap_s (time with two or more in it), task_done, task_done_s, completed_by,
// acquiescences, boards_heard (first receptions per (receiver, peer, set)),
// broadcast_period_s (rho, or the MAC's measured frame period), simulated_s.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_alliance_takeover_experiment();

}  // namespace gremlins::sim
