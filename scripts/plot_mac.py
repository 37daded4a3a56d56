#!/usr/bin/python3
"""The MAC against team size: the frame period (frame experiment) and the failure
detection latency (failure-detection experiment) against N, measured with 95% confidence
intervals over runs, beside the models' predictions.

    /usr/bin/python3 scripts/plot_mac.py --frame FRAME... --detection DETECTION... --out DIR [--name NAME]

FRAME and DETECTION are result documents of `gremlins run` or sweep results.jsonl files
(e.g. out/sweep-mac-frame/results.jsonl); runs are grouped by config.robots (and, for
failure-detection, config.victim). Writes DIR/NAME.png (default mac-vs-n).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_stats import die, get_path, load_results, mean_ci, metric  # noqa: E402


def by_n(docs, kind, extra=None):
    groups = {}
    for d in docs:
        if d.get("kind") != kind:
            continue
        n = get_path(d.get("config", {}), "robots")
        key = (get_path(d.get("config", {}), extra) if extra else None, n)
        groups.setdefault(key, []).append(d)
    return groups


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frame", nargs="*", default=[])
    ap.add_argument("--detection", nargs="*", default=[])
    ap.add_argument("--out", default=".")
    ap.add_argument("--name", default="mac-vs-n")
    a = ap.parse_args()
    try:
        frame = load_results(a.frame)
        det = load_results(a.detection)
    except ValueError as e:
        die(f"plot_mac.py: {e}")
    if not frame and not det:
        die("plot_mac.py: no frame or failure-detection results given (--frame, --detection)")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axes[0]
    g = by_n(frame, "frame")
    if g:
        ns = sorted(n for _, n in g)
        stats = [mean_ci([metric(d, "frame_period_s.mean") for d in g[(None, n)]]) for n in ns]
        pred = [mean_ci([metric(d, "predicted_frame_period_s") for d in g[(None, n)]])[0] for n in ns]
        ax.errorbar(ns, [s[0] for s in stats], yerr=[s[1] for s in stats], fmt="o", capsize=3, label="measured (frame)")
        ax.plot(ns, pred, "k--", lw=1, label="predicted (docs/mac.md)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("robots N")
    ax.set_ylabel("frame period (s)")
    ax.set_title("AR-TDMA frame period")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax = axes[1]
    g = by_n(det, "failure-detection", "victim")
    for k, victim in enumerate(sorted({v for v, _ in g}, key=str)):
        ns = sorted(n for v, n in g if v == victim)
        stats = [mean_ci([metric(d, "detection_latency_s.mean") for d in g[(victim, n)]]) for n in ns]
        p95 = [mean_ci([metric(d, "detection_latency_s.p95") for d in g[(victim, n)]])[0] for n in ns]
        c = f"C{k}"
        ax.errorbar(ns, [s[0] for s in stats], yerr=[s[1] for s in stats], fmt="o-", color=c, capsize=3,
                    label=f"{victim}: mean")
        ax.plot(ns, p95, "^:", color=c, ms=4, label=f"{victim}: p95")
        if victim == "follower":
            pred = [mean_ci([metric(d, "predicted_detection_latency_s.mean") for d in g[(victim, n)]])[0] for n in ns]
            ax.plot(ns, pred, "k--", lw=1, label="follower: predicted mean")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("robots N")
    ax.set_ylabel("detection latency (s)")
    ax.set_title("Failure detection (dead robot dropped / leader replaced)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.text(0.01, 0.01, "bars: 95% CI of the mean over runs", fontsize=7)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    out = os.path.join(a.out, a.name + ".png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
