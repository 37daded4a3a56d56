#pragma once
// Running a sweep: every run of a SweepSpec, on local threads (here) or across MPI ranks
// (src/cluster), into an output folder that survives crashes.
//
// Output folder
//   sweep.json     the canonical sweep (base, grid, arms, replications, seed); a resumed
//                  sweep must match it
//   results.jsonl  one line per run, in run-index order whatever the number of jobs:
//                  {"index", "point_index", ["arm"], "point", "replication", "status": "ok",
//                   ...the full result document of `gremlins run`}
//                  or {"index", "point_index", ["arm"], "point", "replication",
//                   "status": "failed", "error", ["stopped": "max_events" | "max_wall_s"],
//                   "experiment", "kind", "seed", "run"}. "arm" (the arm's name) only in a
//                  sweep with arms. A run stopped by the sweep's max_events or max_wall_s
//                  is a failed run with "stopped" naming the bound.
//                  Each line goes out in one write(2) on an O_APPEND descriptor; on resume
//                  a torn last line is cut off, so a crash never leaves a torn line behind.
//   summary.json   the sweep (with arms: "arms", each {"name", "set", "grid",
//                  "replications"}), then per point ("point_index", ["arm"], "point") and
//                  numeric metric: n, mean, sd, 95% CI, quantiles and
//                  "missing" (runs where the metric was null, absent or the run failed);
//                  booleans count as 0/1, so their mean is a rate; categorical metrics
//                  {"n", "counts": {value: runs}, "missing"}. With a sensitivity
//                  analysis also "sensitivity" (no grid, or a grid of one point) and
//                  "sensitivity_by_point" (with a grid): per metric and ranged key
//                  {"first", "total", "first_ci95", "total_ci95"}, or {"nulls": count}
//                  for a metric with missing values (sim/sensitivity.hpp).
//   summary.csv    the same, one row per (point, metric): point_index, [arm], a column
//                  per key of any point (empty where a point lacks the key), metric, stats,
//                  counts (JSON text, categorical metrics only; their stats are empty)
//
// Determinism: lines depend only on the spec (and the binary), except their "timing"
// objects; resuming after a crash gives the same lines as an uninterrupted sweep because
// lines are kept in index order and a resumed sweep starts at the first missing index.

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "sim/registry.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim {

// Resolves every grid point's experiment: bad input is a ConfigError before anything runs.
void validate_sweep(const SweepSpec& spec, const Registry& registry);

struct RunLine {
  std::string text;  // the results.jsonl line, without newline
  bool failed = false;
};

// The line of run `index`. A model failure is a "failed" line, never an exception.
RunLine execute_run(const SweepSpec& spec, std::size_t index, const Registry& registry,
                    unsigned threads = 1);

// Progress on stderr: a redrawn bar when stderr is a terminal, otherwise a line every
// `line_interval_s` seconds; nothing on stdout.
class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done, bool enabled, double line_interval_s = 5);
  void update(std::size_t done, std::size_t failed);
  void finish(std::size_t done, std::size_t failed);

 private:
  void draw(std::size_t done, std::size_t failed, bool final);
  std::size_t total_, start_done_;
  bool enabled_, tty_;
  double interval_s_;
  double started_, last_draw_ = -1e9;
};

class SweepOutput {
 public:
  // Creates the folder and the manifest, or (resume) checks the manifest and reads the
  // complete lines already written. Without resume an existing results.jsonl is an error.
  SweepOutput(const SweepSpec& spec, const std::string& dir, bool resume);
  ~SweepOutput();
  SweepOutput(const SweepOutput&) = delete;
  SweepOutput& operator=(const SweepOutput&) = delete;

  // Lines already present: runs [0, first_missing()) are done.
  std::size_t first_missing() const { return next_; }
  // Thread-safe. Lines are buffered until every earlier index has been delivered.
  void deliver(std::size_t index, RunLine line);
  std::size_t written() const;
  std::size_t failed() const;
  // Writes summary.json and summary.csv from results.jsonl.
  void finish();

  const std::string& dir() const { return dir_; }

 private:
  void write_line(const std::string& line);

  const SweepSpec& spec_;
  std::string dir_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::size_t next_ = 0;
  std::size_t failed_ = 0;
  std::map<std::size_t, RunLine> pending_;
};

struct SweepReport {
  std::size_t runs = 0;
  std::size_t resumed = 0;  // runs found done in the folder
  std::size_t failed = 0;
  double wall_s = 0;
};

// Runs the missing runs on `jobs` threads.
SweepReport run_sweep_local(const SweepSpec& spec, const Registry& registry, unsigned jobs,
                            SweepOutput& out, Progress& progress);

// The summary document of a results.jsonl file.
// Categorical metrics (ExperimentKind::categorical_metrics of `registry`, default the
// built-in one, and every metric with a string value) get {"n", "counts", "missing"}.
Json summarize_sweep(const SweepSpec& spec, const std::string& results_path,
                     const Registry* registry = nullptr);
std::string summary_csv(const Json& summary);

}  // namespace gremlins::sim
