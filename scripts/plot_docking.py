#!/usr/bin/python3
"""Docking time against failed docking attempts (thesis figure 7.9) from a docking-trials
result: metrics.docking_time_by_failures, rows {failed_attempts, mean, sd, ci95, p50, p95, n}
(ci95: the half-width of the 95% interval of the mean, or its [low, high] bounds).

    /usr/bin/python3 scripts/plot_docking.py RESULT.json --out DIR [--name NAME]

Draws the mean with its 95% interval and the median and p95 per number of failed
attempts, the number of docks above each, the least-squares line through the means
weighted by n, and the thesis's slope of about 30 s per failed attempt through the mean
at no failure. Writes DIR/NAME.png (default docking-fig79).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_stats import die, load_results  # noqa: E402


def interval(row):
    ci = row.get("ci95")
    if isinstance(ci, (list, tuple)) and len(ci) == 2 and all(isinstance(v, (int, float)) for v in ci):
        return row["mean"] - ci[0], ci[1] - row["mean"]
    if isinstance(ci, (int, float)):
        return ci, ci
    return 0.0, 0.0


def weighted_fit(rows):
    """(slope, mean x, mean y) of the least-squares line through the rows' means weighted
    by n (the same slope as a fit through every run), or None with fewer than two x."""
    w = [r["n"] for r in rows]
    xs = [r["failed_attempts"] for r in rows]
    ms = [r["mean"] for r in rows]
    sw = sum(w)
    if len(xs) < 2 or sw <= 0:
        return None
    mx = sum(wi * x for wi, x in zip(w, xs)) / sw
    my = sum(wi * y for wi, y in zip(w, ms)) / sw
    sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
    if sxx <= 0:
        return None
    return sum(wi * (x - mx) * (y - my) for wi, x, y in zip(w, xs, ms)) / sxx, mx, my


def weighted_slope(rows):
    fit = weighted_fit(rows)
    return fit[0] if fit else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--out", default=".")
    ap.add_argument("--name", default="docking-fig79")
    a = ap.parse_args()
    try:
        (doc,) = load_results([a.result])
    except ValueError as e:
        die(f"plot_docking.py: {e}")
    rows = doc["metrics"].get("docking_time_by_failures")
    key = "metrics.docking_time_by_failures"
    if not isinstance(rows, list) or not rows:
        die(f"plot_docking.py: {a.result}: key '{key}': expected a list of rows (a docking-trials result)")
    for i, r in enumerate(rows):
        missing = [k for k in ("failed_attempts", "mean", "n") if not isinstance(r.get(k), (int, float))]
        if missing:
            die(f"plot_docking.py: {a.result}: key '{key}[{i}]': expected numbers {missing}")
    rows = sorted((r for r in rows if r["n"] > 0), key=lambda r: r["failed_attempts"])
    xs = [r["failed_attempts"] for r in rows]
    ms = [r["mean"] for r in rows]
    lo, hi = zip(*(interval(r) for r in rows))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.bar(xs, ms, width=0.6, color="C0", alpha=0.35)
    ax.errorbar(xs, ms, yerr=[lo, hi], fmt="o", color="C0", capsize=4, label="mean, 95% CI")
    if all(isinstance(r.get("p50"), (int, float)) for r in rows):
        ax.plot(xs, [r["p50"] for r in rows], "_", color="k", ms=14, label="median")
    if all(isinstance(r.get("p95"), (int, float)) for r in rows):
        ax.plot(xs, [r["p95"] for r in rows], "v", color="C3", ms=5, label="p95")
    # The axis shows every mean, median and p95 and the intervals of bars with n >= 5; the
    # wider intervals of sparse bars (a t interval over 2 runs) run off it, marked by an
    # arrow at the edge.
    tops = [m + h for m, h, r in zip(ms, hi, rows) if r["n"] >= 5] + list(ms)
    tops += [r["p95"] for r in rows if isinstance(r.get("p95"), (int, float))]
    ytop = 1.2 * max(tops)
    ax.set_ylim(0, ytop)
    cut = False
    for x, m, h, r in zip(xs, ms, hi, rows):
        ax.text(x, min(m + h, 0.93 * ytop), f"n={r['n']}", ha="center", va="bottom", fontsize=8)
        if m + h > ytop:
            ax.annotate("", xy=(x, ytop), xytext=(x, 0.9 * ytop), arrowprops={"arrowstyle": "->", "color": "C0"})
            cut = True
    if cut:
        ax.text(0.99, 0.01, "arrows: interval beyond the axis", transform=ax.transAxes, ha="right",
                va="bottom", fontsize=7, color="C0")
    fit = weighted_fit(rows)
    if fit is not None:
        b, mx, my = fit
        ax.plot([xs[0], xs[-1]], [my + b * (xs[0] - mx), my + b * (xs[-1] - mx)], "C0--", lw=1,
                label=f"fit: {b:+.1f} s per failed attempt")
    ax.plot([xs[0], xs[-1]], [ms[0], ms[0] + 30 * (xs[-1] - xs[0])], "k:", lw=1,
            label="thesis: about +30 s per failed attempt")
    ax.set_xticks(xs)
    ax.set_xlabel("failed docking attempts in the run")
    ax.set_ylabel("docking time (s)")
    ax.set_title("Docking time against failed attempts (cf. thesis figure 7.9)")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    out = os.path.join(a.out, a.name + ".png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
