#!/usr/bin/python3
"""The shape of figure 7.8 in an alliance-takeover run: when the performer last reported
progress, how high the taker's motivation already was then, how fast it rose after it,
and when it crossed theta (the takeover).

    /usr/bin/python3 scripts/takeover_shape.py DOC [--set KEY=VALUE]... [--seed N] [--bin BIN] [--json]
        runs `gremlins run DOC --trace` (the same --set overrides and seed) and reads the trace
    /usr/bin/python3 scripts/takeover_shape.py --trace TRACE [--json]
        reads a trace written before

Prints one line (or one JSON object with --json):

    last_report_s  the performer's (robot 0's) last board change before the takeover: its
                   entry into the set it stalls in
    heard_s        the taker's first motivation change point after it (the report heard;
                   under reset per_set the reset to 0, under once_per_peer the new rate);
                   the report's own time if it changed nothing (same divisor, no reset)
    m_report       the taker's motivation then, as a fraction of theta
    tail_rate      the rate it climbed at from then to the takeover, and its reason(s)
    slope          (m at the takeover - m at heard_s) / (takeover - heard_s), 1/s
    takeover_s     the taker's activation of the class (robot, time)
    activations    activations of the class's first set by impatience (1: one clean takeover)

Needs an alliance-takeover trace (docs/trace.md). Bad input exits 2 with one message.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from plot_stats import die  # noqa: E402
from gremlins.trace import TraceError, read_trace  # noqa: E402


def shape(header, events):
    if header.get("kind") != "alliance-takeover":
        die(f"takeover_shape.py: expected an alliance-takeover trace, got kind {header.get('kind')!r}")
    entry = None
    for c in header.get("classes", []):
        if c.get("sets"):
            entry = c["sets"][0]
    takeover = next((e for e in events if e["ev"] == "activate" and e["robot"] != 0
                     and e["set"] == entry and e["cause"] == "impatience"), None)
    activations = sum(1 for e in events if e["ev"] == "activate" and e["set"] == entry
                      and e["cause"] == "impatience")
    out = {"takeover_s": None, "taker": None, "last_report_s": None, "stall_set": None,
           "heard_s": None, "m_report": None, "tail_rate": None, "tail_reasons": [],
           "slope": None, "activations": activations}
    if takeover is None:
        return out
    t_k, taker = takeover["t"], takeover["robot"]
    out["takeover_s"], out["taker"] = t_k, taker
    report = None
    for e in events:
        if e["t"] > t_k:
            break
        if e["robot"] == 0 and e["ev"] == "activate":
            report = e
    if report is None:
        return out
    out["last_report_s"], out["stall_set"] = report["t"], report["set"]
    mine = [e for e in events if e["ev"] == "motivation" and e["robot"] == taker and e["set"] == entry]
    before = [e for e in mine if e["t"] <= report["t"]]
    tail = [e for e in mine if report["t"] < e["t"] < t_k or (e["t"] == t_k and e["reason"] != "active")]
    at_k = next((e for e in mine if e["t"] == t_k and e["reason"] == "active"), None)
    if at_k is None or not (tail or before):
        return out
    if tail:  # the report changed the taker's motivation (a reset or a new rate)
        heard = tail[0]
        out["heard_s"], m0 = heard["t"], heard["m"]
    else:  # it did not (same divisor, no reset): m at the report from the last change point
        heard = before[-1]
        tail = [heard]
        out["heard_s"] = report["t"]
        m0 = heard["m"] + heard["rate"] * (report["t"] - heard["t"])
    out["m_report"] = m0 / heard["theta"]
    out["tail_rate"] = tail[-1]["rate"]
    out["tail_reasons"] = sorted({e["reason"] for e in tail})
    if t_k > out["heard_s"]:
        out["slope"] = (at_k["m"] - m0) / (t_k - out["heard_s"])
    return out


def line(s):
    if s["takeover_s"] is None:
        return f"no takeover (impatient activations: {s['activations']})"
    if s["heard_s"] is None:
        return f"takeover {s['takeover_s']:.2f} s by robot {s['taker']}; no progress report before it"
    return (f"last report {s['last_report_s']:.2f} s (set {s['stall_set']} entered, heard {s['heard_s']:.2f} s, "
            f"m = {100 * s['m_report']:.1f} % of theta); tail rate {s['tail_rate']:.4g}/s "
            f"({', '.join(s['tail_reasons'])}), slope {s['slope']:.4g}/s; takeover {s['takeover_s']:.2f} s "
            f"by robot {s['taker']} ({s['takeover_s'] - s['last_report_s']:.1f} s after the report); "
            f"impatient activations {s['activations']}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("doc", nargs="?", help="an alliance-takeover experiment document to run")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--seed", help="passed to gremlins run")
    ap.add_argument("--bin", default=os.environ.get("GREMLINS_BIN", "build/apps/gremlins"))
    ap.add_argument("--trace", help="read this trace instead of running DOC")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if (a.doc is None) == (a.trace is None):
        die("takeover_shape.py: give an experiment document or --trace TRACE (one of them)")
    try:
        if a.trace:
            header, events = read_trace(a.trace)
        else:
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "run.trace")
                cmd = [a.bin, "run", a.doc, "--trace", path, "--out", os.path.join(d, "run.json")]
                if a.seed is not None:
                    cmd += ["--seed", a.seed]
                for kv in a.set:
                    cmd += ["--set", kv]
                try:
                    p = subprocess.run(cmd, capture_output=True, text=True)
                except OSError as e:
                    die(f"takeover_shape.py: cannot run {a.bin}: {e.strerror}")
                if p.returncode != 0:
                    die(f"takeover_shape.py: {' '.join(cmd)} failed: {p.stderr.strip()}")
                header, events = read_trace(path)
    except TraceError as e:
        die(f"takeover_shape.py: {e}")
    s = shape(header, events)
    print(json.dumps(s) if a.json else line(s))


if __name__ == "__main__":
    main()
