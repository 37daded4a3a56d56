#pragma once
// An experiment kind: a named, parameterised model run. Kinds are listed explicitly in
// the registry (registry.cpp); there is no self-registration.
//
// A kind resolves its parameters (validate, fill defaults) and runs from the resolved
// JSON. run() returns "metrics", which must depend only on (resolved config, seed, run),
// and "timing", for whatever varies from run to run (wall time, rates). The runner adds
// wall_s itself.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/json.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

class TraceWriter;

struct RunContext {
  std::uint64_t seed = 1;
  std::uint64_t run = 0;
  // Set by `gremlins run --trace PATH`: the kind writes its header and change points
  // there (trace.hpp); null otherwise, and then tracing must cost nothing.
  TraceWriter* trace = nullptr;
  // Set by `gremlins run` (not by sweeps): a kind that can run longer than a few seconds
  // shows progress on stderr if it is a terminal (des/progress.hpp); never in results.
  bool progress = false;
  // How many threads the run may use: `gremlins run` gives it the machine's, a sweep its
  // share (hardware threads / jobs). A kind may run parts of one run side by side with
  // it; its results must not depend on it (how it ran goes under timing).
  unsigned threads = 1;
};

struct RunResult {
  Json metrics = Json::object();
  Json timing = Json::object();
  // Constants the metrics are compared with (published figures): written as the
  // document's top-level "reference" block when not empty, so that sweeps, which
  // summarise "metrics", do not summarise constants.
  Json reference = Json::object();
  // Time series, {"<name>": {"unit", "t_s", "values"}} (docs/trace.md, "Series in
  // results"): written as the document's top-level "series" after "metrics" when not
  // empty; sweeps carry it in results.jsonl and do not summarise it.
  Json series = Json::object();
};

class ExperimentKind {
 public:
  virtual ~ExperimentKind() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;
  virtual std::vector<ParamInfo> params() const = 0;
  // The shared parameter groups that params() names in ParamInfo::group, with what each
  // holds, for describe's headings (none: the headings give the path alone).
  virtual std::vector<ParamGroup> param_groups() const { return {}; }
  // Validates `params` (the experiment document less its reserved keys) and returns the
  // fully resolved configuration. Throws ConfigError.
  virtual Json resolve(const Json& params, const ConfigSource& src) const = 0;
  // Runs from a configuration returned by resolve().
  virtual RunResult run(const Json& resolved, const RunContext& ctx) const = 0;
  // Keys `params` sets whose value the model replaces at run time: "key: what runs
  // instead" (`gremlins validate` prints them as warnings).
  virtual std::vector<std::string> overridden(const Json& /*params*/) const { return {}; }
  // The metrics run() reports, {name, meaning}, for describe (none: not listed).
  virtual std::vector<std::pair<std::string, std::string>> metric_docs() const { return {}; }
  // Dotted metric paths that hold ids, outcomes or names: sweep summaries count their
  // values instead of averaging them (metrics with string values are categorical anyway).
  virtual std::vector<std::string> categorical_metrics() const { return {}; }
};

// The usual shape of a kind: a typed config struct with a schema and a run function.
template <class Cfg>
class TypedExperiment : public ExperimentKind {
 public:
  std::vector<ParamInfo> params() const override { return schema().params(); }
  std::vector<ParamGroup> param_groups() const override { return schema().param_groups(); }
  Json resolve(const Json& params, const ConfigSource& src) const override {
    return schema().emit(schema().parse(params, src));
  }
  RunResult run(const Json& resolved, const RunContext& ctx) const override {
    return run_typed(schema().parse(resolved, ConfigSource("<resolved config>")), ctx);
  }

 protected:
  // The kind's parameters and the constraints between them (Schema::check), all checked
  // when the document is resolved, so `validate` and a sweep's up-front check catch them.
  virtual const Schema<Cfg>& schema() const = 0;
  virtual RunResult run_typed(const Cfg& cfg, const RunContext& ctx) const = 0;
};

}  // namespace gremlins::sim
