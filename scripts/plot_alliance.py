#!/usr/bin/python3
"""Thesis-style pictures of an ALLIANCE or mission trace (figures 7.4/7.7 and 7.5/7.8):
the active behaviour set of each robot against time, and the motivation of each set
with its threshold theta (dotted, in the set's colour where sets differ), from any trace
with `activate`/`deactivate`/`motivation` events (docs/trace.md, versions 1 and 2:
alliance-takeover, alliance-tasks, mission).

    /usr/bin/python3 scripts/plot_alliance.py TRACE --out DIR [--robots 0,1] [--name NAME]
        [--t0 S] [--t1 S]
writes DIR/NAME-active.png and DIR/NAME-motivation.png (NAME: the trace's kind). Robots
default to the first six that have events; the time window to the whole trace. On a
mission trace the FSM state of each robot is shaded behind its active set.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from plot_stats import die  # noqa: E402
from gremlins.trace import TraceError, active_intervals, end_time, motivation_curves, read_trace  # noqa: E402


def fsm_intervals(events, t_end):
    out, cur = {}, {}
    for e in events:
        if e["ev"] == "fsm":
            r = e["robot"]
            if r in cur:
                out.setdefault(r, []).append((cur[r][0], e["t"], cur[r][1]))
            cur[r] = (e["t"], e["state"])
    for r, (t0, s) in cur.items():
        out.setdefault(r, []).append((t0, t_end, s))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--out", default=".")
    ap.add_argument("--robots", help="comma-separated robot ids (default: up to six robots with events)")
    ap.add_argument("--name", help="file name prefix (default: the trace's kind)")
    ap.add_argument("--t0", type=float)
    ap.add_argument("--t1", type=float)
    a = ap.parse_args()
    try:
        header, events = read_trace(a.trace)
    except TraceError as e:
        die(f"plot_alliance.py: {e}")
    names = {s["id"]: s["name"] for s in header.get("sets", [])}
    names[0] = "idle"
    with_events = sorted({e["robot"] for e in events if e["ev"] in ("activate", "motivation")})
    if a.robots:
        try:
            robots = [int(x) for x in a.robots.split(",")]
        except ValueError:
            die(f"plot_alliance.py: --robots {a.robots}: expected comma-separated robot ids")
    else:
        robots = with_events[:6]
    if not robots:
        die(f"plot_alliance.py: {a.trace}: no activate or motivation events (kind {header.get('kind')!r})")
    t_end = end_time(events, 1.0)
    t0 = a.t0 if a.t0 is not None else 0.0
    t1 = a.t1 if a.t1 is not None else t_end
    name = a.name or header.get("kind", "trace")
    os.makedirs(a.out, exist_ok=True)
    colour = {s: f"C{(s - 1) % 10}" for s in names if s}
    fsm = fsm_intervals(events, t_end)
    fsm_states = header.get("fsm_states") or sorted({s for iv in fsm.values() for _, _, s in iv})
    fsm_colour = {s: plt.cm.Pastel2(k % 8) for k, s in enumerate(fsm_states)}

    acts = active_intervals(events, t_end)
    fig, axes = plt.subplots(len(robots), 1, figsize=(9, 1.3 + 0.16 * len(names) * len(robots) + 0.6),
                             sharex=True, squeeze=False)
    for ax, r in zip(axes[:, 0], robots):
        ys = sorted(names)
        ax.set_yticks(ys)
        ax.set_yticklabels([names[y] for y in ys], fontsize=7)
        for f0, f1, s in fsm.get(r, []):
            ax.axvspan(f0, f1, color=fsm_colour.get(s, "0.9"), alpha=0.6, lw=0)
            if min(f1, t1) - max(f0, t0) > 0.04 * (t1 - t0):
                ax.text(max(f0, t0), max(ys) + 0.35, s, fontsize=6, va="bottom", clip_on=True)
        t_prev = 0.0
        for a0, a1, s in acts.get(r, []):
            ax.plot([t_prev, a0], [0, 0], color="0.6", lw=2)
            ax.plot([a0, a1], [s, s], color=colour.get(s, "C0"), lw=3)
            t_prev = a1
        ax.plot([t_prev, t_end], [0, 0], color="0.6", lw=2)
        ax.set_ylim(-0.5, max(ys) + 1.0)
        ax.set_ylabel(f"robot {r}", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlim(t0, t1)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Active behaviour set (cf. thesis figures 7.4, 7.7)" + (" on the FSM state" if fsm else ""))
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, f"{name}-active.png"), dpi=110)
    plt.close(fig)

    curves = motivation_curves(events, t_end)
    fig, axes = plt.subplots(len(robots), 1, figsize=(9, 1.9 * len(robots) + 0.6), sharex=True, squeeze=False)
    for ax, r in zip(axes[:, 0], robots):
        thetas = {}
        for (rr, s), (ts, ms, th) in sorted(curves.items()):
            if rr != r or max(ms, default=0) <= 0:
                continue
            ax.plot(ts, ms, label=names.get(s, str(s)), lw=1.2, color=colour.get(s))
            thetas.setdefault(th, []).append(s)
        for th, sets in thetas.items():
            c = "k" if len(thetas) == 1 else colour.get(sets[0])
            ax.axhline(th, ls=":", color=c, lw=1, label="threshold" if len(thetas) == 1 else f"threshold {th:g}")
        if thetas:
            ax.legend(fontsize=7, loc="upper left")
        ax.set_ylabel(f"robot {r}\nmotivation", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlim(t0, t1)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Motivation per behaviour set (cf. thesis figures 7.5, 7.8)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, f"{name}-motivation.png"), dpi=110)
    plt.close(fig)
    print(os.path.join(a.out, f"{name}-active.png"))
    print(os.path.join(a.out, f"{name}-motivation.png"))


if __name__ == "__main__":
    main()
