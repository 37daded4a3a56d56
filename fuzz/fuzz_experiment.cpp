// Experiment documents with `--set` overrides, through parse_experiment, resolve and a
// bounded run (fuzz_support.hpp gives the input format and the bounds).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  const fuzz::Split in = fuzz::split_input(data, size);
  std::vector<sim::Override> overrides;
  try {
    for (const auto& text : in.overrides) overrides.push_back(sim::parse_override(text));
  } catch (const sim::ConfigError&) {
    return 0;
  } catch (const std::exception& e) {
    fuzz::report("parse_override threw an exception other than ConfigError", &e);
  }
  fuzz::run_bounded(in.document, overrides);
  return 0;
}
