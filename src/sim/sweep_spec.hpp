#pragma once
// A sweep file: a base experiment, a grid of parameter values and a replication count.
//
//   {
//     "sweep": "name",                 optional, default: the file name without .json
//     "description": "...",            optional
//     "base": "phold.json" | {...},    an experiment file (relative to the sweep file's
//                                      folder) or an inline experiment document
//     "grid": {                        dotted keys of the base document; each a list of
//       "lps": [100, 1000],            values or an inclusive {"start","stop","step"}
//       "lookahead_s": {"start": 0.1, "stop": 0.5, "step": 0.2}
//     },
//     "replications": 10,              runs per grid point, default 1
//     "seed": 1                        seed of every run, default: the base's seed
//   }
//
// Runs are the cartesian product of the grid (the first key varies slowest) times the
// replications; run index i is grid point i / replications, replication i % replications.
// Replication r of every grid point uses run index r, so grid points share their random
// numbers wherever their models draw them from the same named streams (common random
// numbers).

#include <cstdint>
#include <string>
#include <vector>

#include "sim/experiment_spec.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

struct GridAxis {
  std::string path;
  std::vector<Json> values;
};

class SweepSpec {
 public:
  std::string name;
  std::string description;
  std::string source;       // the sweep file, for messages
  std::string base_source;  // the base experiment's file, or "<sweep file> (base)"
  Json base = Json::object();
  std::vector<GridAxis> grid;
  std::uint64_t replications = 1;
  std::uint64_t seed = 1;

  std::size_t points() const;
  std::size_t runs() const { return points() * replications; }
  // {"key": value, ...} of grid point p, in grid order.
  Json point(std::size_t p) const;
  // The experiment of run `index`: the base with the point's values set, the sweep's seed
  // and run = replication.
  ExperimentSpec run_spec(std::size_t index) const;
  // Everything that determines the results, for the resume manifest.
  Json canonical() const;
};

// Throws ConfigError naming the file and key on bad input.
SweepSpec parse_sweep(const Json& doc, const std::string& source_name, const std::string& base_dir);
SweepSpec load_sweep(const std::string& path);

}  // namespace gremlins::sim
