#!/usr/bin/python3
"""Plot the Sobol' indices of a sensitivity sweep (summary.json with "sensitivity" or
"sensitivity_by_point"): one PNG per metric (and grid point), first-order and total
indices of every ranged key as bars with their bootstrap 95 % intervals. For a Morris
screening sweep ("screening" or "screening_by_point") one mu*-sigma scatter per metric
(and grid point): each key a dot with its bootstrap 95 % intervals on both axes, and the
line sigma = mu* (keys above it act mostly through interactions or non-linearity).

  /usr/bin/python3 scripts/plot_sensitivity.py out/ishigami-sobol/summary.json --metric y \
      --out docs/figures
  /usr/bin/python3 scripts/plot_sensitivity.py out/ishigami-morris/summary.json --out docs/figures
"""
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def label_of(point):
    return ", ".join(f"{k}={v}" for k, v in point.items())


def plot_block(name, title, block, out):
    keys = list(block)
    first = [block[k]["first"] for k in keys]
    total = [block[k]["total"] for k in keys]
    fig, ax = plt.subplots(figsize=(max(4.0, 1.1 * len(keys) + 2), 3.6))
    xs = range(len(keys))
    w = 0.38
    for off, vals, ci, lab in ((-w / 2, first, "first_ci95", "first order"),
                               (w / 2, total, "total_ci95", "total")):
        heights = [v if v is not None else 0.0 for v in vals]
        lo = [max(0.0, h - (block[k][ci][0] if block[k][ci][0] is not None else h))
              for h, k in zip(heights, keys)]
        hi = [max(0.0, (block[k][ci][1] if block[k][ci][1] is not None else h) - h)
              for h, k in zip(heights, keys)]
        ax.bar([x + off for x in xs], heights, w, yerr=[lo, hi], capsize=3, label=lab)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(keys, rotation=30 if len(keys) > 4 else 0, ha="right" if len(keys) > 4 else "center")
    ax.axhline(0, color="black", linewidth=0.6)
    ax.set_ylabel("Sobol' index")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print(out)


def plot_morris(title, block, out):
    keys = [k for k in block if block[k]["mu_star"] is not None]
    fig, ax = plt.subplots(figsize=(4.8, 4.0))
    top = 0.0
    for k in keys:
        m, sd = block[k]["mu_star"], block[k]["sigma"] or 0.0
        mlo, mhi = (v if v is not None else m for v in block[k]["mu_star_ci95"])
        slo, shi = (v if v is not None else sd for v in block[k]["sigma_ci95"])
        ax.errorbar([m], [sd], xerr=[[max(0.0, m - mlo)], [max(0.0, mhi - m)]],
                    yerr=[[max(0.0, sd - slo)], [max(0.0, shi - sd)]], fmt="o", capsize=3)
        ax.annotate(k, (m, sd), textcoords="offset points", xytext=(5, 5), fontsize=8)
        top = max(top, mhi, shi)
    top = top * 1.1 if top > 0 else 1.0
    ax.plot([0, top], [0, top], color="grey", linewidth=0.8, linestyle="--", label="sigma = mu*")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel("mu* (mean |elementary effect|, unit scale)")
    ax.set_ylabel("sigma (sd of the elementary effects)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary", help="summary.json of a sweep with \"analysis\": {\"sensitivity\": true} "
                    "or {\"screening\": true}")
    ap.add_argument("--metric", action="append", help="metric to plot (repeatable; default: all)")
    ap.add_argument("--out", default=".", help="folder for the PNG files")
    args = ap.parse_args()
    with open(args.summary) as f:
        s = json.load(f)
    blocks = []
    kind = "screening" if ("screening" in s or "screening_by_point" in s) else "sensitivity"
    if f"{kind}_by_point" in s:
        for b in s[f"{kind}_by_point"]:
            blocks.append((f"_g{b['grid_point']}", label_of(b["point"]), b[kind]))
    elif kind in s:
        blocks.append(("", "", s[kind]))
    else:
        sys.exit(f"plot_sensitivity: {args.summary}: no \"sensitivity\" or \"screening\" block (was "
                 "the sweep run with \"analysis\": {\"sensitivity\": true} or {\"screening\": true}?)")
    os.makedirs(args.out, exist_ok=True)
    made = 0
    for suffix, where, block in blocks:
        for metric, per_key in block.items():
            if args.metric and metric not in args.metric:
                continue
            if "nulls" in per_key:
                print(f"plot_sensitivity: {metric}{suffix}: {per_key['nulls']} missing values, no indices",
                      file=sys.stderr)
                continue
            safe = re.sub(r"[^A-Za-z0-9_.-]", "_", metric)
            design = s.get("design", {})
            size = f"N = {design.get('samples', '?')}" if kind == "sensitivity" else \
                f"r = {design.get('trajectories', '?')}, p = {design.get('levels', '?')}"
            title = f"{s.get('sweep', '')}: {metric}" + (f" ({where})" if where else "") + f", {size}"
            if kind == "screening":
                plot_morris(title, per_key, os.path.join(args.out, f"{s.get('sweep', 'sweep')}_morris_{safe}{suffix}.png"))
            else:
                plot_block(metric, title, per_key, os.path.join(args.out, f"{s.get('sweep', 'sweep')}_sobol_{safe}{suffix}.png"))
            made += 1
    if made == 0:
        sys.exit("plot_sensitivity: nothing to plot (check --metric)")


if __name__ == "__main__":
    main()
