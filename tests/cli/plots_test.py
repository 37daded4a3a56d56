#!/usr/bin/python3
"""The plotting scripts on small real and synthetic inputs: each writes its PNG (a real
image, not empty), and bad input exits 2 with a message naming the file and the key;
takeover_shape.py reads figure 7.8's shape from the two takeover experiments; sweep plots
name their files after the sweep, the metric and the --where values (two slices never
overwrite each other); scripts/figures.sh plots one existing input into a folder of its
own and refuses to write docs/figures without --update-docs.

    /usr/bin/python3 tests/cli/plots_test.py GREMLINS SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

gremlins, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
py = sys.executable
scripts = os.path.join(src, "scripts")
work = tempfile.mkdtemp(prefix="gremlins-plots.")
failures = []


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def expect_png(label, args, names):
    r = run([py] + args)
    if r.returncode != 0:
        failures.append(f"{label}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
        return
    for n in names:
        p = os.path.join(work, n)
        if not os.path.exists(p) or os.path.getsize(p) < 5000:
            failures.append(f"{label}: {n} missing or too small")
        else:
            with open(p, "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n":
                    failures.append(f"{label}: {n} is not a PNG")


def expect_bad(label, args, needle):
    r = run([py] + args)
    if r.returncode != 2 or needle not in r.stderr:
        failures.append(f"{label}: expected exit 2 and {needle!r}, got {r.returncode}: {r.stderr.strip()}")


def expect_shape(label, args, want):
    r = run([py, os.path.join(scripts, "takeover_shape.py")] + args + ["--json"])
    if r.returncode != 0:
        failures.append(f"{label}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
        return
    got = json.loads(r.stdout)
    for k, v in want.items():
        if got.get(k) is None or abs(got[k] - v) > 1e-3 * max(1.0, abs(v)):
            failures.append(f"{label}: {k}: expected {v}, got {got.get(k)}")


ex = os.path.join(src, "experiments")
at = os.path.join(work, "at.trace")
run([gremlins, "run", os.path.join(ex, "alliance-takeover.json"), "--trace", at], check=True)
syn = os.path.join(work, "syn.trace")
run([py, os.path.join(src, "tests", "replay", "make_trace.py"), syn], check=True)
cl = os.path.join(work, "climb.trace")
run([gremlins, "run", os.path.join(ex, "climb.json"), "--trace", cl], check=True)
ct = os.path.join(work, "ct.json")
with open(ct, "w") as f:
    f.write(run([gremlins, "run", os.path.join(ex, "climb-trials.json"), "--set", "trials=40"], check=True).stdout)
fr = os.path.join(work, "frame.json")
with open(fr, "w") as f:
    f.write(run([gremlins, "run", os.path.join(ex, "frame.json"), "--set", "duration_s=60"], check=True).stdout)
fd = os.path.join(work, "fd.json")
with open(fd, "w") as f:
    f.write(run([gremlins, "run", os.path.join(ex, "failure-detection.json"), "--set", "trials=3",
                 "--set", "duration_s=300"], check=True).stdout)
sw = os.path.join(work, "sweep.json")
with open(sw, "w") as f:
    json.dump({"sweep": "tiny", "base": os.path.join(ex, "alliance-takeover.json"),
               "grid": {"alliance.delta_slow_per_s": [3.2, 6.4], "alliance.phi_s": [30, 60], "alliance.psi_s": [5, 10]},
               "replications": 2, "seed": 1}, f)
run([gremlins, "sweep", sw, "--out", os.path.join(work, "sw"), "--quiet", "--jobs", "1"], check=True)
dock = os.path.join(work, "dock.json")
with open(dock, "w") as f:
    json.dump({"kind": "docking-trials", "metrics": {"docking_time_by_failures": [
        {"failed_attempts": 0, "mean": 90, "sd": 20, "ci95": 5, "p50": 88, "p95": 130, "n": 50},
        {"failed_attempts": 1, "mean": 121, "sd": 22, "ci95": [112, 130], "p50": 118, "p95": 160, "n": 20}]}}, f)

expect_png("plot_alliance takeover", [os.path.join(scripts, "plot_alliance.py"), at, "--out", work],
           ["alliance-takeover-active.png", "alliance-takeover-motivation.png"])
expect_png("plot_alliance mission", [os.path.join(scripts, "plot_alliance.py"), syn, "--out", work, "--name", "m"],
           ["m-active.png", "m-motivation.png"])
expect_png("plot_climb lifts", [os.path.join(scripts, "plot_climb.py"), "lifts", cl, "--out", work], ["climb-lifts.png"])
expect_png("plot_climb times", [os.path.join(scripts, "plot_climb.py"), "times", ct, "--out", work], ["climb-times.png"])
expect_png("plot_mac", [os.path.join(scripts, "plot_mac.py"), "--frame", fr, "--detection", fd, "--out", work], ["mac-vs-n.png"])
expect_png("plot_docking", [os.path.join(scripts, "plot_docking.py"), dock, "--out", work], ["docking-fig79.png"])
res = os.path.join(work, "sw", "results.jsonl")
expect_png("plot_sweep_map heatmap", [os.path.join(scripts, "plot_sweep_map.py"), res, "--x", "alliance.delta_slow_per_s",
                                      "--y", "alliance.phi_s", "--where", "alliance.psi_s=10", "--metric", "takeover_time_s",
                                      "--out", work, "--name", "map"], ["map.png"])
expect_png("plot_sweep_map multiples", [os.path.join(scripts, "plot_sweep_map.py"), res, "--x", "alliance.delta_slow_per_s",
                                        "--y", "alliance.psi_s", "--where", "alliance.phi_s=60", "--metric", "task_done",
                                        "--style", "multiples", "--out", work, "--name", "mult"], ["mult.png"])

# File names: SWEEP_METRIC[_KEY=VALUE...][_STYLE], the sweep's name from sweep.json.
names = os.path.join(work, "names")
for w in ("5", "10"):
    run([py, os.path.join(scripts, "plot_sweep.py"), os.path.join(work, "sw", "summary.json"), "--x",
         "alliance.delta_slow_per_s", "--lines", "alliance.phi_s", "--where", f"alliance.psi_s={w}", "--metric",
         "class_activations", "--out", names])
    run([py, os.path.join(scripts, "plot_sweep_map.py"), res, "--x", "alliance.delta_slow_per_s", "--y", "alliance.phi_s",
         "--where", f"alliance.psi_s={w}", "--metric", "takeover_time_s", "--out", names])
want = {f"tiny_class_activations_alliance.psi_s={w}.png" for w in ("5", "10")} | \
       {f"tiny_takeover_time_s_alliance.psi_s={w}_map.png" for w in ("5", "10")}
got = set(os.listdir(names)) if os.path.isdir(names) else set()
if got != want:
    failures.append(f"sweep plot names: expected {sorted(want)}, got {sorted(got)}")

# figures.sh plots an existing result into a folder given on its command line.
dt = os.path.join(work, "dt.json")
with open(dt, "w") as f:
    f.write(run([gremlins, "run", os.path.join(ex, "docking-trials.json"), "--set", "trials=10"], check=True).stdout)
figs = os.path.join(work, "figs")
env = dict(os.environ, GREMLINS_BIN=gremlins)
r = run(["bash", os.path.join(scripts, "figures.sh"), "docking", "--from", dt, "--out", figs], env=env)
if r.returncode != 0 or sorted(os.listdir(figs) if os.path.isdir(figs) else []) != ["docking-fig79.md", "docking-fig79.png"]:
    failures.append(f"figures.sh docking --from: exit {r.returncode}: {r.stderr.strip()[-300:]}")
r = run(["bash", os.path.join(scripts, "figures.sh"), "docking", "--from", dt, "--out", os.path.join(src, "docs", "figures")],
        env=env)
if r.returncode != 2 or "--update-docs" not in r.stderr:
    failures.append(f"figures.sh into docs/figures without --update-docs: expected exit 2, got {r.returncode}: {r.stderr}")
r = run(["bash", os.path.join(scripts, "figures.sh"), "mac", "--from", dt, "--out", figs], env=env)
if r.returncode != 2:
    failures.append(f"figures.sh mac from one file: expected exit 2, got {r.returncode}")

# Refined: reset at the stage-5 report (84 s), then delta_slow / 1.4. Thesis readings: no
# reset after the first board, 91.8 % of theta at the stage-4 report (90 s), delta_slow / 3.
expect_shape("takeover_shape refined", ["--trace", at],
             {"last_report_s": 84, "stall_set": 5, "m_report": 0, "tail_rate": 6.4 / 1.4, "activations": 1})
expect_shape("takeover_shape thesis", [os.path.join(ex, "alliance-takeover-thesis.json"), "--bin", gremlins],
             {"last_report_s": 90, "stall_set": 4, "m_report": 0.9179, "tail_rate": 1.6 / 3, "slope": 1.6 / 3,
              "activations": 1})

v3 = os.path.join(work, "v3.trace")
with open(v3, "w") as f:
    f.write('{"format":"gremlins-trace","version":3,"kind":"mission"}\n')
expect_bad("unknown trace version", [os.path.join(scripts, "plot_alliance.py"), v3, "--out", work],
           "key 'version': expected one of [1, 2], got 3")
expect_bad("takeover_shape on another kind", [os.path.join(scripts, "takeover_shape.py"), "--trace", syn],
           "expected an alliance-takeover trace")
expect_bad("lifts without climb records", [os.path.join(scripts, "plot_climb.py"), "lifts", at, "--out", work],
           "no `climb` records")
expect_bad("docking without rows", [os.path.join(scripts, "plot_docking.py"), fr, "--out", work],
           "key 'metrics.docking_time_by_failures'")
expect_bad("sweep key not fixed", [os.path.join(scripts, "plot_sweep_map.py"), res, "--x", "alliance.delta_slow_per_s",
                                   "--y", "alliance.phi_s", "--metric", "takeover_time_s", "--out", work],
           "'alliance.psi_s' takes 2 values")
expect_bad("sweep unknown key", [os.path.join(scripts, "plot_sweep_map.py"), res, "--x", "nope", "--y", "alliance.phi_s",
                                 "--metric", "takeover_time_s", "--out", work], "'nope' is not a swept key")

# plot_sensitivity on a small Morris screening sweep of the Ishigami function: a mu*-sigma scatter.
mo = os.path.join(work, "morris.json")
with open(mo, "w") as f:
    rng = {"lo": -3.141592653589793, "hi": 3.141592653589793}
    json.dump({"sweep": "tiny-morris", "base": {"kind": "ishigami"}, "seed": 2,
               "design": {"method": "morris", "trajectories": 6},
               "ranges": {"x1": rng, "x2": rng, "x3": rng}, "analysis": {"screening": True, "bootstrap": 20}}, f)
run([gremlins, "sweep", mo, "--out", os.path.join(work, "mo"), "--quiet", "--jobs", "1"], check=True)
expect_png("plot_sensitivity morris", [os.path.join(scripts, "plot_sensitivity.py"),
                                       os.path.join(work, "mo", "summary.json"), "--out", work],
           ["tiny-morris_morris_y.png"])

# plot_mac_scale on tiny election and failure-detection sweeps (the study files' axes, two
# small team sizes): its PNGs and its table, one row per point.
for kind, base, grid, pngs in [
        ("election", "election.json",
         {"robots": [3, 5], "power_up": ["sequential", "window"], "mac.join_scheme": ["bursts", "thesis"]},
         ["election-scale-formation.png", "election-scale-members.png"]),
        ("detection", "failure-detection.json",
         {"robots": [3, 5], "mac.missed_polls": [1, 2], "victim": ["follower", "leader"], "trials": [2]},
         ["detection-scale-tradeoff.png", "detection-scale-latency.png"])]:
    sf = os.path.join(work, f"mac-{kind}.json")
    with open(sf, "w") as f:
        json.dump({"sweep": f"tiny-{kind}", "base": os.path.join(ex, base), "grid": grid, "replications": 2,
                   "base_overrides": {"duration_s": 300}}, f)
    sd = os.path.join(work, f"mac-{kind}")
    run([gremlins, "sweep", sf, "--out", sd, "--quiet", "--jobs", "2"], check=True)
    expect_png(f"plot_mac_scale {kind}", [os.path.join(scripts, "plot_mac_scale.py"), sd, work], pngs)
    table = os.path.join(work, f"{kind}-scale.md")
    rows = [l for l in open(table) if l.startswith("| ") and not l.startswith("| ---")] if os.path.exists(table) else []
    if len(rows) != 1 + 8:
        failures.append(f"plot_mac_scale {kind}: expected a header and 8 rows in {table}, got {len(rows)}")
expect_bad("plot_mac_scale on another kind", [os.path.join(scripts, "plot_mac_scale.py"), os.path.join(work, "mo"), work],
           "expected ok runs of one kind, election or failure-detection")
expect_bad("plot_mac_scale without results", [os.path.join(scripts, "plot_mac_scale.py"), work + "/none", work],
           "no such file")

for f in failures:
    print("FAIL", f)
print(f"plots: {len(failures)} failures")
shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failures else 0)
