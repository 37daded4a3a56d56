#pragma once
// First zero crossing of a set of margin functions by conservative advancement (Mirtich's
// method, the idea behind Box2D's time of impact): if every f_i changes at most at rate L,
// no f_i can change sign within |f_i(t)| / L of t, so stepping by min_i |f_i(t)| / L (but
// at least `min_step`) never steps over a crossing, unless two crossings of one f_i are
// closer together than min_step. A change found within a step is refined by bisection to
// `tol` seconds (the step is short wherever some f_i is near zero, so the earliest change
// in it is the one found).
//
// States: f > 0 and f <= 0. The result is the earliest time in (t0, t1] at which some f_i
// is in another state than at t0: `t` the first time found in the new state, `before` the
// last time found in the old one (t - before <= tol), and `index` the first such i.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace gremlins::world {

struct Crossing {
  double t = std::numeric_limits<double>::infinity();
  double before = std::numeric_limits<double>::infinity();
  int index = -1;
  bool found() const { return index >= 0; }
};

// eval(t, std::vector<double>& out) fills out (size n); L > 0 bounds every |f_i'| on
// [t0, t1]. The three vectors are scratch space.
template <class Eval>
Crossing first_crossing(Eval&& eval, double t0, double t1, double L, double min_step, double tol,
                        std::vector<double>& f0, std::vector<double>& f, std::vector<double>& fm) {
  eval(t0, f0);
  const std::size_t n = f0.size();
  auto changed = [&](const std::vector<double>& g) {
    for (std::size_t i = 0; i < n; ++i)
      if ((g[i] > 0) != (f0[i] > 0)) return static_cast<int>(i);
    return -1;
  };
  double t = t0;
  double smallest = std::numeric_limits<double>::infinity();
  for (double v : f0) smallest = std::min(smallest, std::abs(v));
  while (t < t1) {
    const double tn = std::min(t1, t + std::max(smallest / L, min_step));
    eval(tn, f);
    if (changed(f) >= 0) {
      double lo = t, hi = tn;
      while (hi - lo > tol) {
        const double mid = 0.5 * (lo + hi);
        eval(mid, fm);
        if (changed(fm) >= 0) {
          hi = mid;
          f.swap(fm);
        } else {
          lo = mid;
        }
      }
      return {hi, lo, changed(f)};
    }
    smallest = std::numeric_limits<double>::infinity();
    for (double v : f) smallest = std::min(smallest, std::abs(v));
    t = tn;
  }
  return {};
}

}  // namespace gremlins::world
