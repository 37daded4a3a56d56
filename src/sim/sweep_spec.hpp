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
//            or {"method": "morris", "trajectories": 20, "levels": 4}  (analysis/morris.hpp)
//     "ranges": {                      the design's keys (dotted, not also in the grid)
//       "mac.psi": {"lo": 0.1, "hi": 10, "log": true},
//       "layout": ["ring", "line"]     a list of choices, picked by index
//     },
//     "arms": [                        sub-grids, each crossed with the grid (not with a
//       {"name": "spread",             design): a unique non-empty name,
//        "set": {"start_spread_s": 0}, dotted keys fixed at every point of the arm,
//        "grid": {"robots": [3, 10]},  the arm's own grid (the grid's syntax),
//        "replications": 5}            and its runs per point (default: the sweep's)
//     ],
//     "analysis": {"sensitivity": true, "bootstrap": 1000},   (sobol; "screening": morris)
//     "max_events": 10000000,          per run: events over all its kernels (optional)
//     "max_wall_s": 600,               per run: wall-clock safety net (optional)
//     "replications": 10,              runs per point, default 1
//     "seed": 1                        seed of every run, default: the base's seed
//   }   and "base_overrides", "linked", "replications_by", grid "sets": docs/sweeps.md
//
// Points are the grid's points (the cartesian product, first key slowest) times the
// design's rows (sim/design.hpp: its samples, or with "analysis": {"sensitivity": true}
// the Saltelli scheme of samples x (d + 2) rows for d ranged keys; for morris the
// trajectories x (d + 1) rows), grid point major:
// point p is grid point p / rows with design row p % rows. Runs are the points times the
// replications; run index i is point i / replications, replication i % replications.
// The design depends only on the sweep's seed (and, for sobol without scrambling, on
// nothing at all), so every process of an MPI sweep computes the same points.
// Replication r of every grid point uses run index r, so grid points share their random
// numbers wherever their models draw them from the same named streams (common random
// numbers).
//
// Arms: with "arms" the points are, arm after arm in the file's order, the grid's points
// crossed with the arm's grid points (grid point major: the top-level keys are the
// slowest). A point's object holds the top-level grid keys, then the arm's grid keys,
// then the arm's "set" keys: a plain {dotted key: value} map applied to the base, every
// value that differs between points; the arm's name is beside it ("arm" in results.jsonl
// and summary.json), not in it. Each arm is a contiguous block of run indices, its points
// times its replications; within the block local run j is the arm's local point
// j / replications, replication j % replications. Replication r still uses run index r
// at every point of every arm (common random numbers). A key may appear only once among
// the grid, an arm's grid and the arm's set (nor as a parent or child of another of
// them, which would overwrite it); "arms" beside "design" or "ranges" is not supported.
// A sweep without "arms" numbers its points and runs exactly as before arms existed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/design.hpp"
#include "sim/experiment_spec.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

class Registry;

// A grid key; with "sets" its values go to those sets only (PerSetTarget). broadcast > 0:
// scalars on a key of that many sets, which the kind gives to every set.
struct GridAxis : PerSetTarget {
  std::string path;
  std::vector<Json> values;
  std::size_t broadcast = 0;
};

// "replications_by": {key: {value: replications}}, one entry per key.
struct ReplicationsBy {
  std::string key;
  std::vector<std::pair<Json, std::uint64_t>> counts;
};

// "linked": {key: {"from", "when": [[op, x, value], ...], "else"}}: the key's value at a
// point is the value of the first case whose `from op x` holds, else `otherwise`.
struct LinkedKey {
  struct Case {
    std::string op;
    Json x, value;
  };
  std::string path, from;
  std::vector<Case> cases;
  Json otherwise;
  Json value_for(const Json& from_value) const;
};

// One arm of a sweep with "arms".
struct SweepArm {
  std::string name;
  Json set = Json::object();       // dotted key -> value, the same at every point of the arm
  std::vector<GridAxis> grid;      // crossed with the sweep's grid
  std::uint64_t replications = 1;  // resolved: the arm's own or the sweep's
  std::vector<ReplicationsBy> replications_by;
  std::size_t grid_points() const;
};

