#pragma once
// A sweep's ranges: mapping design coordinates to parameter values (the designs
// themselves: analysis/design.hpp).
//
// Mapping a coordinate u in [0, 1) to a value (RangeAxis::value):
//   {"lo", "hi"}                 lo + u (hi - lo)
//   {"lo", "hi", "log": true}    lo (hi / lo)^u  (lo > 0 required)
//   [c0, c1, ...] (choices)      c_floor(u n), picked by index
//   Integer keys (the base experiment's resolved value there is an integer) are rounded
//   to the nearest integer (half away from zero) and clamped into [lo, hi].
//   A key whose resolved value is an array (one value per behaviour set) gets the one
//   design value repeated for every element: the scalar applies to every set; with
//   "sets": [k, ...] (1-based set numbers) only those elements take the value and the
//   others keep the base experiment's (e.g. every set's lambda but the leader's).

#include <string>
#include <vector>

#include "analysis/design.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

using analysis::DesignMethod;
using analysis::kMaxDesignCoordinates;
using analysis::kMaxSobolDimensions;
using analysis::saltelli_row;
using analysis::Scramble;
using analysis::to_string;
using analysis::unit_points;

// A swept key that may hold one value per behaviour set (ranges, and grid axes with
// "sets"): where the value of a point goes in the base experiment's list.
struct PerSetTarget {
  std::size_t per_set = 0;        // > 0: the key holds this many values (bound from the base)
  std::vector<std::size_t> sets;  // non-empty: only these elements (1-based) take the value
  Json base;                      // the base experiment's list at the key (per_set > 0)

  // `v` placed in the list: repeated for every element, or in `sets` only (the others
  // keep the base's); `v` itself where the key is not per set.
  Json apply(const Json& v) const;
};

struct RangeAxis : PerSetTarget {
  std::string path;  // dotted key of the base experiment
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<Json> choices;  // non-empty: a list of choices, lo/hi unused
  // Bound from the resolved base experiment (see the rules above; per set: PerSetTarget).
  bool integer = false;

  // The value of coordinate u in [0, 1).
  Json value(double u) const;
  // The value before per-set repetition (a number or a choice).
  Json scalar(double u) const;
  // {"lo", "hi", "log"} or the list of choices, for the manifest and the summary.
  Json to_json() const;
};

}  // namespace gremlins::sim
