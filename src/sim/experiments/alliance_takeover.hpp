#pragma once
// Kind "alliance-takeover": one performer (robot 0) runs a behaviour class of `stages`
// sets, stage k taking stage_durations_s[k-1]; it stalls for ever in stall_stage
// (1-based; 0 = never), still broadcasting. `observers` robots (1..N) watch it over the
// medium ("ideal" or "mac"). At t = 0 the performer has just activated stage 1 and every
// observer's motivation is 0. An observer that becomes impatient takes the class over and
// runs it with the same stage durations (it does not stall); when any robot completes
// the last stage the task is done and nobody activates it again (sensory feedback).
// The run ends when the task is done or at duration_s.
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
