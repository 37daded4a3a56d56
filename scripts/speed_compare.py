#!/usr/bin/python3
"""The speed workloads of docs/performance.md ("Exact shortcuts: before and after"), timed
side by side for two builds: each workload runs with the old and then the new binaries,
alternately, REPEATS times, and the best wall and CPU figures of each are kept (the best of
a few runs is the least disturbed by the machine's other work). Prints a markdown table.

    /usr/bin/python3 scripts/speed_compare.py --old OLD_DIR --new NEW_DIR [--repeats 3]
        [--only NAME ...] [--new-set KEY=VALUE ...]

OLD_DIR and NEW_DIR each hold `gremlins` and `alliance_bench` (a build's apps/gremlins and
bench/alliance_bench copied into a folder, or a build folder itself: both layouts are
looked up). `--new-set` adds `--set KEY=VALUE` to the new binary's `gremlins run` lines
only where the kind knows the key (`gremlins describe KIND --json`), so the new binary's
reference paths can be timed (e.g. --new-set alliance.event_driven=false). About 4 minutes
of CPU with 3 repeats. Real-time factors are simulated seconds per wall (CPU) second; the
climbing trials report wall seconds, as their check does.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

# name, label, arguments of `gremlins run` (None: alliance_bench), bench arguments
WORKLOADS = [
    ("mission100", "the mission, 100 robots (seed 1)", ["experiments/mission.json", "--set", "robots=100"], None),
    ("mission3", "the default mission (3 robots)", [], None),
    ("alliance", "ALLIANCE, 1000 robots x 8 sets, 10 Hz, ideal medium (600 s)", None, ["1000", "600"]),
    ("frame100", "frame, ring, 100 robots, 3600 s",
     ["experiments/frame.json", "--set", "robots=100", "--set", "duration_s=3600"], None),
    ("frame1000", "frame, ring, 1000 robots (2-byte ids), 600 s",
     ["experiments/frame.json", "--set", "robots=1000", "--set", "mac.id_bytes=2", "--set", "duration_s=600"], None),
    ("climb1000", "1000 climbing trials, 2 threads",
     ["experiments/climb-trials.json", "--set", "trials=1000", "--set", "threads=2"], None),
]


def find(d, name):
    for rel in (name, os.path.join("apps", name), os.path.join("bench", name)):
        p = os.path.join(d, rel)
        if os.access(p, os.X_OK) and os.path.isfile(p):
            return os.path.abspath(p)
    sys.exit(f"speed_compare.py: {d}: no executable {name} (looked in ., apps/, bench/)")


def known_keys(binary, kind, cache={}):
    if (binary, kind) not in cache:
        r = subprocess.run([binary, "describe", kind, "--json"], capture_output=True, text=True)
        keys = set()
        if r.returncode == 0:
            keys = {p["key"] for p in json.loads(r.stdout).get("params", [])}
        cache[(binary, kind)] = keys
    return cache[(binary, kind)]


def kind_of(args):
    path = os.path.join(ROOT, args[0]) if args else None
    if path is None:
        return "mission"
    with open(path) as f:
        return json.load(f).get("kind", "?")


def once(binary, bench, args, bench_args, extra):
    if args is None:
        r = subprocess.run([bench] + bench_args, capture_output=True, text=True, cwd=ROOT)
        if r.returncode != 0:
            sys.exit(f"speed_compare.py: {bench} {' '.join(bench_args)}: exit {r.returncode}: {r.stderr.strip()}")
        d = json.loads(r.stdout.strip().splitlines()[-1])
        return {"wall_rtf": d["real_time_factor"], "cpu_rtf": d.get("real_time_factor_cpu"), "wall_s": d.get("wall_s")}
    cmd = [binary, "run"] + args
    for kv in extra:
        cmd += ["--set", kv]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        sys.exit(f"speed_compare.py: {' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    t = json.loads(r.stdout)["timing"]
    return {"wall_rtf": t["real_time_factor"], "cpu_rtf": t.get("real_time_factor_cpu"), "wall_s": t["wall_s"],
            "cpu_s": t.get("cpu_s")}


def best(runs, key, lower=False):
    vals = [r[key] for r in runs if r.get(key) is not None]
    if not vals:
        return None
    return min(vals) if lower else max(vals)


def fx(v):
    return "-" if v is None else f"{v:,.0f}x".replace(",", " ")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", nargs="*", default=None, help="workload names: " + ", ".join(w[0] for w in WORKLOADS))
    ap.add_argument("--new-set", nargs="*", default=[], metavar="KEY=VALUE")
    a = ap.parse_args()
    if a.repeats < 1:
        sys.exit("speed_compare.py: --repeats: expected an integer >= 1")
    old = (find(a.old, "gremlins"), find(a.old, "alliance_bench"))
    new = (find(a.new, "gremlins"), find(a.new, "alliance_bench"))
    names = [w[0] for w in WORKLOADS]
    for n in a.only or []:
        if n not in names:
            sys.exit(f"speed_compare.py: --only {n}: expected one of {', '.join(names)}")
    for kv in a.new_set:
        if "=" not in kv:
            sys.exit(f"speed_compare.py: --new-set {kv}: expected KEY=VALUE")
    ver = [subprocess.run([b, "--version"], capture_output=True, text=True).stdout.strip() for b in (old[0], new[0])]
    print(f"old `{ver[0]}`, new `{ver[1]}`" + (f" with {' '.join(a.new_set)}" if a.new_set else "") +
          f"; best of {a.repeats}, alternating; load average {os.getloadavg()[0]:.1f} at the start.\n")
    print("| workload | command | old: wall (CPU) | new: wall (CPU) | new / old, wall (CPU) |")
    print("| --- | --- | --- | --- | --- |")
    for name, label, args, bench_args in WORKLOADS:
        if a.only and name not in a.only:
            continue
        extra = []
        if args is not None and a.new_set:
            keys = known_keys(new[0], kind_of(args))
            extra = [kv for kv in a.new_set if kv.split("=", 1)[0] in keys]
        runs_old, runs_new = [], []
        for _ in range(a.repeats):
            runs_old.append(once(old[0], old[1], args, bench_args, []))
            runs_new.append(once(new[0], new[1], args, bench_args, extra))
        if args is None:
            cmd = "alliance_bench " + " ".join(bench_args)
        else:
            cmd = "gremlins run " + " ".join(args + [x for kv in extra for x in ("--set", kv)])
        if name == "climb1000":
            o, n = best(runs_old, "wall_s", True), best(runs_new, "wall_s", True)
            oc = min(r["cpu_s"] for r in runs_old)
            nc = min(r["cpu_s"] for r in runs_new)
            print(f"| {label} | `{cmd.strip()}` | {o:.2f} s ({oc:.2f} s CPU) | {n:.2f} s ({nc:.2f} s CPU) | "
                  f"{o / n:.2f}x faster ({oc / nc:.2f}x) |")
            continue
        ow, oc = best(runs_old, "wall_rtf"), best(runs_old, "cpu_rtf")
        nw, nc = best(runs_new, "wall_rtf"), best(runs_new, "cpu_rtf")
        ratio = f"{nw / ow:.2f}x" + (f" ({nc / oc:.2f}x)" if oc and nc else "")
        print(f"| {label} | `{cmd.strip()}` | {fx(ow)} ({fx(oc)}) | {fx(nw)} ({fx(nc)}) | {ratio} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
