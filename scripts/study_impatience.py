#!/usr/bin/env python3
"""Tables and plots of the impatience study (experiments/study-impatience-scale*.json).

  study_impatience.py SWEEP_DIR [--figures DIR] [--name PREFIX]

Reads SWEEP_DIR/results.jsonl (gremlins sweep ... --out SWEEP_DIR) and prints markdown:
per team size and configuration (variant, frame_scaled_alliance, search_policy, remedy)
the mean and 95 % t-interval of each metric; paired differences of each factor on common
random numbers (runs that share every other factor and the replication index); the
frame arms (10 robots with the frame stretched) beside the team sizes whose frame they
borrow. With --figures, one PNG per metric against robots (one line per configuration,
95 % intervals), named PREFIX-METRIC.png. Runs whose metric is null (no dock) are left
out of that metric's mean and counted as n. Needs matplotlib for --figures only.
"""
import argparse
import json
import math
import pathlib
import sys
from collections import defaultdict

METRICS = [
    ("chain_formed", "chain formed (share)"),
    ("chain_time_s", "chain time [s]"),
    ("per_dock.failed_class_activations", "failed activations per dock"),
    ("per_dock.takeovers", "takeovers per dock"),
    ("per_dock.redundant_activations", "redundant activations per dock"),
    ("per_dock.docking_overlap_s", "s with 2+ in the class per dock"),
    ("per_dock.charge_ah", "charge per dock [Ah]"),
]
FACTORS = ["variant", "frame_scaled", "search_policy", "remedy"]
# t_{0.975} for 1..30 degrees of freedom; 1.96 beyond.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def get(d, path):
    for k in path.split("."):
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d if isinstance(d, (int, float)) and not isinstance(d, bool) else None


def ci(values):
    """(mean, half-width of the 95 % t-interval, n); half-width None below 2 values."""
    n = len(values)
    if n == 0:
        return None, None, 0
    m = sum(values) / n
    if n < 2:
        return m, None, n
    sd = math.sqrt(sum((x - m) ** 2 for x in values) / (n - 1))
    t = T975[n - 2] if n - 2 < len(T975) else 1.96
    return m, t * sd / math.sqrt(n), n


def fmt(m, h, n, digits=2):
    if m is None:
        return "-"
    s = f"{m:.{digits}f}"
    return s + (f" ± {h:.{digits}f}" if h is not None else "") + f" ({n})"


def load(d):
    runs = []
    for line in open(pathlib.Path(d) / "results.jsonl"):
        r = json.loads(line)
        if r.get("status") != "ok":
            runs.append({"failed": True, "arm": r.get("arm"), "point": r.get("point", {})})
            continue
        p, m = r["point"], r["metrics"]
        arm = r.get("arm", "")
        runs.append({
            "failed": False,
            "robots": p.get("robots", 10),
            "frame": p.get("mac.min_frame_period_s", 0),
            "variant": p["alliance.variant"],
            "frame_scaled": "scaled" if p["frame_scaled_alliance"] else "as given",
            "search_policy": p["search_policy"],
            "remedy": "rate_spread" if arm.startswith("rate_spread") else "start_spread",
            "rep": r["replication"],
            "mac_role": bool(p.get("mac_follows_docking_leader", False)),
            "dead": len(m.get("dead_robots") or []),
            "period": m.get("frame_period_s"),
            "m": {k: get(m, k) for k, _ in METRICS},
        })
    return runs