struct DesignSpec {
  DesignMethod method = DesignMethod::kSobol;
  std::uint64_t samples = 0;  // sobol, lhs, random
  Scramble scramble = Scramble::kNone;
  std::uint64_t trajectories = 0, levels = 4;  // morris
  bool sensitivity = false;                    // Saltelli scheme and Sobol indices in the summary
  bool screening = false;                      // Morris elementary effects in the summary
  std::uint64_t bootstrap = 1000;              // resamples for the indices' intervals
};

class SweepSpec {
 public:
  std::string name;
  std::string description;
  std::string source;       // the sweep file, for messages
  std::string base_source;  // the base experiment's file, or "<sweep file> (base)"
  Json base = Json::object();
  std::vector<GridAxis> grid;
  std::vector<SweepArm> arms;      // empty: one block of grid x design points
  std::uint64_t replications = 1;  // without arms: of every point; with arms: the default
  std::uint64_t seed = 1;
  std::optional<DesignSpec> design;  // with `ranges`, or neither
  std::vector<RangeAxis> ranges;
  std::vector<double> unit;      // the design's unit-cube points (samples x columns, row-major)
  std::uint64_t max_events = 0;  // 0: unbounded
  double max_wall_s = 0;         // 0: unbounded
  // "base_overrides", then --set (the later wins), applied before every point's values.
  std::vector<Override> base_overrides;
  std::vector<LinkedKey> linked;
  std::vector<ReplicationsBy> replications_by;
  // With a "replications_by": run_offsets[p] is point p's first run, back() all runs.
  std::vector<std::size_t> run_offsets;

  std::size_t grid_points() const;
  // Rows of the design per grid point (1 without a design).
  std::size_t design_rows() const;
  // Points and runs in all (over every arm).
  std::size_t points() const;
  std::size_t runs() const;
  // The arm of point p, or nullptr for a sweep without arms.
  const SweepArm* arm_of_point(std::size_t p) const;
  std::size_t replications_of_point(std::size_t p) const;
  // The run index of replication r of point p, and the inverse.
  std::size_t run_of_point(std::size_t p, std::size_t r = 0) const;
  std::size_t point_of_run(std::size_t index) const;
  std::size_t replication_of_run(std::size_t index) const;
  // {"key": value, ...} of grid point g: grid keys only.
  Json grid_point(std::size_t g) const;
  // {"key": value, ...} of point p: grid keys in grid order, then ranged keys (with arms:
  // the grid keys, the arm's grid keys, the arm's set keys).
  Json point(std::size_t p) const;
  // The experiment of run `index`: the base with the point's values set, the sweep's seed
  // and run = replication_of_run(index).
  ExperimentSpec run_spec(std::size_t index) const;
  // Everything that determines the results, for the resume manifest.
  Json canonical() const;
  // The arms as in canonical(): [{"name", "set", "grid", "replications"}, ...].
  Json arms_json() const;
  // The keys base_overrides, linked, replications_by and broadcasts ({"grid.KEY": sets}
  // of the grid keys whose scalars go to every set) of canonical(), when not empty.
  void put_extras(Json& out) const;

 private:
  // The arm holding point (or, with of_run, run) i: its index, first point and first run.
  struct ArmBlock {
    std::size_t arm, first_point, first_run;
  };
  ArmBlock arm_block(std::size_t i, bool of_run) const;
  Json arm_point(std::size_t p) const;
  Json plain_point(std::size_t p) const;  // of a sweep without arms, before linked keys
};

// Throws ConfigError naming the file and key on bad input (load_sweep: also on a key
// given twice in the sweep file or its base file, with the line). `registry` (default: the
// built-in one) resolves the base experiment to learn which ranged keys are integers or
// hold one value per set.
// `overrides` (the command line's --set) are applied to the base after the file's
// "base_overrides"; a key the sweep varies is an error.
SweepSpec parse_sweep(const Json& doc, const std::string& source_name, const std::string& base_dir,
                      const Registry* registry = nullptr,
                      const std::vector<Override>& overrides = {});
SweepSpec load_sweep(const std::string& path, const Registry* registry = nullptr,
                     const std::vector<Override>& overrides = {});

}  // namespace gremlins::sim
