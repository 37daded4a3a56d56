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

// A key the sweep sets, with the path that names it in the sweep file.
struct KeyAt {
  std::string key;             // dotted key of the base
  std::string path;            // "grid.robots", "arms[1].set.robots"
  std::vector<Json> values;    // the values it takes (none for a numeric range)
  std::size_t arm = SIZE_MAX;  // the arm it belongs to, SIZE_MAX: every point
};
// True if dotted key `inner` lies inside `outer` ("mac.psi" inside "mac").
bool nested(const std::string& inner, const std::string& outer);
// The value at dotted `path` of a resolved configuration, or nullptr.
const Json* find_path(const Json& doc, const std::string& path);
// The grid as written to the manifest and the summary: {key: [values]}, or
// {key: {"values", "sets"}} for an axis with sets.
Json grid_json(const std::vector<GridAxis>& axes);
// {key: {"value": replications}} of a "replications_by".
Json replications_by_json(const std::vector<ReplicationsBy>& rb);

// The behaviour set numbers (1-based, distinct) of a "sets" list at `path`.
std::vector<std::size_t> parse_sets(const Json& ss, const ConfigSource& src,
                                    const std::string& path);
// Binds `t` to `v`, the resolved base's value at its key (nullptr: absent): a list makes
// the key per set. "sets" on a key that is not a list, or past the list's length, is an
// error at `path` ("ranges.x.sets"). Returns the element that gives the key's type.
const Json* bind_per_set(PerSetTarget& t, const Json* v, const ConfigSource& src,
                         const std::string& path);

// The file's "base_overrides" then `cli` (the later wins), before the grid is read.
void parse_base_overrides(const Json& doc, const ConfigSource& src,
                          const std::vector<Override>& cli, SweepSpec& s);
// After the arms and ranges: "linked", "replications_by" and the overrides' conflicts.
void parse_links(const Json& doc, const ConfigSource& src, SweepSpec& s);
// Binds grid axes with "sets" and notes broadcasts, from the resolved base.
void bind_grid(const Json& resolved, const ConfigSource& src, SweepSpec& s);

}  // namespace gremlins::sim::sweep_parse
