#pragma once
// Pieces of parse_sweep (sweep_spec.cpp) that the parser of "arms" (sweep_arms.cpp)
// shares. Not part of the sweep API.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim::sweep_parse {

inline constexpr std::uint64_t kMaxRuns = 100'000'000;

// a * b, or nullopt if it exceeds `limit`.
inline std::optional<std::uint64_t> mul_within(std::uint64_t a, std::uint64_t b,
                                               std::uint64_t limit) {
  if (a != 0 && b > limit / a) return std::nullopt;
  return a * b;
}

void reject_unknown(const Json& obj, const std::vector<std::string>& keys, const ConfigSource& src,
                    const std::string& path);

// The axes of a grid object at key `path` ("grid", "arms[0].grid"): each key a list of
// values or an inclusive {"start", "stop", "step"}.
std::vector<GridAxis> parse_grid_axes(const Json& g, const ConfigSource& src,
                                      const std::string& path);

// The number of points of `axes` (1 for none), or nullopt past `limit`.
std::optional<std::uint64_t> grid_size_within(const std::vector<GridAxis>& axes,
                                              std::uint64_t limit);

// Sets `out[axis.path]` for the axes' point g (first axis slowest).
void put_grid_point(const std::vector<GridAxis>& axes, std::size_t g, Json& out);

// The Morris keys of `design` (sweep_morris.cpp): for method morris reads "trajectories"
// and "levels" into `spec` and returns true; otherwise rejects them and returns false.
bool parse_morris_design(const Json& d, const ConfigSource& src, DesignSpec& spec);

// "analysis.screening" (a Morris design only), after the design.
void parse_screening(const Json& analysis, const ConfigSource& src, SweepSpec& s);

// Checks the size of a Morris design and draws its trajectories into s.unit.
void draw_morris(const Json& doc, const ConfigSource& src, std::uint64_t grid_points, SweepSpec& s);

// The "design" object of canonical() for a Morris design.
Json morris_design_json(const DesignSpec& d);

// The "arms" of the sweep document, if any (after the grid and the replications).
void parse_arms(const Json& doc, const ConfigSource& src, std::uint64_t grid_points, SweepSpec& s);

}  // namespace gremlins::sim::sweep_parse
