#pragma once
// Shared by the libFuzzer targets (docs/fuzzing.md): how an input is split into an
// experiment document and `--set` overrides, and how a run is kept short.
//
// Input format of the experiment targets: the document text, then zero or more override
// arguments, each introduced by a NUL byte ("doc\0key=value\0key2=value2"), exactly as
// `gremlins run FILE --set key=value` receives them.
//
// Bounding a run: after the document resolves, every run-length parameter that exceeds
// its cap below is forced down through one more override (the same path a user's
// `--set` takes), and the document is resolved again, so the run that follows is short
// (a fraction of a second) whatever the input asked for. The caps shorten runs; they
// do not hide a bad value of any other parameter. libFuzzer's -timeout (scripts/fuzz.sh)
// is the wall-clock guard that reports a run that still does not end as a hang.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/experiment_spec.hpp"
#include "sim/json.hpp"
#include "sim/registry.hpp"
#include "sim/runner.hpp"

namespace gremlins::fuzz {

struct Split {
  std::string document;
  std::vector<std::string> overrides;
};

inline Split split_input(const std::uint8_t* data, std::size_t size) {
  Split out;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  bool first = true;
  for (;;) {
    const std::size_t nul = all.find('\0', start);
    const std::string_view part =
        all.substr(start, nul == std::string_view::npos ? std::string_view::npos : nul - start);
    if (first) {
      out.document = std::string(part);
      first = false;
    } else if (out.overrides.size() < 16) {
      out.overrides.emplace_back(part);
    }
    if (nul == std::string_view::npos) break;
    start = nul + 1;
  }
  return out;
}

// A top-level run-length parameter and the largest value a fuzzed run may use.
struct Cap {
  const char* key;
  double max;
};

// Run length (simulated seconds, counts of robots, trials, packets, events): the keys
// of the built-in kinds that scale a run's cost. Lists of sweep-like values inside one
// run (link's snr_db, ...) are cut to their first element.
inline constexpr Cap kCaps[] = {
    {"duration_s", 2.0}, {"end_time_s", 2.0}, {"lps", 16},      {"events_per_lp", 4},
    {"robots", 4},       {"observers", 3},    {"receivers", 2}, {"trials", 1},
    {"packets", 2},      {"samples", 8},      {"stages", 3},    {"warmup_frames", 2},
    {"data_bytes", 16},
};
inline constexpr const char* kListsCutToOne[] = {"snr_db", "time_constants_s", "preamble_lens"};

// Kinds whose runs are cheap per simulated second get a longer cap, so that a fuzzed run
// reaches their later phases: 40 s of a mission hold its election, the placement and the
// start of docking under ALLIANCE (the first dock ends after about 60 s, the 3-robot
// chain after about 100 s, beyond the cap: 120 s cost about 0.6 s per input under ASan).
struct KindCap {
  const char* kind;
  const char* key;
  double max;
};
inline constexpr KindCap kKindCaps[] = {
    {"mission", "duration_s", 40.0},
    {"docking-trials", "duration_s", 40.0},
};

// The overrides that bound a run of this resolved configuration of kind `kind`.
inline std::vector<sim::Override> bounding_overrides(const sim::Json& resolved,
                                                     const std::string& kind = "") {
  std::vector<sim::Override> out;
  for (auto cap : kCaps) {
    for (const auto& k : kKindCaps)
      if (kind == k.kind && std::string_view(cap.key) == k.key) cap.max = k.max;
    const auto it = resolved.find(cap.key);
    if (it == resolved.end() || !it->is_number() || it->get<double>() <= cap.max) continue;
    sim::Json v = it->is_number_integer() ? sim::Json(static_cast<std::int64_t>(cap.max))
                                          : sim::Json(cap.max);
    out.push_back({cap.key, v, "fuzz bound"});
  }
  for (const char* key : kListsCutToOne) {
    const auto it = resolved.find(key);
    if (it == resolved.end() || !it->is_array() || it->size() <= 1) continue;
    out.push_back({key, sim::Json::array({(*it)[0]}), "fuzz bound"});
  }
  // uart-sync's exhaustive search over sync sequences: one byte at most.
  if (const auto s = resolved.find("search"); s != resolved.end() && s->is_object()) {
    if (const auto m = s->find("max_len"); m != s->end() && m->is_number() && *m > 1)
      out.push_back({"search.max_len", sim::Json(1), "fuzz bound"});
  }
  return out;
}

// Stops the fuzzer with the input's verdict: anything but ConfigError escaping is a
// finding (the command line would print a raw library message instead of ours).
[[noreturn]] inline void report(const char* what, const std::exception* e) {
  std::fprintf(stderr, "fuzz finding: %s%s%s\n", what, e ? ": " : "", e ? e->what() : "");
  std::abort();
}

// Parses, resolves, bounds and runs one experiment document, then serialises the
// result document as `gremlins run` prints it. ConfigError while parsing or resolving is
// the expected outcome of bad input; a ConfigError from the run of a document that
// resolved is a finding too (a constraint `gremlins validate` and a sweep's up-front
// check miss), as is any other exception.
inline void run_bounded(const std::string& document, const std::vector<sim::Override>& overrides) {
  const auto& registry = sim::builtin_registry();
  sim::ExperimentSpec spec;
  try {
    spec = sim::parse_experiment(document, "fuzz.json", overrides);
    const sim::Json resolved = sim::resolve_experiment(spec, registry);
    (void)resolved.dump(2);
    std::vector<sim::Override> all = overrides;
    const auto bounds = bounding_overrides(resolved, spec.kind);
    if (!bounds.empty()) {
      all.insert(all.end(), bounds.begin(), bounds.end());
      spec = sim::parse_experiment(document, "fuzz.json", all);
      (void)sim::resolve_experiment(spec, registry);
    }
  } catch (const sim::ConfigError& e) {
    (void)std::string(e.what());
    return;
  } catch (const std::exception& e) {
    report("exception other than ConfigError", &e);
  }
  try {
    const sim::Json doc = sim::run_experiment(spec, registry);
    (void)doc.dump(2);
  } catch (const sim::ConfigError& e) {
    report("ConfigError from the run of a document that resolved", &e);
  } catch (const std::exception& e) {
    report("exception other than ConfigError", &e);
  }
}

}  // namespace gremlins::fuzz
