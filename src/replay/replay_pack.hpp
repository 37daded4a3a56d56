#pragma once
// The replay's data: a trace (docs/trace.md, versions 1 and 2) packed into one compact
// JSON document for the HTML replay (replay_page.hpp), docs/trace.md "Replay".
//
// Packing is columnar: every event type becomes a stream whose fields are columns.
//   numbers  {"q": Q, "v": [integers]}  value = integer / Q (Q = 1 for integral columns,
//            1000 otherwise: ms, mm, mrad; charge_ah and a pose's v and omega 1e6);
//            "d": 1 marks a delta-coded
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
//   - a battery record within ReplayOptions::battery_tolerance_v and battery_tolerance_ah
//     of the robot's last kept one is dropped (the page shows the kept one): this removes
//     most pose_rate_hz samples of a slowly discharging robot and loses at most those
//     tolerances;
//   - if the document still exceeds ReplayOptions::budget_bytes, it is packed again at
//     levels k = 1, 2, ... until it fits: pose records are thinned per robot to those
//     that world::thin_poses keeps at the tolerance thin_tolerance_m * 2^(k-1) (the
//     page's blended reconstruction, world::blend_pose, stays that close to the records'
//     arcs; "pose_thin_tolerance_m" of "pack"), and battery records and climb samples
//     closer than 0.5 s * 2^(k-1) to the robot's last kept one (the last kept sample)
//     are dropped ("min_interval_s"). Packing stops early when a level drops nothing more.
//   - the last pose and battery record of every robot and the last climb sample are
//     always kept.
// Nothing else is dropped.

#include <cstddef>
#include <istream>
#include <string>

namespace gremlins::replay {

struct ReplayOptions {
  // Size above which pose and battery records are thinned (bytes of the packed document;
  // the page adds about 40 kB). Default 18e6: the page must stay under 20 MB.
  double budget_bytes = 18e6;
  // Distance below which a pose record counts as predicted by the previous segment (m).
  // Default 1 mm, well below a footprint (0.17 m) and a pixel of a 2 m arena at 800 px.
  double pose_tolerance_m = 1e-3;
  // Pose tolerance of the first thinning level (m); it doubles per level. Default 5 mm,
  // about half a pixel of a 6 m arena drawn 620 px wide.
  double thin_tolerance_m = 5e-3;
  // Change of bus voltage (V) and of charge drawn (Ah) below which a battery record counts
  // as the robot's previous one. Defaults 0.5 mV (the packed quantum is 1 mV) and 0.1 mAh
  // (the page shows whole mAh).
  double battery_tolerance_v = 5e-4;
  double battery_tolerance_ah = 1e-4;
};

struct ReplayStats {
  std::size_t events_read = 0;    // event lines of the trace
  std::size_t events_packed = 0;  // records in the packed document
  std::size_t poses_dropped = 0;  // pose records dropped as predicted or thinned
  double min_interval_s = 0;      // battery and climb-sample thinning interval (0: none)
  double pose_thin_m = 0;         // pose thinning tolerance used (0: none)
  std::size_t bytes = 0;          // size of the packed document
};

// Reads a trace from `in` (`name` is the file name for messages) and returns the packed
// document's JSON text. Throws std::runtime_error with "NAME: line N: ..." on a file that
// is not a trace of version 1 or 2 or has a malformed line, and ConfigError (a
// std::runtime_error too) naming the line on a line that gives a key twice.
std::string pack_trace(std::istream& in, const std::string& name, const ReplayOptions& opt = {},
                       ReplayStats* stats = nullptr);

}  // namespace gremlins::replay
