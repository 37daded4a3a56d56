#include "sim/runner.hpp"

#include <algorithm>
#include <chrono>

#include "des/run_budget.hpp"
#include "sim/build_info.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

Json resolve_experiment(const ExperimentSpec& spec, const Registry& registry,
                        const ExperimentKind** kind_out) {
  const ExperimentKind* kind = registry.find(spec.kind);
  if (!kind) {
    std::string expected = "one of";
    for (const auto& n : registry.names()) expected += " \"" + n + "\"";
    const std::string near = nearest_key(spec.kind, registry.names());
    if (!near.empty()) expected += " (did you mean \"" + near + "\"?)";
    const Json got = spec.kind;
    spec.source.fail("kind", expected, &got);
  }
  if (kind_out) *kind_out = kind;
  return kind->resolve(spec.params, spec.source);
}

Json run_experiment(const ExperimentSpec& spec, const Registry& registry, TraceWriter* trace,
                    const RunLimits& limits, bool progress) {
  const ExperimentKind* kind = nullptr;
  Json config = resolve_experiment(spec, registry, &kind);
  const auto t0 = std::chrono::steady_clock::now();
  des::RunBudget budget(limits.max_events ? limits.max_events : des::RunBudget::kUnlimited,
                        limits.max_wall_s);
  RunResult result;
  {
    const des::RunBudget::Scope scope(budget);
    result = kind->run(
        config, RunContext{spec.seed, spec.run, trace, progress, std::max(1u, limits.threads)});
  }
  if (trace && !trace->has_header()) trace->header(spec.kind, Json::object());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Json doc = Json::object();
  doc["experiment"] = spec.name;
  doc["kind"] = spec.kind;
  doc["seed"] = spec.seed;
  doc["run"] = spec.run;
  if (!spec.description.empty()) doc["description"] = spec.description;
  doc["config"] = std::move(config);
  doc["metrics"] = std::move(result.metrics);
  if (!result.series.empty()) doc["series"] = std::move(result.series);
  if (!result.reference.empty()) doc["reference"] = std::move(result.reference);
  doc["build"] = {{"version", build_info::version},
                  {"git_describe", build_info::git_describe},
                  {"build_type", build_info::build_type}};
  Json timing = Json::object();
  timing["wall_s"] = wall;
  for (auto& [k, v] : result.timing.items()) timing[k] = v;
  doc["timing"] = std::move(timing);
  return doc;
}

Json without_timing(Json doc) {
  doc.erase("timing");
  return doc;
}

}  // namespace gremlins::sim
