// The ALLIANCE configuration: the input (a JSON value, then optional NUL-separated
// overrides as in fuzz_experiment) becomes the "alliance" group of an alliance-takeover
// or alliance-tasks document (the first byte chooses which), then resolve and a bounded
// run as in fuzz_experiment. Keys outside the group are still reachable through the
// overrides.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  if (size < 1) return 0;
  const bool tasks = (data[0] & 1u) != 0;
  const fuzz::Split in = fuzz::split_input(data + 1, size - 1);
  std::optional<sim::Json> group;
  try {
    // nlohmann-json throws out_of_range for a number beyond double's range even when
    // asked not to throw; the loaders of the program catch it (tested elsewhere). A key
    // given twice is a ConfigError, as in an experiment file.
    group = sim::parse_json_if_valid(in.document, {"fuzz-alliance.json", "alliance"});
  } catch (const sim::Json::exception&) {
    return 0;
  } catch (const sim::ConfigError&) {
    return 0;
  }
  if (!group) return 0;
  sim::Json doc = tasks ? sim::Json{{"kind", "alliance-tasks"},
                                    {"durations_s", {{30, 60, nullptr}, {40, 30, 50}}}}
                        : sim::Json{{"kind", "alliance-takeover"}, {"duration_s", 60}};
  doc["alliance"] = std::move(*group);
  std::vector<sim::Override> overrides;
  try {
    for (const auto& text : in.overrides) overrides.push_back(sim::parse_override(text));
  } catch (const sim::ConfigError&) {
    return 0;
  } catch (const std::exception& e) {
    fuzz::report("parse_override threw an exception other than ConfigError", &e);
  }
  fuzz::run_bounded(doc.dump(), overrides);
  return 0;
}
