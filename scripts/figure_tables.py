#!/usr/bin/python3
"""The numbers printed beside the figures of docs/figures, and the blocks of README.md and
docs/*.md that show them (called by scripts/figures.sh; read its header first).

Tables: each writes one small markdown file (no leading or trailing blank line) from the
same run that draws the figure:

    figure_tables.py alliance RESULT.json              --out docs/figures/alliance-takeover.md
    figure_tables.py observers SUMMARY.json            --out docs/figures/sweep-alliance-observers.md
    figure_tables.py tau-mac SUMMARY.json              --out docs/figures/sweep-alliance-tau-mac.md
    figure_tables.py impatience SUMMARY.json           --out docs/figures/sweep-alliance-impatience.md
    figure_tables.py tasks SUMMARY.json                --out docs/figures/sweep-alliance-tasks.md
    figure_tables.py ishigami SUMMARY.json RESULTS.jsonl --out docs/figures/ishigami-sobol.md
    figure_tables.py ishigami-morris SUMMARY.json      --out docs/figures/ishigami-morris.md
    figure_tables.py takeover-sobol SUMMARY.json RESULTS.jsonl --out docs/figures/alliance-takeover-sobol.md
    figure_tables.py mission-sobol SUMMARY.json RESULTS.jsonl --out docs/figures/mission-sobol.md
    figure_tables.py docking RESULT.json               --out docs/figures/docking-fig79.md

Blocks: a document shows docs/figures/NAME.md verbatim between two marker lines,

    <!-- figures.sh: NAME begin -->
    ...the file's text...
    <!-- figures.sh: NAME end -->

    figure_tables.py sync  [--root DIR]   rewrite every block from its file
    figure_tables.py check [--root DIR] [--expect FILE...]
        exit 1 (one line per problem) unless every block equals its file, every
        docs/figures/*.md is shown by some block, every image the documents link under
        docs/figures exists, and (with --expect) docs/figures holds exactly the FILEs.

Bad input exits 2 with the file and the key.
"""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_docking import weighted_slope  # noqa: E402
from plot_stats import die, load_results  # noqa: E402

BEGIN = re.compile(r"^<!-- figures\.sh: ([A-Za-z0-9_.-]+) begin -->\s*$")
END = re.compile(r"^<!-- figures\.sh: ([A-Za-z0-9_.-]+) end -->\s*$")
DOCS = ["README.md", "docs"]


# ---- formatting -------------------------------------------------------------------------

