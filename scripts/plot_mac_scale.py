#!/usr/bin/python3
"""Election and failure detection at scale: plots and tables from one sweep folder of
experiments/study-election-scale*.json or experiments/study-detection-scale*.json.

    /usr/bin/python3 scripts/plot_mac_scale.py SWEEPDIR OUTDIR

SWEEPDIR holds the sweep's results.jsonl (`gremlins sweep FILE --out SWEEPDIR`); the kind
of its runs (election or failure-detection) picks what is drawn. Writes into OUTDIR:

election:
  election-scale-formation.png  formation time (first power-up to one team, every robot
                                joined) against N, one line per join scheme and schedule,
                                a panel per power-up and layout (log-log; mean over the
                                runs that formed, 95% t-interval; hollow: not every run
                                formed within duration_s, the label gives how many did)
  election-scale-members.png    members of the leader's team against time (series
                                "joined") for replication 0 of every join scheme at the
                                largest N, ring layout, ar_tdma, each power-up
  election-scale.md             per point: formed, formation time, first leader, each
                                robot's join delay (mean and p95 of metric join_delay_s),
                                leaders elected, conflicts, frames until formed
failure-detection:
  detection-scale-tradeoff.png  detection latency (mean, 95% interval) against false
                                removals per robot-hour, one line per N and snr_db through
                                missed_polls 1, 2, 3; a panel per schedule and victim
  detection-scale-latency.png   latency in frames against N per missed_polls, measured
                                mean and p95 and the predicted mean (ar_tdma, 30 dB)
  detection-scale.md            per point: latency in s and frames (mean, p95 with 95%
                                intervals over runs) beside the prediction, false removals
                                per robot-hour, false leader losses, re-formation time

Intervals are Student-t 95% over the runs (replications) of a point. The first leader is
the first change of the "leader" series to a robot id. Bad input exits 2 naming the file.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_stats import die, get_path, load_results, mean_ci, metric  # noqa: E402


def cfg(d, key):
    return get_path(d.get("config", {}), key)


def joining(d):
    """The joining that ran: metric join_scheme_used; older results: mac.join_scheme under
    ar_tdma, "sync_assigned" under sync_assigned (which ignores mac.join_scheme)."""
    used = d.get("metrics", {}).get("join_scheme_used")
    if isinstance(used, str):
        return used
    return "sync_assigned" if cfg(d, "mac.schedule") == "sync_assigned" else cfg(d, "mac.join_scheme")


def key_of(d, k):
    return joining(d) if k == "mac.join_scheme" else cfg(d, k)


def groups(docs, keys):
    out = {}
    for d in docs:
        out.setdefault(tuple(key_of(d, k) for k in keys), []).append(d)
    return out


def fmt(m, h, n, digits=1):
    if n == 0 or m is None or (isinstance(m, float) and math.isnan(m)):
        return "-"
    return f"{m:.{digits}f} ± {h:.{digits}f} ({n})"


def ci(docs, dotted):
    return mean_ci([metric(d, dotted) for d in docs])


def first_leader_s(d):
    s = get_path(d.get("series", {}), "leader")
    if not isinstance(s, dict):
        return None
    for t, v in zip(s.get("t_s", []), s.get("values", [])):
        if v is not None:
            return float(t)
    return None


def frames_until_formed(d):
    """Frames of the run; election stops at the formed team's first frame, so a formed
    run's frame count is the frames until formed."""
    return metric(d, "frames") if metric(d, "formed") == 1.0 else None


SCHEMES = ["bursts", "adaptive", "thesis", "sync_assigned"]


