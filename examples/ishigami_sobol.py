#!/usr/bin/python3
"""The figure of docs/figures/ishigami-sobol_sobol_y.png (README and docs/sweeps.md: the
Sobol' indices of the Ishigami function), from Python through the gremlins package:
runs (or resumes) experiments/sweep-ishigami.json, reads the indices with
gremlins.sobol_indices and draws them as bars with their bootstrap 95 % intervals.

    PYTHONPATH=python /usr/bin/python3 examples/ishigami_sobol.py out/ishigami.png \\
        [--out-dir out/ishigami-sobol] [--jobs 2]

Also prints the indices beside the closed-form values. About 20 000 runs of a test
function: a few seconds.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))
import gremlins  # noqa: E402


def known_indices(a=7.0, b=0.1):
    """Closed-form first-order and total indices of y = sin x1 + a sin^2 x2 + b x3^4 sin x1
    for x uniform on [-pi, pi]^3."""
    pi = math.pi
    v1 = 0.5 * (1 + b * pi ** 4 / 5) ** 2
    v2 = a ** 2 / 8
    v13 = b ** 2 * pi ** 8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return {"x1": (v1 / v, (v1 + v13) / v), "x2": (v2 / v, v2 / v), "x3": (0.0, v13 / v)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("png", help="the PNG file to write")
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "out", "ishigami-sobol"),
                    help="the sweep's output folder (resumed if it holds this sweep)")
    ap.add_argument("--jobs", type=int, help="worker threads (default: all cores)")
    args = ap.parse_args()

    result = gremlins.sweep(os.path.join(ROOT, "experiments", "sweep-ishigami.json"), args.out_dir,
                            jobs=args.jobs)
    si = gremlins.sobol_indices(result).query("metric == 'y'").set_index("key")
    known = known_indices(**{k: result.documents[0]["config"][k] for k in ("a", "b")})

    print(f"{len(result.runs)} runs, {int(result.runs['error'].notna().sum())} failed")
    print("key  first (known)     total (known)")
    for key, row in si.iterrows():
        print(f"{key:4} {row['first']:7.4f} ({known[key][0]:.4f})  {row['total']:7.4f} ({known[key][1]:.4f})")

    fig, ax = plt.subplots(figsize=(max(4.0, 1.1 * len(si) + 2), 3.6))
    xs = range(len(si))
    w = 0.38
    for off, col, label in ((-w / 2, "first", "first order"), (w / 2, "total", "total")):
        v = si[col]
        err = [(v - si[col + "_lo"]).clip(lower=0), (si[col + "_hi"] - v).clip(lower=0)]
        ax.bar([x + off for x in xs], v, w, yerr=err, capsize=3, label=label)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(si.index)
    ax.axhline(0, color="black", linewidth=0.6)
    ax.set_ylabel("Sobol' index")
    samples = result.manifest["design"]["samples"]
    ax.set_title(f"{result.manifest['sweep']}: y, N = {samples}", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.png)), exist_ok=True)
    fig.savefig(args.png, dpi=120)
    print(args.png)


if __name__ == "__main__":
    main()