def num(v):
    """A mean for a table: integers as integers, else 3 significant digits or so."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if float(v).is_integer():
        return str(int(v))
    a = abs(v)
    if a >= 100:
        return f"{v:.0f}"
    if a >= 10:
        return f"{v:.1f}"
    return f"{v:.2f}".rstrip("0").rstrip(".")


def dec(v, places=3):
    """A fixed-point number without a negative zero."""
    s = f"{v:.{places}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def one(v):
    """One decimal (times in seconds), or - for a missing value."""
    return "-" if v is None else f"{v:.1f}"


def label(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def pct(v):
    return f"{100 * v:.0f} %"


def load_json(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        die(f"figure_tables.py: {path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        die(f"figure_tables.py: {path}: expected JSON ({what}): {e}")


def need(doc, path, key):
    cur = doc
    for part in key.split("/"):
        if not isinstance(cur, dict) or part not in cur:
            die(f"figure_tables.py: {path}: key '{key.replace('/', '.')}' missing")
        cur = cur[part]
    return cur


def load_one(path):
    """The one result document in `path`, or a clear exit."""
    try:
        (doc,) = load_results([path])
    except ValueError as e:
        die(f"figure_tables.py: {e}")
    return doc


def table(header, rows, align=None):
    align = align or ["---"] + ["--:"] * (len(header) - 1)
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join(align) + " |"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


# ---- alliance-takeover ------------------------------------------------------------

def alliance(a):
    path = a.inputs[0]
    doc = load_one(path)
    m, cfg = doc["metrics"], doc.get("config", {})
    for k in ("takeover_time_s", "taker", "performer_acquiesce_time_s", "performer_end", "overlap_s"):
        if k not in m:
            die(f"figure_tables.py: {path}: key 'metrics.{k}' missing (an alliance-takeover result)")
    stall = cfg.get("stall_stage", 0)
    last = sum(cfg.get("stage_durations_s", [])[:max(stall - 1, 0)])
    done = f"{m['task_done_s']:.1f} s by robot {m.get('completed_by')}" if m.get("task_done") else "not done"
    out = table(["last progress report (stage %d entered)" % stall, "takeover", "performer yields",
                 "both in the class", "task done"],
                [[f"{last:g} s", f"{m['takeover_time_s']:.1f} s (robot {m['taker']})",
                  f"{m['performer_acquiesce_time_s']:.1f} s (`{m['performer_end']}`)", f"{m['overlap_s']:.1f} s",
                  done]])
    out += ["", f"Observers: {cfg.get('observers')}, medium `{m.get('medium')}`, activations of the stalled "
                f"class: {m.get('class_activations')}."]
    return out


# ---- sweeps -----------------------------------------------------------------------------

class Sweep:
    """A summary.json: grid values and the metric means of each point."""

    def __init__(self, path):
        self.path = path
        self.doc = load_json(path, "a sweep's summary.json")
        self.grid = need(self.doc, path, "grid")
        self.points = need(self.doc, path, "points")

    def values(self, key):
        if key not in self.grid:
            die(f"figure_tables.py: {self.path}: key 'grid.{key}' missing (grid: {', '.join(self.grid)})")
        return self.grid[key]

    def mean(self, metric, **where):
        """The mean of metric at the point matching where (a__b stands for the key a.b)."""
        for p in self.points:
            if all(p["point"].get(k.replace("__", ".")) == v for k, v in where.items()):
                m = p["metrics"].get(metric)
                if m is None:
                    die(f"figure_tables.py: {self.path}: key 'points[{p['point_index']}].metrics.{metric}' missing")
                return m["mean"]
        die(f"figure_tables.py: {self.path}: no point with {where}")


def observers(a):
    s = Sweep(a.inputs[0])
    obs = s.values("observers")
    rhos = sorted(s.values("alliance.rho_s"), reverse=True)
    rows = []
    for what, metric in (("class activations", "class_activations"), ("both in the class (s)", "overlap_s")):
        for rho in rhos:
            rows.append([f"{what}, rho = {label(rho)} s"] +
                        [num(s.mean(metric, observers=n, alliance__rho_s=rho)) for n in obs])
    out = table(["observers"] + [str(n) for n in obs], rows)
    out.append("")
    out.append(f"Means of {s.doc.get('replications')} replications per point ({s.doc.get('runs')} runs, "
               f"{s.doc.get('failed')} failed); `class_activations` 1 is a clean takeover, `overlap_s` the "
               "time the performer and the takers spend in the class at once.")
    return out


def tau_mac(a):
    s = Sweep(a.inputs[0])
    obs = s.values("observers")
    taus = s.values("alliance.tau_s")
    rows = []
    for n in obs:
        frame = sum(s.mean("broadcast_period_s", observers=n, alliance__tau_s=t) for t in taus) / len(taus)
        rows.append([f"{n} ({num(frame)} s)"] + [num(s.mean("class_activations", observers=n, alliance__tau_s=t))
                                               for t in taus])
    out = table(["observers (frame period)"] + [f"tau = {label(t)} s" for t in taus], rows)
    out.append("")
    out.append(f"Class activations per run, mean of {s.doc.get('replications')} replications "
               f"({s.doc.get('runs')} runs, {s.doc.get('failed')} failed); the frame period is the MAC's "
               "measured one (`broadcast_period_s`), for observers + 1 robots.")
    return out


def impatience(a):
    s = Sweep(a.inputs[0])
    ds = s.values("alliance.delta_slow_per_s")
    psis = s.values("alliance.psi_s")
    phis = s.values("alliance.phi_s")
    psi0 = 10 if 10 in psis else psis[len(psis) // 2]
    phi0 = 60 if 60 in phis else phis[-1]
    rows = []
    for d in ds:
        cells = []
        for phi in phis:
            w = {"alliance__delta_slow_per_s": d, "alliance__psi_s": psi0, "alliance__phi_s": phi}
            cells.append(f"{num(s.mean('class_activations', **w))} / {one(s.mean('takeover_time_s', **w))} / "
                         f"{pct(s.mean('task_done', **w))}")
        rows.append([label(d)] + cells)
    out = [f"psi = {label(psi0)} s; each cell: class activations / takeover time (s) / runs with the task done:", ""]
    out += table(["delta_slow (/s)"] + [f"phi = {label(p)} s" for p in phis], rows)
    out += ["", f"Time both the performer and a taker are in the class (`overlap_s`, s), phi = {label(phi0)} s:", ""]
    rows = [[label(d)] + [num(s.mean("overlap_s", alliance__delta_slow_per_s=d, alliance__psi_s=p,
                                     alliance__phi_s=phi0)) for p in psis] for d in ds]
    out += table(["delta_slow (/s)"] + [f"psi = {label(p)} s" for p in psis], rows)
    out += ["", f"Means of {s.doc.get('replications')} replications per point ({s.doc.get('runs')} runs, "
                f"{s.doc.get('failed')} failed)."]
    return out


def tasks(a):
    s = Sweep(a.inputs[0])
    waits = s.values("fast_wait_s")
    taus = s.values("alliance.tau_s")
    fails = s.values("failures")
    tau0 = 5 if 5 in taus else taus[0]
    none = [f for f in fails if not f]
    some = [f for f in fails if f]
    if not none:
        die(f"figure_tables.py: {s.path}: key 'grid.failures': expected an empty list among the values")

    def row(text, metric, f, fmt):
        return [text] + [fmt(s.mean(metric, fast_wait_s=w, alliance__tau_s=tau0, failures=f)) for w in waits]

    ratio = lambda v: f"{v:.2f}x"  # noqa: E731
    rows = [row("makespan (s)", "makespan_s", none[0], num),
            row("makespan / optimum", "ratio_to_optimal", none[0], ratio),
            row("idle (s)", "idle_s", none[0], num),
            row("redundant work (s)", "redundant_work_s", none[0], num)]
    for f in some:
        who = ", ".join(f"robot {x.get('robot')} dies at {label(x.get('time_s'))} s" for x in f)
        rows.append(row(f"makespan / failure-free optimum, {who}", "ratio_to_optimal", f, ratio))
    out = table(["fast_wait_s"] + [f"{label(w)} s" for w in waits], rows)
    opt = s.mean("optimal_makespan_s", fast_wait_s=waits[0], alliance__tau_s=tau0, failures=none[0])
    same = all(p["metrics"]["makespan_s"]["mean"] ==
               s.mean("makespan_s", fast_wait_s=p["point"]["fast_wait_s"], alliance__tau_s=tau0,
                      failures=p["point"]["failures"]) for p in s.points)
    tau_note = (f"tau = {', '.join(label(t) for t in taus)} s give the same makespans" if same
                else f"tau = {label(tau0)} s")
    out += ["", f"Optimum {num(opt)} s; {tau_note}; means of {s.doc.get('replications')} replications "
                f"({s.doc.get('runs')} runs, {s.doc.get('failed')} failed)."]
    return out


# ---- Sobol' studies ---------------------------------------------------------------------

def index_cell(v, which):
    x, ci = v.get(which), v.get(which + "_ci95") or [None, None]
    if x is None:
        return "null"
    if x == 0 and ci[0] == 0 and ci[1] == 0:
        return "0"
    if ci[0] is None or ci[1] is None:
        return dec(x)
    return f"{dec(x)} [{dec(ci[0])}, {dec(ci[1])}]"


def key_label(key, ranges):
    short = key.split(".")[-1]
    sets = (ranges.get(key) or {}).get("sets")
    if sets:
        span = f"{sets[0]}-{sets[-1]}" if sets == list(range(sets[0], sets[-1] + 1)) else ", ".join(map(str, sets))
        short += f" (sets {span})"
    return short


def sensitivity_blocks(path, s):
    if "sensitivity_by_point" in s:
        return [(b["point"], b["sensitivity"]) for b in s["sensitivity_by_point"]]
    if "sensitivity" in s:
        return [({}, s["sensitivity"])]
    die(f"figure_tables.py: {path}: key 'sensitivity' missing (a sweep with \"analysis\": {{\"sensitivity\": true}})")


def metric_block(path, block, metric):
    b = block.get(metric)
    if not isinstance(b, dict) or "nulls" in b:
        die(f"figure_tables.py: {path}: key 'sensitivity.{metric}': expected indices "
            f"({'nulls: ' + str(b['nulls']) if isinstance(b, dict) else 'missing'})")
    return b


def brief(b, limit=0.01):
    """'key first / total' for the keys with a total index of at least limit."""
    parts = [f"{k.split('.')[-1]} {dec(v['first'], 2)} / {dec(v['total'], 2)}" for k, v in b.items()
             if v.get("total") is not None and v["total"] >= limit]
    return ", ".join(parts) or f"every total index below {limit}"


def results(path):
    try:
        return load_results([path])
    except ValueError as e:
        die(f"figure_tables.py: {e}")


def ishigami(a):
    path = a.inputs[0]
    s = load_json(path, "a sweep's summary.json")
    ((_, block),) = sensitivity_blocks(path, s)
    b = metric_block(path, block, "y")
    runs = results(a.inputs[1]) if len(a.inputs) > 1 else []
    cfg = runs[0].get("config", {}) if runs else {}
    ca, cb = cfg.get("a", 7.0), cfg.get("b", 0.1)
    pi4 = math.pi ** 4
    v1 = 0.5 * (1 + cb * pi4 / 5) ** 2
    v2 = ca ** 2 / 8
    vt3 = 8 * cb ** 2 * math.pi ** 8 / 225
    var = v1 + v2 + vt3
    known = {"x1": (v1 / var, (v1 + vt3) / var), "x2": (v2 / var, v2 / var), "x3": (0.0, vt3 / var)}
    rows, worst, widths = [], 0.0, []
    for k, v in b.items():
        f0, t0 = known.get(k, (None, None))
        worst = max([worst] + [abs(x - y) for x, y in ((v["first"], f0), (v["total"], t0)) if y is not None])
        widths += [(v[c][1] - v[c][0]) / 2 for c in ("first_ci95", "total_ci95")]
        rows.append([k, f"{dec(v['first'], 4)} ({dec(f0, 4)})", f"[{dec(v['first_ci95'][0])}, {dec(v['first_ci95'][1])}]",
                     f"{dec(v['total'], 4)} ({dec(t0, 4)})", f"[{dec(v['total_ci95'][0])}, {dec(v['total_ci95'][1])}]"])
    out = table(["key", "first (known)", "first 95 % interval", "total (known)", "total 95 % interval"], rows,
                ["---"] * 5)
    d = s.get("design", {})
    out += ["", f"N = {d.get('samples')} ({d.get('method')}, scramble {d.get('scramble')}), {s.get('runs')} runs, "
                f"{s.get('failed')} failed, {s.get('sensitivity_method', {}).get('bootstrap')} bootstrap resamples "
                f"(a = {label(ca)}, b = {label(cb)}): largest difference from a known index {dec(worst, 4)}, "
                f"bootstrap half-widths {dec(min(widths), 3)}-{dec(max(widths), 3)}."]
    return out


def ishigami_morris(a):
    """mu, mu*, sigma of the Ishigami inputs with their intervals, beside their exact values
    under the Morris design with p = 4 levels (a = 7, b = 0.1; tests/sim/morris_test.cpp)."""
    path = a.inputs[0]
    s = load_json(path, "a sweep's summary.json")
    if "screening" not in s:
        die(f"{path}: key 'screening': expected a Morris screening block")
    b = metric_block(path, s["screening"], "y")
    d = s.get("design", {})
    exact = {}
    if d.get("levels") == 4:
        sn, pi4 = math.sin(math.pi / 3), math.pi ** 4
        hi, lo = 1.5 * sn * (1 + 0.1 * pi4), 1.5 * sn * (1 + 0.1 * pi4 / 81)
        e3 = 1.5 * 0.1 * (pi4 - pi4 / 81) * sn
        exact = {"x1": ((hi + lo) / 2, (hi + lo) / 2, (hi - lo) / 2), "x2": (0.0, 7.875, 7.875),
                 "x3": (0.0, e3 / 2, e3 / math.sqrt(2))}

    def cell(v, name, i):
        known = f" ({dec(exact[k][i], 2)})" if k in exact else ""
        ci = v[f"{name}_ci95"]
        return f"{dec(v[name], 2)}{known} [{dec(ci[0], 2)}, {dec(ci[1], 2)}]"

    rows = []
    for k, v in b.items():
        rows.append([k] + [cell(v, n, i) for i, n in enumerate(("mu", "mu_star", "sigma"))])
    out = table(["key", "mu (exact) [95 %]", "mu* (exact) [95 %]", "sigma (exact) [95 %]"], rows, ["---"] * 4)
    m = s.get("screening_method", {})
    out += ["", f"r = {d.get('trajectories')} trajectories, p = {d.get('levels')} levels (Delta = "
                f"{dec(m.get('delta'), 3)}), {s.get('runs')} runs, {s.get('failed')} failed, "
                f"{m.get('bootstrap')} bootstrap resamples over the trajectories; effects on the unit scale."]
    return out


def takeover_sobol(a):
    path = a.inputs[0]
    s = load_json(path, "a sweep's summary.json")
    runs = results(a.inputs[1]) if len(a.inputs) > 1 else []
    blocks = sorted(sensitivity_blocks(path, s), key=lambda pb: -(pb[0].get("observers") or 0))
    out = []
    for point, block in blocks:
        t = metric_block(path, block, "takeover_time_s")
        o = metric_block(path, block, "overlap_s")
        n = point.get("observers")
        group = [r for r in runs if r.get("point", {}).get("observers") == n]
        by_lambda = sum(1 for r in group if r["metrics"].get("performer_end") == "acquiesced_lambda")
        not_done = sum(1 for r in group if not r["metrics"].get("task_done"))
        if out:
            out.append("")
        out += [f"{n} observers ({len(group)} runs):", ""]
        out += table(["key", "takeover_time_s first", "total", "overlap_s first", "total"],
                     [[k.split(".")[-1], index_cell(t[k], "first"), index_cell(t[k], "total"),
                       index_cell(o[k], "first"), index_cell(o[k], "total")] for k in t], ["---"] * 5)
        td = block.get("task_done")
        out += ["", f"The performer gave up by lambda (not psi) in {by_lambda} runs; the task was not done within "
                    f"duration_s in {not_done} (task_done_s null there, so it gets no indices); task_done (a rate), "
                    f"first / total: {brief(td) if isinstance(td, dict) and 'nulls' not in td else 'no indices'}."]
    d = s.get("design", {})
    out += ["", f"N = {d.get('samples')} ({d.get('method')}), {s.get('runs')} runs, {s.get('failed')} failed; "
                "bootstrap 95 % intervals."]
    return out


def mission_sobol(a):
    path = a.inputs[0]
    s = load_json(path, "a sweep's summary.json")
    ((_, block),) = sensitivity_blocks(path, s)
    ranges = s.get("ranges", {})
    c = metric_block(path, block, "chain_time_s")
    out = table(["key", "chain_time_s first [95 %]", "total [95 %]"],
                [[key_label(k, ranges), index_cell(v, "first"), index_cell(v, "total")] for k, v in c.items()],
                ["---"] * 3)
    runs = results(a.inputs[1]) if len(a.inputs) > 1 else []
    # The docking-class counter, under its name before and since it was named for what it counts.
    fa = "failed_attempts" if "failed_attempts" in block or any("failed_attempts" in r["metrics"] for r in runs[:1]) \
        else "failed_class_activations"
    key = "alliance.delta_fast_per_s"
    if runs and key in ranges:
        lo, hi = ranges[key]["lo"], ranges[key]["hi"]
        bins = 6
        step = (hi - lo) / bins
        groups = [[] for _ in range(bins)]
        for r in runs:
            v = r["point"][key]
            groups[min(int((v - lo) / step), bins - 1)].append(r["metrics"])
        mean = lambda ms, k: sum(m[k] for m in ms) / len(ms) if ms else None  # noqa: E731
        rows = [["runs"] + [str(len(g)) for g in groups],
                ["chain_time_s (s)"] + [num(mean(g, "chain_time_s")) for g in groups],
                ["docking_time_s (s)"] + [num(mean(g, "docking_time_s")) for g in groups],
                [fa] + [num(mean(g, fa)) for g in groups]]
        out += ["", "Means over every run, by delta_fast (/s):", ""]
        out += table(["delta_fast_per_s"] + [f"{label(round(lo + i * step, 6))}-{label(round(lo + (i + 1) * step, 6))}"
                                             for i in range(bins)], rows)
        done = sum(1 for r in runs if r["metrics"].get("result") == "done")
        out += ["", f"{len(runs)} runs, {s.get('failed')} failed, {done} with the result \"done\" (chain formed)."]
    lines = []
    for m in ("docking_time_s", fa):
        b = block.get(m)
        if isinstance(b, dict) and "nulls" not in b:
            lines.append(f"{m} {brief(b)}")
    zero = sorted(m for m, b in block.items()
                  if isinstance(b, dict) and "nulls" not in b and all(v.get("first") is None for v in b.values())
                  and m not in ("robots",))
    text = "Other metrics, first / total for the keys with a total of at least 0.01: " + "; ".join(lines) + "."
    scored = [b for b in block.values() if isinstance(b, dict) and "nulls" not in b]
    exact = [k for k in c if all(v[k].get("first") is None or
                                 [v[k]["first"], v[k]["total"]] + v[k]["first_ci95"] + v[k]["total_ci95"] == [0] * 6
                                 for v in scored)]
    text += (" Keys with indices of exactly 0 for every metric: " +
             (", ".join(key_label(k, ranges) for k in exact) if exact else "none") + ".")
    if zero:
        text += " No indices (zero variance): " + ", ".join(f"`{m}`" for m in zero) + "."
    d = s.get("design", {})
    out += ["", text, "", f"N = {d.get('samples')} ({d.get('method')}) x {s.get('replications')} replications; "
                          "indices on each design row's mean; bootstrap 95 % intervals."]
    return out


# ---- docking-trials ---------------------------------------------------------------------

def docking(a):
    path = a.inputs[0]
    doc = load_one(path)
    m = doc["metrics"]
    rows = m.get("docking_time_by_failures")
    if not isinstance(rows, list) or not rows:
        die(f"figure_tables.py: {path}: key 'metrics.docking_time_by_failures': expected a list of rows")
    rows = sorted((r for r in rows if r.get("n", 0) > 0), key=lambda r: r["failed_attempts"])

    def ci(r):
        c = r.get("ci95")
        return f"{r['mean'] - c:.0f}-{r['mean'] + c:.0f}" if isinstance(c, (int, float)) else \
            f"{c[0]:.0f}-{c[1]:.0f}" if isinstance(c, list) else "-"

    out = table(["failed attempts", "runs", "mean (s)", "95 % interval (s)", "median (s)", "p95 (s)"],
                [[str(r["failed_attempts"]), str(r["n"]), f"{r['mean']:.0f}", ci(r), f"{r['p50']:.0f}",
                  f"{r['p95']:.0f}"] for r in rows])
    slope = weighted_slope(rows)
    first = next((r["mean"] for r in rows if r["failed_attempts"] == 1), None)
    zero = next((r["mean"] for r in rows if r["failed_attempts"] == 0), None)
    cfg = doc.get("config", {})
    metric = m.get("seconds_per_failed_attempt")
    same = isinstance(metric, (int, float)) and abs(metric - slope) < 0.05
    text = (f"{m.get('trials', cfg.get('trials'))} missions (seed {doc.get('seed')}), {m.get('docks')} docks: "
            f"**{slope:+.1f} s per failed attempt** by least squares over the runs (the figure's dashed line"
            + (", and the metric `seconds_per_failed_attempt`" if same else
               f"; the metric `seconds_per_failed_attempt`: {num(metric)} s") + "; thesis: about 30 s)")
    if first is not None and zero is not None:
        text += f"; the first failed attempt costs {first - zero:+.0f} s"
    text += (f". {100 * m.get('share_of_docks_with_takeover', 0):.2f} % of docks needed a takeover "
             f"({m.get('takeovers_per_dock')} takeovers per dock); chains not formed within duration_s: "
             f"{m.get('chains_not_formed')}.")
    return out + ["", text]


# ---- blocks -----------------------------------------------------------------------------

def documents(root):
    paths = []
    for d in DOCS:
        p = os.path.join(root, d)
        if os.path.isfile(p):
            paths.append(p)
        elif os.path.isdir(p):
            paths += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".md"))
    return paths


def parse_blocks(path, lines, problems):
    """[(name, begin line index, end line index)]; unbalanced markers go to problems."""
    blocks, open_ = [], None
    for i, line in enumerate(lines):
        b, e = BEGIN.match(line), END.match(line)
        if b:
            if open_:
                problems.append(f"{path}:{i + 1}: block '{b.group(1)}' begins inside block '{open_[0]}'")
            open_ = (b.group(1), i)
        elif e:
            if not open_ or open_[0] != e.group(1):
                problems.append(f"{path}:{i + 1}: end of block '{e.group(1)}' without its begin")
            else:
                blocks.append((open_[0], open_[1], i))
            open_ = None
    if open_:
        problems.append(f"{path}:{open_[1] + 1}: block '{open_[0]}' has no end line")
    return blocks


def fragment(root, name):
    p = os.path.join(root, "docs", "figures", name + ".md")
    if not os.path.isfile(p):
        return None
    with open(p, encoding="utf-8") as f:
        return f.read().strip("\n").split("\n")


def sync(a):
    problems = []
    for path in documents(a.root):
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        blocks = parse_blocks(path, lines, problems)
        changed = False
        for name, b, e in reversed(blocks):
            text = fragment(a.root, name)
            if text is None:
                problems.append(f"{path}:{b + 1}: block '{name}': no docs/figures/{name}.md")
                continue
            if lines[b + 1:e] != text:
                lines[b + 1:e] = text
                changed = True
        if changed:
            with open(path, "w", encoding="utf-8") as f:
                f.write("\n".join(lines))
            print(f"figure_tables.py: updated {os.path.relpath(path, a.root)}", file=sys.stderr)
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def check(a):
    problems, shown = [], set()
    figdir = os.path.join(a.root, "docs", "figures")
    for path in documents(a.root):
        rel = os.path.relpath(path, a.root)
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        for name, b, e in parse_blocks(rel, lines, problems):
            shown.add(name)
            text = fragment(a.root, name)
            if text is None:
                problems.append(f"{rel}:{b + 1}: block '{name}': no docs/figures/{name}.md")
            elif lines[b + 1:e] != text:
                problems.append(f"{rel}:{b + 1}: block '{name}' differs from docs/figures/{name}.md "
                                "(run: bash scripts/figures.sh --sync)")
        for i, line in enumerate(lines):
            for target in IMAGE.findall(line):
                full = os.path.normpath(os.path.join(os.path.dirname(path), target))
                if os.path.dirname(full) == os.path.normpath(figdir) and not os.path.isfile(full):
                    problems.append(f"{rel}:{i + 1}: image {target} does not exist")
    present = sorted(os.listdir(figdir)) if os.path.isdir(figdir) else []
    for f in present:
        if f.endswith(".md") and f[:-3] not in shown:
            problems.append(f"docs/figures/{f}: shown by no block of README.md or docs/*.md")
    if a.expect is not None:
        for f in sorted(set(present) - set(a.expect)):
            problems.append(f"docs/figures/{f}: not written by scripts/figures.sh (see its --list)")
        for f in sorted(set(a.expect) - set(present)):
            problems.append(f"docs/figures/{f}: missing (bash scripts/figures.sh regenerates it)")
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


TABLES = {"alliance": alliance, "observers": observers, "tau-mac": tau_mac, "impatience": impatience, "tasks": tasks,
          "ishigami": ishigami, "ishigami-morris": ishigami_morris, "takeover-sobol": takeover_sobol, "mission-sobol": mission_sobol,
          "docking": docking}




def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=sorted(TABLES) + ["sync", "check"])
    ap.add_argument("inputs", nargs="*")
    ap.add_argument("--out")
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--expect", nargs="*")
    a = ap.parse_args()
    a.root = os.path.abspath(a.root)
    if a.what == "sync":
        return sync(a)
    if a.what == "check":
        return check(a)
    if not a.inputs or not a.out:
        die(f"figure_tables.py {a.what}: expected INPUT... --out FILE.md")
    lines = TABLES[a.what](a)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
