// The Morris design's keys in a sweep file (the trajectories: analysis/morris.hpp).
#include "analysis/morris.hpp"
#include "sim/sweep_parse.hpp"

namespace gremlins::sim {

namespace {

// Bounds of the Morris keys.
constexpr std::uint64_t kMinTrajectories = 2;  // sigma needs two
constexpr std::uint64_t kMaxTrajectories = 100'000;
constexpr std::uint64_t kMaxLevels = 1000;

}  // namespace

bool sweep_parse::parse_morris_design(const Json& d, const ConfigSource& src, DesignSpec& spec) {
  if (spec.method != DesignMethod::kMorris) {
    for (const char* k : {"trajectories", "levels"}) {
      if (d.contains(k)) {
        std::string expected = "no \"";
        expected += k;
        expected += "\" unless design.method is \"morris\"";
        src.fail(std::string("design.") + k, expected, &d[k]);
      }
    }
    return false;
  }
  for (const char* k : {"samples", "scramble"}) {
    if (d.contains(k)) {
      std::string expected = "no \"";
      expected += k;
      expected += "\" in a Morris design (it has \"trajectories\" and \"levels\")";
      src.fail(std::string("design.") + k, expected, &d[k]);
    }
  }
  const Json* r = d.contains("trajectories") ? &d["trajectories"] : nullptr;
  if (!r || !r->is_number_unsigned() || r->get<std::uint64_t>() < kMinTrajectories ||
      r->get<std::uint64_t>() > kMaxTrajectories)
    src.fail("design.trajectories", "an integer from 2 to 100000 (10 to 50 is typical)", r);
  spec.trajectories = r->get<std::uint64_t>();
  if (d.contains("levels")) {
    const Json& p = d["levels"];
    if (!p.is_number_unsigned() || p.get<std::uint64_t>() < 2 ||
        p.get<std::uint64_t>() > kMaxLevels || p.get<std::uint64_t>() % 2 != 0)
      src.fail("design.levels", "an even integer from 2 to 1000 (4 is usual)", &p);
    spec.levels = p.get<std::uint64_t>();
  }
  return true;
}

void sweep_parse::parse_screening(const Json& a, const ConfigSource& src, SweepSpec& s) {
  const bool morris = s.design && s.design->method == DesignMethod::kMorris;
  if (!a.contains("screening")) return;
  const Json& v = a["screening"];
  if (!v.is_boolean()) src.fail("analysis.screening", "true or false", &v);
  if (v.get<bool>() && !morris)
    src.fail("analysis.screening", "a sweep with a \"design\" of method \"morris\" and \"ranges\"",
             &v);
  if (morris) s.design->screening = v.get<bool>();
}

void sweep_parse::draw_morris(const Json& doc, const ConfigSource& src, std::uint64_t grid_points,
                              SweepSpec& s) {
  const std::size_t d = s.ranges.size();
  const DesignSpec& spec = *s.design;
  const auto rows = mul_within(spec.trajectories, d + 1, kMaxRuns);
  const auto coords = rows ? mul_within(*rows, d, kMaxDesignCoordinates) : std::nullopt;
  const auto points = rows ? mul_within(*rows, grid_points, kMaxRuns) : std::nullopt;
  if (!coords || !points) {
    std::string expected = "trajectories x (keys + 1) x grid points within 1e8 points (and x ";
    expected += "keys within ";
    expected += std::to_string(kMaxDesignCoordinates);
    expected += " coordinates)";
    src.fail("design.trajectories", expected, &doc["design"]["trajectories"]);
  }
  s.unit = analysis::morris_trajectories(spec.trajectories, d, spec.levels, s.seed);
}

Json sweep_parse::morris_design_json(const DesignSpec& d) {
  return {{"method", "morris"}, {"trajectories", d.trajectories}, {"levels", d.levels}};
}

}  // namespace gremlins::sim
