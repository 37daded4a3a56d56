#pragma once
// The replay's data: a trace (docs/trace.md, versions 1 and 2) packed into one compact
// JSON document for the HTML replay (replay_page.hpp), docs/trace.md "Replay".
//
// Packing is columnar: every event type becomes a stream whose fields are columns.
//   numbers  {"q": Q, "v": [integers]}  value = integer / Q (Q = 1 for integral columns,
//            1000 otherwise: ms, mm, mrad; charge_ah 1e6); "d": 1 marks a delta-coded
//            column (time: each integer is the difference to the previous one)
//   strings  {"s": [distinct values], "i": [indices]}
//   booleans {"q": 1, "bool": 1, "v": [0 or 1]}
//   other    {"a": [values as written]} (arrays such as lifts or slots, mixed columns)
// A record without a field gets null in an "a" column (the column falls back to "a").
//
// Decimation (stated in the page and in "pack" of the document):
//   - a pose record that the arc from the robot's last kept record predicts within
//     ReplayOptions::pose_tolerance_m (and 1 mrad), at the same (v, omega), is dropped:
//     this removes the pose_rate_hz samples of an unchanged segment and loses nothing;
//   - if the document still exceeds ReplayOptions::budget_bytes, pose and battery records
//     closer than a minimum interval to the robot's last kept one are dropped, the
//     interval doubling from 0.5 s until the document fits; the page then blends the arc
//     into the next kept record, so positions stay continuous but are approximate.
//   - the last pose and battery record of every robot is always kept.
// Nothing else is dropped.

#include <cstddef>
#include <istream>
#include <string>

namespace gremlins::sim {

struct ReplayOptions {
  // Size above which pose and battery records are thinned (bytes of the packed document;
  // the page adds about 40 kB). Default 18e6: the page must stay under 20 MB.
  double budget_bytes = 18e6;
  // Distance below which a pose record counts as predicted by the previous segment (m).
  // Default 1 mm, well below a footprint (0.17 m) and a pixel of a 2 m arena at 800 px.
  double pose_tolerance_m = 1e-3;
};

struct ReplayStats {
  std::size_t events_read = 0;    // event lines of the trace
  std::size_t events_packed = 0;  // records in the packed document
  std::size_t poses_dropped = 0;  // pose records dropped as predicted or thinned
  double min_interval_s = 0;      // thinning interval finally used (0: none)
  std::size_t bytes = 0;          // size of the packed document
};

// Reads a trace from `in` (`name` is the file name for messages) and returns the packed
// document's JSON text. Throws std::runtime_error with "NAME: line N: ..." on a file that
// is not a trace of version 1 or 2 or has a malformed line.
std::string pack_trace(std::istream& in, const std::string& name, const ReplayOptions& opt = {},
                       ReplayStats* stats = nullptr);

}  // namespace gremlins::sim
