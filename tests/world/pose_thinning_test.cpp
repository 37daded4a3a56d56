#include "world/pose_thinning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gremlins::world {
namespace {

// The largest distance between the reader's reconstruction from `keep` and the records'
// arcs, sampled every 10 ms up to the last record.
double worst_error(const std::vector<PoseRecord>& recs, const std::vector<std::size_t>& keep) {
  double worst = 0;
  std::size_t m = 0, k = 0;
  for (double t = recs.front().t; t <= recs.back().t; t += 0.01) {
    while (m + 1 < recs.size() && recs[m + 1].t <= t) ++m;
    while (k + 2 < keep.size() && recs[keep[k + 1]].t <= t) ++k;
    const PoseRecord truth = arc_pose(recs[m], t - recs[m].t);
    const PoseRecord got = blend_pose(recs[keep[k]], recs[keep[k + 1]], t);
    worst = std::max(worst, std::hypot(got.x - truth.x, got.y - truth.y));
  }
  return worst;
}

TEST(PoseThinning, BlendIsExactAtBothEnds) {
  const PoseRecord k{0, 1, 2, 0.5, 0.1, 0.2}, j{3, 1.5, 2.2, 1.0, 0, 0};
  const PoseRecord a = blend_pose(k, j, 0), b = blend_pose(k, j, 3);
  EXPECT_NEAR(a.x, 1, 1e-12);
  EXPECT_NEAR(b.x, 1.5, 1e-12);
  EXPECT_NEAR(b.y, 2.2, 1e-12);
  EXPECT_NEAR(b.theta, 1.0, 1e-12);
}

TEST(PoseThinning, KeepsAStopThatEndsARunBeforeALongWait) {
  // 0.1 m/s for 2 s, a stop held 100 s, then 0.1 m/s again: dropping the stop would draw
  // the robot driving on for 100 s (5 m off half-way)
  const std::vector<PoseRecord> recs{
      {0, 0, 0, 0, 0.1, 0}, {2, 0.2, 0, 0, 0, 0}, {102, 0.2, 0, 0, 0.1, 0}, {104, 0.4, 0, 0, 0, 0}};
  const auto keep = thin_poses(recs, 0.05, {});
  EXPECT_EQ(keep, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_LT(worst_error(recs, keep), 1e-9);
}

TEST(PoseThinning, DropsWhatTheBlendReproducesAndStaysWithinTheTolerance) {
  // a wander: turns and runs changing every 0.4 s, with spins in place
  std::vector<PoseRecord> recs;
  PoseRecord p{0, 1, 1, 0, 0.1, 0};
  for (int i = 0; i < 400; ++i) {
    p.v = (i % 5 == 4) ? 0 : 0.1;
    p.omega = (i % 3 == 0) ? 0.4 : (i % 3 == 1 ? -0.3 : (i % 5 == 4 ? 1.4 : 0.05));
    recs.push_back(p);
    p = arc_pose(p, 0.4);
  }
  for (const double tol : {0.02, 0.05, 0.1}) {
    const auto keep = thin_poses(recs, tol, {});
    EXPECT_LT(keep.size(), recs.size());
    EXPECT_EQ(keep.front(), 0u);
    EXPECT_EQ(keep.back(), recs.size() - 1);
    // the tolerance holds between the check points too (within a tenth of it)
    EXPECT_LE(worst_error(recs, keep), 1.1 * tol) << tol;
  }
  EXPECT_LT(thin_poses(recs, 0.1, {}).size(), thin_poses(recs, 0.02, {}).size());
}

TEST(PoseThinning, ChecksWhatTheReaderDecodes) {
  // a straight run at 0.0974 m/s sampled every second: exact records thin to the first,
  // a 64-record run and the last; a reader that sees x to the nearest 1 cm is up to 5 mm
  // off at most kept records, more than a 2 mm tolerance: few can be dropped
  std::vector<PoseRecord> recs;
  for (int i = 0; i <= 100; ++i) recs.push_back({1.0 * i, 0.0974 * i, 0, 0, 0.0974, 0});
  const auto coarse = [](const PoseRecord& r) {
    PoseRecord q = r;
    q.x = std::round(r.x * 1e2) / 1e2;
    return q;
  };
  EXPECT_EQ(thin_poses(recs, 0.002, {}).size(), 3u);
  EXPECT_GT(thin_poses(recs, 0.002, coarse).size(), 80u);
}

}  // namespace
}  // namespace gremlins::world
