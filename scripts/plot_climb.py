#!/usr/bin/python3
"""Pictures of climbing.

    /usr/bin/python3 scripts/plot_climb.py times RESULT.json --out DIR [--name NAME]
        climb-trials' successful climbing times (thesis figure 7.11): every trial's time,
        the mean with its 95% confidence interval, and table C.1's successful trials and
        the thesis's mean (4:31) from the result's "reference" block. DIR/NAME.png
        (default climb-times).
    /usr/bin/python3 scripts/plot_climb.py lifts TRACE --out DIR [--name NAME]
        one climb's lifts against time from the trace's `climb` records (docs/trace.md):
        per robot a band coloured by the move its lift makes in each gait state (extend,
        retract, hold), the gait state index on top, and the lift extension from
        `climb_sample` records where the trace has them (the climb experiment).
        DIR/NAME.png (default climb-lifts).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from plot_stats import die, load_results, mean_ci  # noqa: E402
from gremlins.trace import TraceError, end_time, read_trace  # noqa: E402

MOVE = {1: ("extend", "#2ca02c"), -1: ("retract", "#ff7f0e"), 0: ("hold", "#c7c7c7")}


def times(a):
    try:
        (doc,) = load_results([a.input])
    except ValueError as e:
        die(f"plot_climb.py: {e}")
    m = doc["metrics"]
    if "success_times_s" not in m:
        die(f"plot_climb.py: {a.input}: key 'metrics.success_times_s': expected a climb-trials result")
    ts = m["success_times_s"]
    ref = (doc.get("reference") or {}).get("table_c1", {})
    thesis = [t["time_s"] for t in ref.get("trials", []) if t.get("outcome") == "success"]
    fig, ax = plt.subplots(figsize=(8, 4))
    mean, ci, n = mean_ci(ts)
    ax.hist(ts, bins=20, color="C0", alpha=0.6, label=f"model: {n} successful climbs of {len(m.get('trials', [])) or '?'}")
    ax.axvspan(mean - ci, mean + ci, color="C0", alpha=0.3)
    ax.axvline(mean, color="C0", lw=2, label=f"model mean {mean:.0f} s (95% CI {mean - ci:.0f}-{mean + ci:.0f})")
    if thesis:
        for t in thesis:
            ax.axvline(t, color="C3", lw=1, alpha=0.6, ymax=0.15)
        tm, tci, tn = mean_ci(thesis)
        ax.axvline(tm, color="C3", ls="--", lw=1.5, label=f"table C.1: {tn} successes, mean {tm:.0f} s (ticks)")
    ax.axvline(271, color="k", ls=":", lw=1.2, label="thesis figure 7.11: 4:31 (271 s)")
    ax.set_xlabel("time to climb three stairs (s)")
    ax.set_ylabel("trials")
    ax.set_title("Stair-climbing times of successful trials (cf. thesis figure 7.11)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def lifts(a):
    try:
        header, events = read_trace(a.input)
    except TraceError as e:
        die(f"plot_climb.py: {e}")
    climb = [e for e in events if e["ev"] == "climb"]
    if not climb:
        die(f"plot_climb.py: {a.input}: no `climb` records in this trace")
    samples = [e for e in events if e["ev"] == "climb_sample"]
    t_end = end_time(events)
    n = max(len(e["lifts"]) for e in climb)
    fig, ax = plt.subplots(figsize=(10, 1.0 + 0.7 * n))
    for i, e in enumerate(climb):
        t1 = climb[i + 1]["t"] if i + 1 < len(climb) else t_end
        for r, mv in enumerate(e["lifts"]):
            ax.broken_barh([(e["t"], t1 - e["t"])], (n - 1 - r - 0.4, 0.8), color=MOVE.get(mv, MOVE[0])[1])
        if t1 - e["t"] > 0.012 * (t_end - climb[0]["t"]):
            ax.text((e["t"] + t1) / 2, n - 0.45, str(e["state"]), ha="center", va="bottom", fontsize=7)
    if samples:
        hmax = max(max(s["lift_extension_m"]) for s in samples) or 1.0
        for r in range(n):
            ax.plot([s["t"] for s in samples], [n - 1 - r - 0.4 + 0.8 * s["lift_extension_m"][r] / hmax for s in samples],
                    color="k", lw=0.8)
    end = [e for e in events if e["ev"] == "climb_end"]
    ax.set_yticks(range(n))
    ax.set_yticklabels([f"robot {n - k}" for k in range(n)])
    ax.set_ylim(-0.6, n + 0.2)
    ax.set_xlabel("time (s)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for _, c in MOVE.values()]
    labels = [f"lift {w}" for w, _ in MOVE.values()]
    if samples:
        handles.append(plt.Line2D([], [], color="k", lw=0.8))
        labels.append("lift extension (band height = max)")
    ax.legend(handles, labels, fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    title = "Lift moves per robot, gait state on top (front robot 1 first)"
    if end:
        title += f": {end[-1]['outcome']} at {end[-1]['t']:.0f} s"
    ax.set_title(title, fontsize=10)
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["times", "lifts"])
    ap.add_argument("input")
    ap.add_argument("--out", default=".")
    ap.add_argument("--name")
    a = ap.parse_args()
    fig = times(a) if a.what == "times" else lifts(a)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    out = os.path.join(a.out, (a.name or f"climb-{a.what}") + ".png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
