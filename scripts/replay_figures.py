#!/usr/bin/python3
"""Reference screenshots of the replay at 3, 30 and 100 robots.

    /usr/bin/python3 scripts/replay_figures.py OUT_DIR [--runs DIR] [--robots N ...] [--gremlins BIN]

For each team size it runs the mission with --trace (3: experiments/mission.json, the
default mission; otherwise experiments/team-mission.json --set robots=N), packs it with
`gremlins replay` under the default budget, and writes OUT_DIR/replay-robots-N.png: the
page at 1400 x 900 in headless Chromium (scripts/replay_shot.py) at 40 % of the climb
(70 % of the run when the chain did not form), reduced to a 64-colour palette.
Traces and pages go to --runs (default: a temporary folder, removed). The 100-robot run
takes one to two minutes of CPU and writes a trace of several hundred MB.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def shot_time(trace):
    """40 % into the climb, or 70 % of the run without one."""
    first = end = last = None
    with open(trace, encoding="utf-8") as f:
        f.readline()
        for line in f:
            if '"ev":"climb"' in line or '"ev":"climb_end"' in line:
                e = json.loads(line)
                if e["ev"] == "climb" and first is None:
                    first = e["t"]
                if e["ev"] == "climb_end":
                    end = e["t"]
            last = line
    t1 = json.loads(last)["t"] if last else 0
    if first is not None:
        return first + 0.4 * ((end if end is not None else t1) - first)
    return 0.7 * t1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--runs")
    ap.add_argument("--robots", type=int, nargs="*", default=[3, 30, 100])
    ap.add_argument("--gremlins", default=os.environ.get("GREMLINS_BIN", os.path.join(ROOT, "build", "apps", "gremlins")))
    a = ap.parse_args()
    if not os.access(a.gremlins, os.X_OK):
        print(f"replay_figures.py: no gremlins binary at {a.gremlins} (build first, or --gremlins)", file=sys.stderr)
        return 2
    if not shutil.which("chromium"):
        print("replay_figures.py: chromium is not installed", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    runs = a.runs or tempfile.mkdtemp(prefix="gremlins-replay-figures.")
    os.makedirs(runs, exist_ok=True)
    try:
        for n in a.robots:
            trace, page = os.path.join(runs, f"team-{n}.trace"), os.path.join(runs, f"team-{n}.html")
            doc = ["experiments/mission.json"] if n == 3 else ["experiments/team-mission.json", "--set", f"robots={n}"]
            print(f"replay_figures.py: {n} robots: gremlins run {' '.join(doc)} --trace", file=sys.stderr)
            subprocess.run([a.gremlins, "run", *doc, "--trace", trace], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            subprocess.run([a.gremlins, "replay", trace, "-o", page], check=True)
            png = os.path.join(a.out, f"replay-robots-{n}.png")
            t = shot_time(trace)
            subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "replay_shot.py"), page, png, "--t", f"{t:.3f}"],
                           check=True, stdout=subprocess.DEVNULL)
            try:
                from PIL import Image
                Image.open(png).convert("RGB").quantize(colors=64).save(png, optimize=True)
            except ImportError:
                pass
            print(f"{png}  (t = {t:.1f} s)")
            if not a.runs:
                os.remove(trace)
    finally:
        if not a.runs:
            shutil.rmtree(runs, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
