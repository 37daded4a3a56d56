#pragma once
// The mission kinds' side of one Gremlin mission (mission/mission.hpp): the schema of
// mission::MissionConfig with every default's reason, its cross-field checks, and the
// run as a result document's metrics (mission_json.cpp) with the trace
// (mission_trace.hpp).

#include <algorithm>
#include <cstdint>
#include <string>

#include "mission/mission.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/experiments/climb_types.hpp"
#include "sim/experiments/world_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

class TraceWriter;

using mission::KillRole;
using mission::MissionConfig;
using mission::MissionFaults;
using mission::SearchMode;

// The schema (keys, defaults, reasons) of a mission experiment; docking_trials adds
// `trials` and `threads` and drops the climb's keys.
Schema<MissionConfig> mission_schema(bool docking_trials);
// `params` (a mission document less its reserved keys) with mission::team_settings for
// its `robots` set wherever the document does not set the key, if team_rules is true.
Json apply_team_rules(const Json& params, const ConfigSource& src);
void check_mission(const MissionConfig& c, const ConfigSource& src);

// A fault's outcome as {time_s, robot, event, detail} (robot null when none).
Json fault_event_json(const mission::FaultEvent& e);

// The ALLIANCE parameters docking ran with (the result's and the trace's alliance_as_run).
Json alliance_as_run_json(const mission::AllianceAsRun& a);

// The result as metrics, in the documented key order.
Json mission_metrics(const mission::MissionResult& r);

// Runs one mission; the climb only if cfg.climb. Returns the metrics and fills `timing`
// (if not null). With `progress`, a line on stderr (des::ProgressLine) while docking,
// only when stderr is a terminal.
// `threads`: RunContext::threads (with 2 or more the climb may run ahead on a second one;
// timing's climb_thread says whether it did).
Json run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                 TraceWriter* trace, Json* timing, bool progress = false, unsigned threads = 1);

}  // namespace gremlins::sim
