#pragma once
// The MAC experiments' (election, failure-detection, frame) series and trace records: the
// JSON glue of mac::TeamSeries (mac/team_series.hpp) and the trace's MAC records
// (docs/trace.md: `power`, `role`, `mac_join`, `mac_remove`, `mac_frame`).

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mac/team.hpp"
#include "mac/team_series.hpp"
#include "sim/experiment.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

// {"<name>": {"unit", "t_s", "values"}} of the series that have points.
Json series_json(const std::vector<mac::Series>& series);

// Watches a team through its recorder (`rec.forward`) for the run's series, and for its
// trace when the run is traced (ctx.trace: the header {"kind", "robots"} is written
// here). Construct after the team, before the run.
class MacRecording {
 public:
  MacRecording(const std::string& kind, mac::TeamRecorder& rec, const mac::Team& team,
               const RunContext& ctx, std::size_t max_points);
  ~MacRecording();
  MacRecording(const MacRecording&) = delete;
  MacRecording& operator=(const MacRecording&) = delete;
  // The run's "series" at its end.
  Json finish(des::Time end) const;

 private:
  class Trace;
  mac::TeamRecorder& rec_;
  mac::TeamSeries series_;
  std::unique_ptr<Trace> trace_;
};

}  // namespace gremlins::sim
