#pragma once
// Error-bounded thinning of one robot's pose records for the HTML replay (docs/trace.md
// "Replay"). A pose record (t, x, y, theta, v, omega) starts an arc: the robot's pose at
// a later t' (until the next record) is the arc from it after t' - t (the trace's
// definition). A reader that has only some of the records reconstructs the pose between
// two kept records k and j as the arc from k plus a blend that closes, linearly in time,
// the gap between where that arc ends at t_j and record j (blend_pose): continuous, and
// exact at every kept record.
//
// thin_poses keeps, greedily from the first record, the farthest next record (at most
// kMaxRun records on) such that the blended reconstruction stays within `tolerance_m` of
// the full records' arcs (and the heading within tolerance_m / kHeadingLeverM, at most
// kMaxHeadingToleranceRad) at every dropped record and at check points inside every arc
// (kArcChecks, more where the arcs turn far). The check uses the kept records as the reader decodes
// them (`quantize`), so the bound holds for what is drawn. What it ignores: between check points
// the error is not evaluated (it is smooth there; the check points are dense enough that it exceeds
// the tolerance by a small fraction of it at most), and the first and last records are always kept.

#include <cstddef>
#include <functional>
#include <vector>

namespace gremlins::world {

struct PoseRecord {
  double t = 0, x = 0, y = 0, theta = 0, v = 0, omega = 0;
};

// The pose on the arc from `p` after dt (straight for omega = 0).
PoseRecord arc_pose(const PoseRecord& p, double dt);

// The reader's pose at t in [k.t, j.t]: the arc from k, blended into j.
PoseRecord blend_pose(const PoseRecord& k, const PoseRecord& j, double t);

// The heading error that counts as far as a distance: lever arm (m), about half the
// footprint's length (a heading error of e rad moves its ends by e * lever).
inline constexpr double kHeadingLeverM = 0.1;
// ... but never more than this (rad, 20 degrees).
inline constexpr double kMaxHeadingToleranceRad = 0.35;
// Check points inside each arc of the full records (besides its ends), plus one per
// kArcCheckTurnRad of turn of that arc or of the reconstruction's arc over it; a run
// that would need more than kMaxChecks of them is not thinned.
inline constexpr int kArcChecks = 3;
inline constexpr double kArcCheckTurnRad = 0.25;
inline constexpr int kMaxChecks = 256;
// At most this many records are dropped between two kept ones (bounds the work).
inline constexpr std::size_t kMaxRun = 64;

// Indices (into `recs`, in time order) of the records to keep. `quantize` maps a record
// to what the reader decodes (identity if empty).
std::vector<std::size_t> thin_poses(const std::vector<PoseRecord>& recs, double tolerance_m,
                                    const std::function<PoseRecord(const PoseRecord&)>& quantize);

}  // namespace gremlins::world
