#pragma once
// `gremlins describe`: the experiment kinds, and one kind's parameters and metrics, as
// text for people or as JSON for programs (the JSON layout is documented in docs/cli.md).

#include <ostream>

#include "sim/registry.hpp"

namespace gremlins::app {

// Every kind with its summary.
void describe_kinds(const sim::Registry& reg, bool json, std::ostream& out);

// One kind: its own keys first, then each shared group under a heading of its own (text),
// or {"kind", "summary", "params", "groups", "metrics"} (JSON).
void describe_kind(const sim::ExperimentKind& kind, bool json, std::ostream& out);

}  // namespace gremlins::app
