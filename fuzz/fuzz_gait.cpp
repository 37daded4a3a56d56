// Gait tables: input that parses as JSON is the "gait" value of a climb document
// (resolved through the climb kind: a name, "single-leg-N" or a table object, checked
// by behavior::validate); any other input is one transition condition ("1F(1)") for
// behavior::parse_condition, which must format back to a condition that parses the same.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

#include "behavior/gait_table.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<sim::Json> gait;
  try {
    // nlohmann-json throws out_of_range for a number beyond double's range even when
    // asked not to throw; the loaders of the program catch it (tested elsewhere). A key
    // given twice is a ConfigError, as in an experiment file.
    gait = sim::parse_json_if_valid(text, {"fuzz-gait.json", "gait"});
  } catch (const sim::Json::exception&) {
    return 0;
  } catch (const sim::ConfigError&) {
    return 0;
  }
  if (!gait) {
    behavior::GaitCondition c;
    if (!behavior::parse_condition(text, c)) return 0;
    behavior::GaitCondition again;
    if (!behavior::parse_condition(behavior::format_condition(c), again)) std::abort();
    if (again.robot != c.robot || again.sensor != c.sensor || again.actuated != c.actuated)
      std::abort();
    return 0;
  }
  try {
    const sim::Json doc{{"kind", "climb"}, {"gait", std::move(*gait)}};
    const sim::ExperimentSpec spec = sim::make_experiment(doc, "fuzz-gait.json");
    (void)sim::resolve_experiment(spec, sim::builtin_registry()).dump();
  } catch (const sim::ConfigError& e) {
    (void)std::string(e.what());
  } catch (const std::exception& e) {
    fuzz::report("exception other than ConfigError", &e);
  }
  return 0;
}
