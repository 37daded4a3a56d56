#!/usr/bin/python3
"""Where a replay page draws the robots against where the trace puts them.

    /usr/bin/python3 tests/replay/pose_check.py TRACE PAGE.html [--t T ...] [--n N] [--far M]

For each time (--t, or N times spread over the page's range) it asks the page for
gremlinsReplay.state(t) and compares every robot's (x, y) with the trace's own pose records
extrapolated along the arc from the last record at or before t (docs/trace.md), and prints
per time how many robots are more than M metres off (default 0.5) and the worst one.
The pose records are read line by line (only the pose lines are parsed), so a trace of a
few hundred MB needs no more memory than its poses. Exits 1 on a page error.

As a module: read_poses(path) and offsets(poses, page_states) serve the browser test.
"""
import argparse
import bisect
import json
import math
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))


def read_poses(path):
    """{robot: (times, records)}: the trace's pose records (t, x, y, theta, v, omega)."""
    out = {}
    with open(path, encoding="utf-8") as f:
        f.readline()
        for line in f:
            if '"ev":"pose"' not in line:
                continue
            e = json.loads(line)
            ts, rs = out.setdefault(e["robot"], ([], []))
            ts.append(e["t"])
            rs.append((e["t"], e["x"], e["y"], e["theta"], e.get("v", 0.0), e.get("omega", 0.0)))
    return out


def truth(poses, robot, t):
    """(x, y, theta) of robot at t by the arc formula; None without pose records."""
    if robot not in poses:
        return None
    ts, rs = poses[robot]
    i = bisect.bisect_right(ts, t) - 1
    if i < 0:
        return rs[0][1:4]
    t0, x, y, th, v, om = rs[i]
    dt = t - t0
    if abs(om) < 1e-12:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    t2 = th + om * dt
    return x + v / om * (math.sin(t2) - math.sin(th)), y - v / om * (math.cos(t2) - math.cos(th)), t2


def offsets(poses, t, page_robots):
    """[(distance m, heading error rad, robot, page (x, y), trace (x, y))] at t, worst first;
    page_robots: the page state's robots ([{id, x, y, theta}])."""
    out = []
    for r in page_robots:
        want = truth(poses, r["id"], t)
        if want is None or r["x"] is None:
            if (want is None) != (r["x"] is None):
                out.append((math.inf, math.inf, r["id"], (r["x"], r["y"]), want))
            continue
        d = math.hypot(r["x"] - want[0], r["y"] - want[1])
        dth = abs(math.remainder(r["theta"] - want[2], 2 * math.pi))
        out.append((d, dth, r["id"], (r["x"], r["y"]), want[:2]))
    out.sort(key=lambda o: -o[0])
    return out


PAGE_POSES = "gremlinsReplay.state(%r).robots.map(function(r){return {id:r.id,x:r.x,y:r.y,theta:r.theta};})"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("page")
    ap.add_argument("--t", type=float, nargs="*")
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--far", type=float, default=0.5)
    a = ap.parse_args()
    from cdp import Browser
    poses = read_poses(a.trace)
    prof = tempfile.mkdtemp(prefix="gremlins-posecheck.")
    b = Browser(shutil.which("chromium"), prof)
    try:
        b.call("Page.navigate", {"url": "file://" + os.path.abspath(a.page)})
        b.wait_event("Page.loadEventFired", timeout=300)
        t0, t1 = b.eval("gremlinsReplay.range")
        times = a.t or [t0 + (t1 - t0) * (k + 0.5) / a.n for k in range(a.n)]
        worst_all = 0.0
        for t in times:
            off = offsets(poses, t, b.eval(PAGE_POSES % t))
            far = [o for o in off if o[0] > a.far]
            w = off[0] if off else None
            worst_all = max(worst_all, w[0] if w else 0)
            print(f"t={t:9.2f}  robots>{a.far} m off: {len(far):3d}  worst: " +
                  (f"robot {w[2]} {w[0]:.3f} m, drawn ({w[3][0]:.2f}, {w[3][1]:.2f}), trace ({w[4][0]:.2f}, {w[4][1]:.2f})"
                   if w else "-"))
        print(f"worst over all times: {worst_all:.4f} m")
        errors = b.console_errors()
    finally:
        b.close()
        shutil.rmtree(prof, ignore_errors=True)
    for e in errors:
        print("page error:", e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
