#!/usr/bin/python3
"""Thesis-style pictures of an ALLIANCE trace (figures 7.4/7.7 and 7.5/7.8):
the active behaviour set of each robot against time, and the motivation of each set with
its threshold.

    /usr/bin/python3 scripts/plot_alliance.py TRACE --out DIR [--robots 0,1] [--name NAME]
writes DIR/NAME-active.png and DIR/NAME-motivation.png.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from trace import active_intervals, motivation_curves, read_trace  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--out", default=".")
    ap.add_argument("--robots", help="comma-separated robot ids (default: up to 4 robots)")
    ap.add_argument("--name", help="file name prefix (default: the trace's kind)")
    a = ap.parse_args()
    try:
        header, events = read_trace(a.trace)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_alliance.py: {e}")
    names = {s["id"]: s["name"] for s in header.get("sets", [])}
    names[0] = "idle"
    robots = [int(x) for x in a.robots.split(",")] if a.robots else list(range(min(4, header.get("robots", 1))))
    t_end = max((e["t"] for e in events), default=1.0)
    name = a.name or header.get("kind", "trace")
    os.makedirs(a.out, exist_ok=True)

    acts = active_intervals(events, t_end)
    fig, axes = plt.subplots(len(robots), 1, figsize=(9, 1.6 * len(robots) + 0.6), sharex=True, squeeze=False)
    for ax, r in zip(axes[:, 0], robots):
        ys = sorted(names)
        ax.set_yticks(ys)
        ax.set_yticklabels([names[y] for y in ys], fontsize=7)
        t_prev = 0.0
        for t0, t1, s in acts.get(r, []):
            ax.plot([t_prev, t0], [0, 0], color="0.6", lw=2)
            ax.plot([t0, t1], [s, s], color="C0", lw=3)
            t_prev = t1
        ax.plot([t_prev, t_end], [0, 0], color="0.6", lw=2)
        ax.set_ylabel(f"robot {r}", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Active behaviour set (cf. thesis figures 7.4, 7.7)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, f"{name}-active.png"), dpi=110)
    plt.close(fig)

    curves = motivation_curves(events, t_end)
    fig, axes = plt.subplots(len(robots), 1, figsize=(9, 1.9 * len(robots) + 0.6), sharex=True, squeeze=False)
    for ax, r in zip(axes[:, 0], robots):
        theta = None
        for (rr, s), (ts, ms, th) in sorted(curves.items()):
            if rr != r or max(ms, default=0) <= 0:
                continue
            ax.plot(ts, ms, label=names.get(s, str(s)), lw=1.2)
            theta = th
        if theta is not None:
            ax.axhline(theta, ls=":", color="k", lw=1, label="threshold")
            ax.legend(fontsize=7, loc="upper left")
        ax.set_ylabel(f"robot {r}\nmotivation", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Motivation per behaviour set (cf. thesis figures 7.5, 7.8)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, f"{name}-motivation.png"), dpi=110)
    plt.close(fig)
    print(os.path.join(a.out, f"{name}-active.png"))
    print(os.path.join(a.out, f"{name}-motivation.png"))


if __name__ == "__main__":
    main()
