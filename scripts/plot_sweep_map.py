#!/usr/bin/python3
"""Any metric of a sweep over two swept keys, from its results.jsonl (docs/sweeps.md):
a heat map of the mean over replications, each cell annotated with the mean and the
half-width of its 95% confidence interval (Student t; none with one replication), or
small multiples: one panel per value of --y, the metric against --x with 95% bars.

    /usr/bin/python3 scripts/plot_sweep_map.py RESULTS.jsonl --x KEY --y KEY --metric M
        [--where KEY=VALUE]... [--style heatmap|multiples] [--logx] [--out DIR] [--name NAME]

Keys are the sweep's grid keys as written in "point"; M is a dotted path into the run's
metrics (booleans count as rates). Other swept keys must be fixed with --where (an error
lists their values). Writes DIR/NAME.png, by default
SWEEP_M[_KEY=VALUE...]_map.png or ..._multiples.png: SWEEP is the sweep's name (from
sweep.json beside RESULTS.jsonl), the --where values are part of the name (so two slices
never overwrite each other), the same scheme as scripts/plot_sweep.py.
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
from plot_stats import die, figure_stem, load_results, mean_ci, metric, sweep_name  # noqa: E402


def same(a, b):
    return a == b or (isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isclose(a, b))


def parse_value(text):
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def label(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", required=True)
    ap.add_argument("--metric", required=True)
    ap.add_argument("--where", action="append", default=[])
    ap.add_argument("--style", choices=["heatmap", "multiples"], default="heatmap")
    ap.add_argument("--logx", action="store_true")
    ap.add_argument("--out", default=".")
    ap.add_argument("--name")
    a = ap.parse_args()
    try:
        runs = load_results([a.results])
    except ValueError as e:
        die(f"plot_sweep_map.py: {e}")
    runs = [r for r in runs if isinstance(r.get("point"), dict)]
    if not runs:
        die(f"plot_sweep_map.py: {a.results}: no successful runs with a 'point' (expected a sweep's results.jsonl)")
    keys = list(runs[0]["point"])
    for k in (a.x, a.y):
        if k not in keys:
            die(f"plot_sweep_map.py: {a.results}: '{k}' is not a swept key (swept: {', '.join(keys)})")
    where = {}
    for w in a.where:
        if "=" not in w:
            die(f"plot_sweep_map.py: --where {w}: expected KEY=VALUE")
        k, v = w.split("=", 1)
        if k not in keys:
            die(f"plot_sweep_map.py: --where {k}: not a swept key (swept: {', '.join(keys)})")
        where[k] = parse_value(v)
    runs = [r for r in runs if all(same(r["point"][k], v) for k, v in where.items())]
    for k in keys:
        if k in (a.x, a.y) or k in where:
            continue
        vals = sorted({json.dumps(r["point"][k]) for r in runs})
        if len(vals) > 1:
            die(f"plot_sweep_map.py: '{k}' takes {len(vals)} values ({', '.join(vals)}): fix it with --where {k}=VALUE")
    if not runs:
        die(f"plot_sweep_map.py: no run matches --where {' '.join(a.where)}")
    xs = sorted({r["point"][a.x] for r in runs}, key=lambda v: (isinstance(v, str), v))
    ys = sorted({r["point"][a.y] for r in runs}, key=lambda v: (isinstance(v, str), v))
    cells = {}
    for r in runs:
        cells.setdefault((r["point"][a.x], r["point"][a.y]), []).append(metric(r, a.metric))
    if all(v is None for vs in cells.values() for v in vs):
        die(f"plot_sweep_map.py: {a.results}: key 'metrics.{a.metric}': no numeric values")
    stats = {k: mean_ci(v) for k, v in cells.items()}
    reps = max(s[2] for s in stats.values())
    sweep = sweep_name(a.results, runs)
    fixed = ", ".join(f"{k}={label(v)}" for k, v in where.items())
    if a.style == "heatmap":
        fig, ax = plt.subplots(figsize=(max(7.0, 1.2 + 1.1 * len(xs)), 1.6 + 0.6 * len(ys)))
        grid = [[stats.get((x, y), (math.nan, 0, 0))[0] for x in xs] for y in ys]
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=a.metric)
        finite = [v for row in grid for v in row if not math.isnan(v)]
        mid = (min(finite) + max(finite)) / 2 if finite else 0
        for j, y in enumerate(ys):
            for i, x in enumerate(xs):
                m, ci, n = stats.get((x, y), (math.nan, 0, 0))
                if n == 0:
                    continue
                text = f"{m:.3g}" + (f"\n±{ci:.2g}" if n > 1 else "")
                ax.text(i, j, text, ha="center", va="center", fontsize=7, color="k" if m > mid else "w")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([label(x) for x in xs])
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([label(y) for y in ys])
        ax.set_xlabel(a.x)
        ax.set_ylabel(a.y)
        note = f"mean of {reps} replications, ±: 95% CI half-width" if reps > 1 else "one run per cell"
    else:
        cols = min(4, len(ys))
        rows = math.ceil(len(ys) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows + 0.5), sharex=True, sharey=True, squeeze=False)
        for k, y in enumerate(ys):
            ax = axes[k // cols][k % cols]
            pts = [(x, stats[(x, y)]) for x in xs if (x, y) in stats]
            ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[p[1][1] for p in pts], fmt="o-", capsize=3)
            ax.set_title(f"{a.y} = {label(y)}", fontsize=9)
            ax.grid(alpha=0.3)
            if a.logx:
                ax.set_xscale("log")
        for k in range(len(ys), rows * cols):
            axes[k // cols][k % cols].axis("off")
        for ax in axes[-1]:
            ax.set_xlabel(a.x)
        for row in axes:
            row[0].set_ylabel(a.metric)
        note = f"bars: 95% CI over {reps} replications" if reps > 1 else "one run per point"
    fig.suptitle(f"{sweep}: {a.metric}" + (f" ({fixed})" if fixed else "") + f"\n{note}", fontsize=9)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    stem = a.name or figure_stem(sweep, a.metric, where, "map" if a.style == "heatmap" else "multiples")
    out = os.path.join(a.out, stem + ".png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