def election(docs, out):
    keys = ["power_up", "layout", "mac.schedule", "mac.join_scheme", "robots"]
    g = groups(docs, keys)
    ups = sorted({k[0] for k in g}, key=str)
    layouts = sorted({k[1] for k in g}, key=str)
    fig, axes = plt.subplots(len(ups), len(layouts), figsize=(5.5 * len(layouts), 4.2 * len(ups)),
                             squeeze=False, sharex=True, sharey=True)
    for i, up in enumerate(ups):
        for j, lay in enumerate(layouts):
            ax = axes[i][j]
            c = 0
            for sched in sorted({k[2] for k in g}, key=str):
                for scheme in [s for s in SCHEMES if any(k[3] == s for k in g)]:
                    ns = sorted(k[4] for k in g if k[:4] == (up, lay, sched, scheme))
                    if not ns:
                        continue
                    color, style = f"C{SCHEMES.index(scheme)}", "-" if sched == "ar_tdma" else "--"
                    xs, ys, hs = [], [], []
                    for n in ns:
                        runs = g[(up, lay, sched, scheme, n)]
                        m, h, k = ci(runs, "formation_time_s")
                        formed = sum(1 for d in runs if metric(d, "formed") == 1.0)
                        if k:
                            xs.append(n), ys.append(m), hs.append(h)
                            full = formed == len(runs)
                            ax.errorbar([n], [m], yerr=[h], fmt="o", color=color, capsize=3,
                                        mfc=color if full else "none")
                            if not full:
                                ax.annotate(f"{formed}/{len(runs)}", (n, m), fontsize=6,
                                            xytext=(3, 3), textcoords="offset points")
                        else:
                            ax.annotate(f"0/{len(runs)}", (n, 1), fontsize=6, color=color)
                    ax.plot(xs, ys, style, color=color, lw=1, label=scheme if scheme == sched else f"{scheme}, {sched}")
                    c += 1
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(f"power-up {up}, layout {lay}", fontsize=9)
            ax.grid(alpha=0.3, which="both")
            if i == len(ups) - 1:
                ax.set_xlabel("robots N")
            if j == 0:
                ax.set_ylabel("formation time (s)")
            if c:
                ax.legend(fontsize=7)
    fig.text(0.01, 0.005, "mean over the runs that formed, 95% t-interval; hollow: k/n runs formed "
             "within duration_s; 0/n at the bottom: none formed", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(os.path.join(out, "election-scale-formation.png"), dpi=100)
    plt.close(fig)

    # members over time at the largest N
    nmax = max(k[4] for k in g)
    fig, axes = plt.subplots(1, len(ups), figsize=(5.5 * len(ups), 4), squeeze=False)
    for i, up in enumerate(ups):
        ax = axes[0][i]
        for d in docs:
            if (cfg(d, "power_up"), cfg(d, "robots"), cfg(d, "mac.schedule")) != (up, nmax, "ar_tdma"):
                continue
            if cfg(d, "layout") != layouts[0] or d.get("replication", cfg(d, "run")) not in (0, None):
                continue
            s = get_path(d.get("series", {}), "joined") or get_path(d.get("series", {}), "members")
            if not isinstance(s, dict):
                continue
            scheme = joining(d)
            ax.step(s["t_s"], [v if v is not None else 0 for v in s["values"]], where="post",
                    color=f"C{SCHEMES.index(scheme) if scheme in SCHEMES else 3}", label=scheme)
        ax.axhline(nmax - 1, color="k", lw=0.6, ls=":")
        ax.set_xscale("symlog", linthresh=10)
        ax.set_xlim(left=0)
        ax.set_xlabel("simulated time (s)")
        ax.set_ylabel("members of the leader's team")
        ax.set_title(f"N = {nmax}, power-up {up}, {layouts[0]}, ar_tdma, replication 0", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "election-scale-members.png"), dpi=100)
    plt.close(fig)

    rows = ["| power-up | layout | schedule | scheme | N | formed | formation (s) | first leader (s) | "
            "join delay mean (s) | join delay p95 (s) | leaders elected | conflicts | frames until formed |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for k in sorted(g, key=lambda k: tuple(str(x) if not isinstance(x, (int, float)) else f"{x:08}" for x in k)):
        runs = g[k]
        formed = sum(1 for d in runs if metric(d, "formed") == 1.0)
        cells = [fmt(*ci(runs, "formation_time_s")),
                 fmt(*mean_ci([first_leader_s(d) for d in runs]), digits=2),
                 fmt(*ci(runs, "join_delay_s.mean")), fmt(*ci(runs, "join_delay_s.p95")),
                 fmt(*ci(runs, "leaders_elected")), fmt(*ci(runs, "leadership_conflicts")),
                 fmt(*mean_ci([frames_until_formed(d) for d in runs]), digits=0)]
        rows.append(f"| {' | '.join(str(x) for x in k)} | {formed}/{len(runs)} | " + " | ".join(cells) + " |")
    return [f"## Election at scale ({len(docs)} runs; mean ± 95 % interval (n runs with a value))", ""] + rows


def detection(docs, out):
    keys = ["mac.schedule", "victim", "robots", "snr_db", "mac.missed_polls"]
    g = groups(docs, keys)
    scheds = sorted({k[0] for k in g}, key=str)
    victims = sorted({k[1] for k in g}, key=str)
    ns = sorted({k[2] for k in g})
    snrs = sorted({k[3] for k in g})
    fig, axes = plt.subplots(len(scheds), len(victims), figsize=(5.5 * len(victims), 4.2 * len(scheds)),
                             squeeze=False)
    for i, sched in enumerate(scheds):
        for j, vic in enumerate(victims):
            ax = axes[i][j]
            for a, n in enumerate(ns):
                for b, snr in enumerate(snrs):
                    mps = sorted(k[4] for k in g if k[:4] == (sched, vic, n, snr))
                    if not mps:
                        continue
                    xs, ys, hs = [], [], []
                    for mp in mps:
                        runs = g[(sched, vic, n, snr, mp)]
                        xs.append(ci(runs, "false_removals_per_robot_hour")[0])
                        m, h, _ = ci(runs, "detection_latency_s.mean")
                        ys.append(m), hs.append(h)
                    ax.errorbar(xs, ys, yerr=hs, fmt="o", color=f"C{a}", ls=["-", "--", ":"][b % 3],
                                ms=3, capsize=2, lw=1, label=f"N={n}, {snr:g} dB")
                    ax.annotate(f"k={mps[0]}", (xs[0], ys[0]), fontsize=5)
            ax.set_xscale("symlog", linthresh=0.1)
            ax.set_yscale("log")
            ax.set_xlabel("false removals per robot-hour")
            ax.set_ylabel("detection latency mean (s)")
            ax.set_title(f"{sched}, dead {vic} (points: missed_polls 1, 2, 3)", fontsize=9)
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "detection-scale-tradeoff.png"), dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(1, len(victims), figsize=(5.5 * len(victims), 4), squeeze=False)
    snr = 30 if 30 in snrs else snrs[-1]
    for j, vic in enumerate(victims):
        ax = axes[0][j]
        for c, mp in enumerate(sorted({k[4] for k in g})):
            pts = [n for n in ns if ("ar_tdma", vic, n, snr, mp) in g]
            if not pts:
                continue
            st = [ci(g[("ar_tdma", vic, n, snr, mp)], "detection_latency_frames.mean") for n in pts]
            p95 = [ci(g[("ar_tdma", vic, n, snr, mp)], "detection_latency_frames.p95")[0] for n in pts]
            pred = []
            for n in pts:
                runs = g[("ar_tdma", vic, n, snr, mp)]
                pm = ci(runs, "predicted_detection_latency_s.mean")[0]
                fp = ci(runs, "predicted_frame_period_s")[0]
                pred.append(pm / fp if fp else float("nan"))
            ax.errorbar(pts, [s[0] for s in st], yerr=[s[1] for s in st], fmt="o-", color=f"C{c}",
                        capsize=3, label=f"missed_polls {mp}: mean")
            ax.plot(pts, p95, "^:", color=f"C{c}", ms=4, label=f"missed_polls {mp}: p95")
            ax.plot(pts, pred, "x--", color=f"C{c}", lw=0.8, label=f"missed_polls {mp}: predicted mean")
        ax.set_xscale("log")
        ax.set_xlabel("robots N")
        ax.set_ylabel("detection latency (frames)")
        ax.set_title(f"ar_tdma, {snr:g} dB, dead {vic}", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "detection-scale-latency.png"), dpi=100)
    plt.close(fig)

    rows = ["| schedule | victim | N | snr (dB) | missed_polls | latency mean (s) | latency p95 (s) | "
            "predicted mean (s) | latency mean (frames) | false removals per robot-hour | "
            "false leader losses | re-formation (s) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for k in sorted(g, key=lambda k: (k[0], k[1], k[2], k[3], k[4])):
        runs = g[k]
        rf = "reform_time_s.mean" if isinstance(get_path(runs[0].get("metrics", {}), "reform_time_s"), dict) \
            else "reform_time_s"
        cells = [fmt(*ci(runs, "detection_latency_s.mean")), fmt(*ci(runs, "detection_latency_s.p95")),
                 fmt(*ci(runs, "predicted_detection_latency_s.mean")),
                 fmt(*ci(runs, "detection_latency_frames.mean"), digits=2),
                 fmt(*ci(runs, "false_removals_per_robot_hour"), digits=2),
                 fmt(*ci(runs, "false_leader_losses")), fmt(*ci(runs, rf)) if k[1] == "leader" else "-"]
        rows.append(f"| {' | '.join(f'{x:g}' if isinstance(x, float) else str(x) for x in k)} | "
                    + " | ".join(cells) + " |")
    return [f"## Failure detection at scale ({len(docs)} runs; mean ± 95 % interval (n runs with a value))",
            ""] + rows


def main():
    if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__, file=sys.stderr if len(sys.argv) != 2 else sys.stdout)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    sweep, out = sys.argv[1:]
    res = os.path.join(sweep, "results.jsonl")
    if not os.path.isfile(res):
        die(f"plot_mac_scale.py: {res}: no such file (expected a sweep folder)")
    try:
        docs = load_results([res])
    except ValueError as e:
        die(f"plot_mac_scale.py: {e}")
    kinds = {d.get("kind") for d in docs}
    if not docs or len(kinds) != 1 or not kinds <= {"election", "failure-detection"}:
        die(f"plot_mac_scale.py: {res}: expected ok runs of one kind, election or failure-detection, "
            f"got {sorted(map(str, kinds)) or 'none'}")
    os.makedirs(out, exist_ok=True)
    kind = kinds.pop()
    lines = election(docs, out) if kind == "election" else detection(docs, out)
    name = "election-scale.md" if kind == "election" else "detection-scale.md"
    with open(os.path.join(out, name), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(os.path.join(out, name))


if __name__ == "__main__":
    main()
