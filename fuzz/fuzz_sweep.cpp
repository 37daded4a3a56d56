// Sweep files: parse_sweep (a "base" naming a file is looked up in experiments/) and
// validate_sweep, which resolves every grid point, then the run specs of the first
// points. A grid of more than kMaxPoints points is parsed and counted but not
// validated point by point (validating it is linear in its size, so it would only
// measure time; docs/fuzzing.md).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_spec.hpp"

namespace {
constexpr std::size_t kMaxPoints = 200;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<sim::Json> parsed;
  try {
    // nlohmann-json throws out_of_range for a number beyond double's range even when
    // asked not to throw; the loaders of the program catch it (tested elsewhere). A key
    // given twice is a ConfigError, as from load_sweep.
    parsed = sim::parse_json_if_valid(text, {"fuzz-sweep.json"});
  } catch (const sim::Json::exception&) {
    return 0;
  } catch (const sim::ConfigError&) {
    return 0;
  }
  if (!parsed) return 0;
  const sim::Json& doc = *parsed;
  try {
    const sim::SweepSpec spec = sim::parse_sweep(doc, "fuzz-sweep.json", GREMLINS_EXPERIMENTS_DIR);
    std::size_t values = 1;
    for (const auto& axis : spec.grid) values += axis.values.size();
    for (const auto& arm : spec.arms) {
      for (const auto& axis : arm.grid) values += axis.values.size();
    }
    if (values > kMaxPoints || spec.points() > kMaxPoints) return 0;
    sim::validate_sweep(spec, sim::builtin_registry());
    (void)spec.canonical().dump();
    for (std::size_t p = 0; p < spec.points() && p < 4; ++p) {
      (void)spec.point(p).dump();
      (void)spec.run_spec(spec.run_of_point(p));
    }
  } catch (const sim::ConfigError& e) {
    (void)std::string(e.what());
  } catch (const std::exception& e) {
    fuzz::report("exception other than ConfigError", &e);
  }
  return 0;
}
