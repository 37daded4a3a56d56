#!/usr/bin/python3
"""Plot a sweep's summary.json: one PNG per metric, the metric's mean against one swept
parameter (x), one line per value of another (--lines), with 95% confidence bars.
Remaining grid keys must be fixed with --where KEY=VALUE (or have a single value).

Writes DIR/SWEEP_METRIC[_KEY=VALUE...].png for each metric (the --where values are part of
the name, so two slices of one sweep never overwrite each other; scripts/plot_sweep_map.py
names its files the same way), or DIR/NAME.png with --name NAME and one --metric
(DIR/NAME_METRIC.png with several). Prints each path it writes.

  /usr/bin/python3 scripts/plot_sweep.py out/sweep-phold/summary.json --x lookahead_s --lines lps \
      --metric events_per_simulated_s --out docs/figures
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_stats import die, figure_stem, safe_name  # noqa: E402


def parse_where(items):
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            die(f"plot_sweep.py: --where {item}: expected KEY=VALUE")
        out[key] = json.loads(value) if value[:1] in "-0123456789[{\"tfn" else value
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary", help="summary.json written by gremlins sweep")
    ap.add_argument("--x", required=True, help="grid key on the x axis")
    ap.add_argument("--lines", help="grid key drawn as one line per value")
    ap.add_argument("--metric", action="append", help="metric to plot (repeatable; default: all)")
    ap.add_argument("--where", action="append", default=[], help="fix another grid key: KEY=VALUE")
    ap.add_argument("--logx", action="store_true")
    ap.add_argument("--logy", action="store_true")
    ap.add_argument("--out", default=".", help="folder for the PNG files")
    ap.add_argument("--name", help="file stem instead of SWEEP_METRIC[_KEY=VALUE...]")
    args = ap.parse_args()

    with open(args.summary) as f:
        summary = json.load(f)
    # A grid key with "sets" is {"values", "sets"}: its values are what the points hold.
    grid = {k: v["values"] if isinstance(v, dict) else v for k, v in summary["grid"].items()}
    for key in [args.x] + ([args.lines] if args.lines else []):
        if key not in grid:
            die(f"plot_sweep.py: {args.summary}: '{key}' is not a grid key (grid: {', '.join(grid)})")
    where = parse_where(args.where)
    free = [k for k in grid if k not in (args.x, args.lines) and k not in where and len(grid[k]) > 1]
    if free:
        die(f"plot_sweep.py: {args.summary}: fix the other grid keys with --where: {', '.join(free)}")

    points = [p for p in summary["points"] if all(p["point"].get(k) == v for k, v in where.items())]
    # Categorical metrics (ids, outcomes: "counts" per value, no mean) are not plotted.
    metrics = args.metric or sorted({m for p in points for m, st in p["metrics"].items()
                                     if "counts" not in st})
    os.makedirs(args.out, exist_ok=True)
    for metric in metrics:
        fig, ax = plt.subplots(figsize=(6, 4))
        line_values = grid[args.lines] if args.lines else [None]
        for lv in line_values:
            rows = [p for p in points if args.lines is None or p["point"][args.lines] == lv]
            rows = [p for p in rows if metric in p["metrics"] and "mean" in p["metrics"][metric]]
            rows.sort(key=lambda p: p["point"][args.x])
            if not rows:
                continue
            xs = [p["point"][args.x] for p in rows]
            st = [p["metrics"][metric] for p in rows]
            ys = [s["mean"] for s in st]
            lo = [s["mean"] - s["ci95_low"] if s["ci95_low"] is not None else 0 for s in st]
            hi = [s["ci95_high"] - s["mean"] if s["ci95_high"] is not None else 0 for s in st]
            label = f"{args.lines} = {lv}" if args.lines else None
            ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=label)
        ax.set_xlabel(args.x)
        ax.set_ylabel(metric)
        n = summary.get("replications")
        fixed = ", ".join(f"{k}={v}" for k, v in where.items())
        ax.set_title(f"{summary['sweep']}: mean of {n} replications, 95% CI" + (f"\n{fixed}" if fixed else ""),
                     fontsize=10)
        if args.logx:
            ax.set_xscale("log")
        if args.logy:
            ax.set_yscale("log")
        if args.lines:
            ax.legend()
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        if args.name:
            stem = args.name if len(metrics) == 1 else f"{safe_name(args.name)}_{safe_name(metric)}"
        else:
            stem = figure_stem(summary["sweep"], metric, where)
        path = os.path.join(args.out, stem + ".png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(path)


if __name__ == "__main__":
    main()
