#pragma once
// First zero crossing of a set of margin functions by conservative advancement (Mirtich's
// method, the idea behind Box2D's time of impact): if f_i changes at most at rate L_i, it
// cannot change sign within |f_i(t)| / L_i of t. The evaluator returns, with each value, a
// lower bound `safe_i` on the time f_i needs to change sign from there (built from its
// terms' own rates by SafeMin / SafeMax, so robots that do not move cost no steps), and
// the search steps by max(min_i safe_i, min_step): it never steps over a crossing unless
// two crossings of one f_i are closer together than min_step. A change found within a step
// is refined by bisection to `tol` seconds (the step is short wherever some f_i is near
// zero, so the earliest change in it is the one found).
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

// Time for a term of value v changing at most at `rate` to reach 0 (+inf if it cannot).
inline double safe_time(double v, double rate) {
  return rate > 0 ? std::abs(v) / rate : std::numeric_limits<double>::infinity();
}

// The minimum of terms, with a safe time: while the minimum is > 0 it changes sign when its
// first term does; while it is <= 0, not before every non-positive term has.
struct SafeMin {
  double value = std::numeric_limits<double>::infinity();
  double pos = std::numeric_limits<double>::infinity();  // min of all terms' safe times
  double neg = 0;                                        // max over terms <= 0
  void add(double v, double safe) {
    value = std::min(value, v);
    pos = std::min(pos, safe);
    if (v <= 0) neg = std::max(neg, safe);
  }
  double safe() const { return value > 0 ? pos : neg; }
};

// The maximum of terms: while > 0 it changes sign only after every positive term has;
// while <= 0, as soon as the first term can. add_dominated() records a term known to be
// below the current maximum from a partial evaluation (its value and safe time are lower
// bounds): it only counts for the second case.
struct SafeMax {
  double value = -std::numeric_limits<double>::infinity();
  double pos = 0;                                        // max over terms > 0
  double all = std::numeric_limits<double>::infinity();  // min of all terms' safe times
  void add(double v, double safe) {
    value = std::max(value, v);
    if (v > 0) pos = std::max(pos, safe);
    all = std::min(all, safe);
  }
  void add_dominated(double safe) { all = std::min(all, safe); }
  double safe() const { return value > 0 ? pos : all; }
};

// eval(t, f, safe) fills f and safe (same size n). The vectors are scratch space.
//
// Refinement. Within the bracket [lo, hi] (no change at lo, a change at hi) each trial
// point is classified exactly as bisection would (changed or not, over every f_i), so the
// earliest change is found under the same min_step condition; only the choice of the trial
// point differs: regula falsi on the first changed f_i with the Illinois modification
// (the retained end's value is halved when the same end is kept twice), kept at least
// tol / 2 inside the bracket, with a bisection step whenever two trials failed to halve
// the bracket. Margins that are locally smooth (every world margin is, between kinks of
// its min / max) then need a few evaluations instead of log2(step / tol).
template <class Eval>
Crossing first_crossing(Eval&& eval, double t0, double t1, double min_step, double tol,
                        std::vector<double>& f0, std::vector<double>& f, std::vector<double>& fm,
                        std::vector<double>& safe, std::vector<double>& flo) {
  eval(t0, f0, safe);
  const std::size_t n = f0.size();
  auto changed = [&](const std::vector<double>& g) {
    for (std::size_t i = 0; i < n; ++i)
      if ((g[i] > 0) != (f0[i] > 0)) return static_cast<int>(i);
    return -1;
  };
  flo = f0;
  double t = t0;
  double smallest = std::numeric_limits<double>::infinity();
  for (double v : safe) smallest = std::min(smallest, v);
  while (t < t1) {
    const double tn = std::min(t1, t + std::max(smallest, min_step));
    eval(tn, f, safe);
    int i = changed(f);
    if (i >= 0) {
      double lo = t, hi = tn;
      double glo = flo[i], ghi = f[i];
      int kept = 0;  // +1: hi moved last, -1: lo moved last
      double w_prev = 2 * (hi - lo), w_prev2 = 2 * (hi - lo);
      while (hi - lo > tol) {
        const double w = hi - lo;
        double x = lo + 0.5 * w;
        if (w <= 0.5 * w_prev2 && glo != ghi) x = lo + w * glo / (glo - ghi);
        if (!(x >= lo + 0.5 * tol)) x = lo + 0.5 * tol;
        if (!(x <= hi - 0.5 * tol)) x = hi - 0.5 * tol;
        eval(x, fm, safe);
        const int j = changed(fm);
        if (j >= 0) {
          hi = x;
          f.swap(fm);
          if (j != i) {
            i = j;
            glo = flo[i];
            kept = 0;
          } else if (kept == 1) {
            glo *= 0.5;
          }
          ghi = f[i];
          kept = 1;
        } else {
          lo = x;
          flo.swap(fm);
          glo = flo[i];
          if (kept == -1) ghi *= 0.5;
          kept = -1;
        }
        w_prev2 = w_prev;
        w_prev = w;
      }
      return {hi, lo, changed(f)};
    }
    flo.swap(f);
    smallest = std::numeric_limits<double>::infinity();
    for (double v : safe) smallest = std::min(smallest, v);
    t = tn;
  }
  return {};
}

template <class Eval>
Crossing first_crossing(Eval&& eval, double t0, double t1, double min_step, double tol,
                        std::vector<double>& f0, std::vector<double>& f, std::vector<double>& fm,
                        std::vector<double>& safe) {
  std::vector<double> flo;
  return first_crossing(eval, t0, t1, min_step, tol, f0, f, fm, safe, flo);
}

}  // namespace gremlins::world