def mac_role(runs):
    """The MAC-role arm against the same points without it (start spread), paired."""
    ok = [r for r in runs if not r["failed"] and r["frame"] == 0 and r["remedy"] == "start_spread"]
    if not any(r["mac_role"] for r in ok):
        return ""
    sizes = sorted({r["robots"] for r in ok if r["mac_role"]})
    index = {(r["variant"], r["frame_scaled"], r["search_policy"], r["robots"], r["rep"],
              r["mac_role"]): r for r in ok}
    out = ["| configuration | metric | " + " | ".join(f"N = {n}: with, difference" for n in sizes)
           + " |", "| --- | --- |" + " --- |" * len(sizes)]
    for c in sorted({config_name(r).rsplit(",", 1)[0] for r in ok}):
        v, f, sp = [x.strip() for x in c.split(",")]
        for key, label in METRICS[:3]:
            cells = []
            for n in sizes:
                withs, diffs = [], []
                for rep in range(10):
                    a = index.get((v, f, sp, n, rep, True))
                    b = index.get((v, f, sp, n, rep, False))
                    if a and a["m"][key] is not None:
                        withs.append(a["m"][key])
                        if b and b["m"][key] is not None:
                            diffs.append(a["m"][key] - b["m"][key])
                cells.append(fmt(*ci(withs)) + ", " + fmt(*ci(diffs)))
            out.append(f"| {c} | {label} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def config_name(r):
    return f"{r['variant']}, {r['frame_scaled']}, {r['search_policy']}, {r['remedy']}"


def tables(runs):
    ok = [r for r in runs if not r["failed"]]
    out = []
    failed = sum(r["failed"] for r in runs)
    dead = sum(r["dead"] > 0 for r in ok)
    out.append(f"{len(runs)} runs, {failed} failed, {dead} with a dead robot (a brown-out would "
               "show here: the packs are sized so that none should).\n")
    sizes = sorted({r["robots"] for r in ok if r["frame"] == 0})
    for key, label in METRICS:
        out.append(f"### {label} (`{key}`)\n")
        out.append("| configuration | " + " | ".join(f"N = {n}" for n in sizes) + " |")
        out.append("| --- |" + " --- |" * len(sizes))
        by = defaultdict(list)
        for r in ok:
            if r["frame"] == 0 and r["m"][key] is not None:
                by[(config_name(r), r["robots"])].append(r["m"][key])
        for c in sorted({config_name(r) for r in ok}):
            out.append(f"| {c} | " + " | ".join(fmt(*ci(by[(c, n)])) for n in sizes) + " |")
        out.append("")
    return "\n".join(out)


def paired(runs):
    ok = [r for r in runs if not r["failed"] and r["frame"] == 0]
    levels = {"variant": ("thesis", "refined"), "frame_scaled": ("as given", "scaled"),
              "search_policy": ("sequential", "concurrent"), "remedy": ("rate_spread", "start_spread")}
    out = ["| factor (a - b) | metric | " + " | ".join(
        f"N = {n}" for n in sorted({r["robots"] for r in ok})) + " |"]
    sizes = sorted({r["robots"] for r in ok})
    out.append("| --- | --- |" + " --- |" * len(sizes))
    index = {}
    for r in ok:
        index[tuple(r[f] for f in FACTORS) + (r["robots"], r["rep"])] = r
    for f in FACTORS:
        a, b = levels[f]
        i = FACTORS.index(f)
        for key, label in METRICS:
            cells = []
            for n in sizes:
                d = []
                for k, r in index.items():
                    if k[i] != a or k[len(FACTORS)] != n:
                        continue
                    kb = list(k)
                    kb[i] = b
                    o = index.get(tuple(kb))
                    if o and r["m"][key] is not None and o["m"][key] is not None:
                        d.append(r["m"][key] - o["m"][key])
                cells.append(fmt(*ci(d)))
            out.append(f"| {f}: {a} - {b} | {label} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def frame_arms(runs):
    ok = [r for r in runs if not r["failed"]]
    frames = sorted({r["frame"] for r in ok if r["frame"] > 0})
    if not frames:
        return ""
    key = "per_dock.failed_class_activations"
    out = ["| configuration | 10 robots | " + " | ".join(f"10 robots, frame >= {f} s" for f in frames)
           + " | 30 robots | 100 robots |", "| --- |" + " --- |" * (len(frames) + 3)]
    for c in sorted({config_name(r) for r in ok}):
        row = []
        for sel in [lambda r: r["robots"] == 10 and r["frame"] == 0] + [
                (lambda f: lambda r: r["frame"] == f)(f) for f in frames] + [
                lambda r: r["robots"] == 30 and r["frame"] == 0,
                lambda r: r["robots"] == 100 and r["frame"] == 0]:
            v = [r["m"][key] for r in ok if config_name(r) == c and sel(r) and r["m"][key] is not None]
            row.append(fmt(*ci(v)))
        out.append(f"| {c} | " + " | ".join(row) + " |")
    periods = defaultdict(list)
    for r in ok:
        if r["period"] is not None:
            periods[(r["robots"], r["frame"])].append(r["period"])
    out.append("")
    out.append("Measured frame periods [s]: " + ", ".join(
        f"N = {n}{'' if f == 0 else f', min {f}'}: {sum(v) / len(v):.1f}"
        for (n, f), v in sorted(periods.items())))
    return "\n".join(out)


def figures(runs, folder, prefix):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in runs if not r["failed"] and r["frame"] == 0]
    sizes = sorted({r["robots"] for r in ok})
    configs = sorted({config_name(r) for r in ok})
    written = []
    for key, label in METRICS:
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
        for ax, remedy in zip(axes, ("start_spread", "rate_spread")):
            for c in configs:
                if not c.endswith(remedy):
                    continue
                xs, ys, es = [], [], []
                for n in sizes:
                    m, h, _ = ci([r["m"][key] for r in ok if config_name(r) == c and r["robots"] == n
                                  and r["m"][key] is not None])
                    if m is not None:
                        xs.append(n)
                        ys.append(m)
                        es.append(h or 0)
                style = "-" if c.startswith("refined") else "--"
                # Every metric is >= 0: the interval's lower arm stops at 0.
                low = [min(e, y) for e, y in zip(es, ys)]
                ax.errorbar(xs, ys, yerr=[low, es], linestyle=style, marker="o", capsize=3,
                            label=c.rsplit(",", 1)[0])
            ax.set_xscale("log")
            if key.startswith("per_dock.") and key != "per_dock.charge_ah":
                ax.set_yscale("symlog", linthresh=1)  # a stalled crowd makes hundreds
                ax.set_ylim(bottom=0)
            ax.set_xticks(sizes)
            ax.set_xticklabels([str(n) for n in sizes])
            ax.set_xlabel("robots")
            ax.set_title(f"{label}, remedy {remedy}")
            ax.grid(alpha=0.3)
        axes[0].set_ylabel(label)
        axes[1].legend(fontsize=7, title="variant, ALLIANCE times, search", title_fontsize=7)
        fig.tight_layout()
        path = pathlib.Path(folder) / f"{prefix}-{key.replace('per_dock.', '').replace('_', '-')}.png"
        fig.savefig(path, dpi=80)
        plt.close(fig)
        written.append(path)
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--figures")
    ap.add_argument("--name", default="impatience")
    a = ap.parse_args()
    p = pathlib.Path(a.sweep_dir) / "results.jsonl"
    if not p.exists():
        sys.exit(f"study_impatience.py: {p}: no such file (run the sweep with --out {a.sweep_dir})")
    runs = load(a.sweep_dir)
    role = mac_role(runs)
    runs_main = [r for r in runs if r.get("failed") or not r["mac_role"]]
    print("## Per team size and configuration (mean ± 95 % interval (n))\n")
    print(tables(runs_main))
    print("## Paired differences on common random numbers (mean ± 95 % interval (pairs))\n")
    print(paired(runs_main))
    fa = frame_arms(runs_main)
    if fa:
        print("\n## Team size against frame period: failed activations per dock\n")
        print(fa)
    if role:
        print("\n## The MAC role follows the docking leader (start spread; mean with it, and the "
              "paired difference with - without)\n")
        print(role)
    if a.figures:
        for w in figures(runs_main, a.figures, a.name):
            print(f"wrote {w}", file=sys.stderr)


if __name__ == "__main__":
    main()
