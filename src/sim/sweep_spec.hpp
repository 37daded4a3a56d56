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
//     "design": {"method": "sobol" | "lhs" | "random", "samples": 512,
//                "scramble": "none" | "digital_shift" | "random_shift"},   (sobol only)
//     "ranges": {                      the design's keys (dotted, not also in the grid)
//       "mac.psi": {"lo": 0.1, "hi": 10, "log": true},
//       "layout": ["ring", "line"]     a list of choices, picked by index
//     },
//     "analysis": {"sensitivity": true, "bootstrap": 1000},
//     "max_events": 10000000,          per run: events over all its kernels (optional)
//     "max_wall_s": 600,               per run: wall-clock safety net (optional)
//     "replications": 10,              runs per point, default 1
//     "seed": 1                        seed of every run, default: the base's seed
//   }
//
// Points are the grid's points (the cartesian product, first key slowest) times the
// design's rows (sim/design.hpp: its samples, or with "analysis": {"sensitivity": true}
// the Saltelli scheme of samples x (d + 2) rows for d ranged keys), grid point major:
// point p is grid point p / rows with design row p % rows. Runs are the points times the
// replications; run index i is point i / replications, replication i % replications.
// The design depends only on the sweep's seed (and, for sobol without scrambling, on
// nothing at all), so every process of an MPI sweep computes the same points.
// Replication r of every grid point uses run index r, so grid points share their random
// numbers wherever their models draw them from the same named streams (common random
// numbers).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/design.hpp"
#include "sim/experiment_spec.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

class Registry;

struct GridAxis {
  std::string path;
  std::vector<Json> values;
};

struct DesignSpec {
  DesignMethod method = DesignMethod::kSobol;
  std::uint64_t samples = 0;
  Scramble scramble = Scramble::kNone;
  bool sensitivity = false;        // Saltelli scheme and Sobol indices in the summary
  std::uint64_t bootstrap = 1000;  // resamples for the indices' intervals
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
  std::optional<DesignSpec> design;  // with `ranges`, or neither
  std::vector<RangeAxis> ranges;
  std::vector<double> unit;      // the design's unit-cube points (samples x columns, row-major)
  std::uint64_t max_events = 0;  // 0: unbounded
  double max_wall_s = 0;         // 0: unbounded

  std::size_t grid_points() const;
  // Rows of the design per grid point (1 without a design).
  std::size_t design_rows() const;
  std::size_t points() const { return grid_points() * design_rows(); }
  std::size_t runs() const { return points() * replications; }
  // {"key": value, ...} of grid point g: grid keys only.
  Json grid_point(std::size_t g) const;
  // {"key": value, ...} of point p: grid keys in grid order, then ranged keys.
  Json point(std::size_t p) const;
  // The experiment of run `index`: the base with the point's values set, the sweep's seed
  // and run = replication.
  ExperimentSpec run_spec(std::size_t index) const;
  // Everything that determines the results, for the resume manifest.
  Json canonical() const;
};

// Throws ConfigError naming the file and key on bad input (load_sweep: also on a key
// given twice in the sweep file or its base file, with the line). `registry` (default: the
// built-in one) resolves the base experiment to learn which ranged keys are integers or
// hold one value per set.
SweepSpec parse_sweep(const Json& doc, const std::string& source_name, const std::string& base_dir,
                      const Registry* registry = nullptr);
SweepSpec load_sweep(const std::string& path, const Registry* registry = nullptr);

}  // namespace gremlins::sim
