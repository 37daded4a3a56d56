#include "world/pose_thinning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gremlins::world {

namespace {

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

PoseRecord arc_pose(const PoseRecord& p, double dt) {
  PoseRecord o = p;
  o.t = p.t + dt;
  if (std::abs(p.omega) < 1e-12) {
    o.x += p.v * dt * std::cos(p.theta);
    o.y += p.v * dt * std::sin(p.theta);
    return o;
  }
  const double t2 = p.theta + p.omega * dt, r = p.v / p.omega;
  o.x += r * (std::sin(t2) - std::sin(p.theta));
  o.y -= r * (std::cos(t2) - std::cos(p.theta));
  o.theta = t2;
  return o;
}

PoseRecord blend_pose(const PoseRecord& k, const PoseRecord& j, double t) {
  PoseRecord p = arc_pose(k, t - k.t);
  const PoseRecord q = arc_pose(k, j.t - k.t);
  const double f = (t - k.t) / std::max(1e-9, j.t - k.t);
  p.x += (j.x - q.x) * f;
  p.y += (j.y - q.y) * f;
  p.theta += wrap(j.theta - q.theta) * f;
  return p;
}

std::vector<std::size_t> thin_poses(const std::vector<PoseRecord>& recs, double tolerance_m,
                                    const std::function<PoseRecord(const PoseRecord&)>& quantize) {
  std::vector<std::size_t> keep;
  if (recs.empty()) return keep;
  const auto q = [&](std::size_t i) { return quantize ? quantize(recs[i]) : recs[i]; };
  const double tol_th = std::min(kMaxHeadingToleranceRad, tolerance_m / kHeadingLeverM);
  // The reconstruction from kept a into kept b against the full records a .. b - 1.
  const auto fits = [&](std::size_t a, std::size_t b) {
    const PoseRecord k = q(a), j = q(b);
    for (std::size_t m = a; m < b; ++m) {
      const PoseRecord& r = recs[m];
      const double dt = recs[m + 1].t - r.t;
      // more check points where the record's arc or the reconstruction turns far (too
      // many: the records are kept)
      const double turn = std::max(std::abs(r.omega), std::abs(k.omega)) * dt;
      if (turn > kMaxChecks * kArcCheckTurnRad) return false;
      const int n = kArcChecks + static_cast<int>(std::floor(turn / kArcCheckTurnRad));
      for (int c = m == a ? 1 : 0; c <= n; ++c) {
        const double tau = r.t + dt * c / (n + 1);
        const PoseRecord truth = arc_pose(r, tau - r.t), got = blend_pose(k, j, tau);
        if (std::hypot(got.x - truth.x, got.y - truth.y) > tolerance_m ||
            std::abs(wrap(got.theta - truth.theta)) > tol_th)
          return false;
      }
    }
    return true;
  };
  std::size_t a = 0;
  keep.push_back(0);
  while (a + 1 < recs.size()) {
    std::size_t b = a + 1;
    while (b + 1 < recs.size() && b + 1 - a <= kMaxRun && fits(a, b + 1)) ++b;
    keep.push_back(b);
    a = b;
  }
  return keep;
}

}  // namespace gremlins::world
