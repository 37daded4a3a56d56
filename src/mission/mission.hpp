#pragma once
// One Gremlin mission (thesis chapters 5-7) on one des::Simulator: robots powered up
// power_interval_s apart elect a MAC leader over the medium (AR-TDMA over the bit-level
// PHY by default), the first robot powered (the MAC leader, and the first docking
// leader) is driven in front of the stairs by a script (placement; the thesis used
// remote control), the others find it and dock one after another under ALLIANCE (the
// eight behaviour sets of src/behavior, table.hpp), the chain climbs (ClimbTrial on the
// same kernel, starting from the charge left after docking) and decouples at the top.
// The phases are those of figure 5.2: power-up and election, placement, docking,
// climbing, decoupling.
//
// Names (docs/behavior.md, "Mission"): the MAC leader runs the frames; it is the first
// robot powered and is replaced only if it dies (the MAC's own election). The docking
// leader is the robot at the rear of the chain that the next robot docks with; it moves
// back with every dock. The MAC role does not follow the docking leader unless
// mac_follows_docking_leader (the thesis describes no hand-over).
//
// The world is world::World (closed-form motion, contacts, optics geometry, the docking
// predicate), the per-robot energy robot::DrivePlant; the radio uses no positions: every
// link is one equal-SNR cell at snr_db (the 5' x 5' arena is within a few metres), so a
// link's quality does not change as robots move.
//
// Random streams: "mission/placement", "mission/start", "mission/robot/<i>/drive" (slip),
// "mission/robot/<i>/estimate", "mission/robot/<i>/ir", "alliance/update-phase", the
// medium's and, for the climb, "climb/..." (ClimbTrial with prefix "climb/").

#include <cstddef>
#include <cstdint>
#include <functional>

#include "mission/mission_config.hpp"
#include "mission/observer.hpp"
#include "mission/result.hpp"

namespace gremlins::mission {

// Called every 0.5 s of simulated time while the team docks (and before): the mission
// time [s] and the docks so far. For progress lines; it must not touch the mission.
using ProgressFn = std::function<void(double t_s, std::size_t docks)>;

// Runs one mission; the climb only if cfg.climb. `observer` (may be null) hears every
// event as it happens. `threads`: how many threads the run may use (with 2 or more and
// cfg.climb_thread, the climb runs ahead on a second one; the result is the same).
MissionResult run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                          MissionObserver* observer = nullptr, const ProgressFn& progress = {},
                          unsigned threads = 1);

}  // namespace gremlins::mission
