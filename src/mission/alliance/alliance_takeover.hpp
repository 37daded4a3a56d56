#pragma once
// The takeover scenario (the experiment kind "alliance-takeover"): one performer (robot
// 0) runs a behaviour class of `stages` sets, stage k taking stage_durations_s[k-1]; it
// stalls for ever in stall_stage (1-based; 0 = never), still broadcasting. `observers`
// robots (1..N) watch it over the medium (mission/medium.hpp). At t = 0 the performer has
// just activated stage 1 and every observer's motivation is 0. An observer that becomes
// impatient takes the class over and runs it with the same stage durations (it does not
// stall); when any robot completes the last stage the task is done and nobody activates
// it again (sensory feedback). The run ends when the task is done or at duration_s.
// Random streams: "alliance/update-phase" and the medium's.
// The schema of TakeoverConfig, with its defaults' reasons, and the result as metrics
// are in sim/experiments/alliance_takeover.cpp.

#include <cstdint>
#include <optional>
#include <vector>

#include "behavior/alliance_team.hpp"
#include "behavior/observer.hpp"
#include "mission/alliance/scenario_observer.hpp"
#include "mission/medium.hpp"

namespace gremlins::des {
class ProgressLine;
}

namespace gremlins::mission {

struct TakeoverConfig : MediumConfig {
  std::int64_t observers = 1;
  std::int64_t stages = 5;
  std::vector<double> stage_durations_s = {18, 20, 22, 24, 26};
  std::int64_t stall_stage = 5;
  double duration_s = 600;
  behavior::AllianceConfig alliance;
};

struct TakeoverResult {
  // The first activation of the class by an observer (none: nobody took over) and who.
  std::optional<double> takeover_time_s;
  std::optional<behavior::RobotId> taker;
  // How the performer's attempt ended, and when it acquiesced (if it did).
  std::optional<behavior::EndCause> performer_end;
  std::optional<double> performer_acquiesce_time_s;
  // Activations of the class's first set after t = 0 (more than one: redundant takeovers).
  std::uint64_t class_activations = 0;
  int max_in_class = 0;  // most robots in the class at once
  double overlap_s = 0;  // time with two or more in it
  bool task_done = false;
  std::optional<double> task_done_s;
  std::optional<behavior::RobotId> completed_by;
  std::uint64_t acquiescences = 0;
  std::uint64_t boards_heard = 0;  // first receptions per (receiver, peer, set)
  double broadcast_period_s = 0;   // rho, or the MAC's measured frame period
  // Robots whose controller ran the event-driven path to the end (AllianceParams::
  // event_driven, where the medium and sensing say when inputs change); the others ran
  // every update, the reference path (0 when event_driven is false).
  std::uint64_t event_driven_robots = 0;
  MediumStats medium;
  std::uint64_t kernel_events = 0;
  double simulated_s = 0;
};

// Runs the scenario; `observer` (may be null) hears it as it happens; `progress` (may
// be null) shows the simulated time on a terminal (des/progress.hpp).
TakeoverResult run_alliance_takeover(const TakeoverConfig& cfg, std::uint64_t seed,
                                     std::uint64_t run, ScenarioObserver* observer = nullptr,
                                     des::ProgressLine* progress = nullptr);

}  // namespace gremlins::mission
