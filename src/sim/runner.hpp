#pragma once
// Runs one experiment and assembles its result document:
//   experiment, kind, seed, run, [description], config (fully resolved), metrics,
//   [series], [reference], build {version, git_describe, build_type}, timing {wall_s, ...}.
// Everything but "timing" depends only on the spec and the binary, so two runs of the
// same file, seed and run index print byte-identical documents outside "timing".

#include "sim/experiment_spec.hpp"
#include "sim/json.hpp"
#include "sim/registry.hpp"

namespace gremlins::sim {

// Looks up the kind and resolves the parameters; throws ConfigError on bad input.
Json resolve_experiment(const ExperimentSpec& spec, const Registry& registry,
                        const ExperimentKind** kind_out = nullptr);

// `trace`: where the run writes its trace (gremlins run --trace), or null.
// `limits`: bounds on the run (sweeps' "max_events" and "max_wall_s"), 0 meaning none.
// They bound the events of every des::Simulator the run constructs
// (des/run_budget.hpp); a run that exceeds one throws des::BudgetExceeded. Models that
// run without the event kernel are not bounded by them.
// `threads`: how many threads the run may use (RunContext::threads); results never
// depend on it.
struct RunLimits {
  std::uint64_t max_events = 0;
  double max_wall_s = 0;
  unsigned threads = 1;
};

// `progress`: the kind may show progress on stderr (RunContext::progress).
Json run_experiment(const ExperimentSpec& spec, const Registry& registry,
                    TraceWriter* trace = nullptr, const RunLimits& limits = {},
                    bool progress = false);

// The same document without "timing": the part that must be reproducible.
Json without_timing(Json doc);

}  // namespace gremlins::sim
