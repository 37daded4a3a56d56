#!/usr/bin/python3
"""Tests of the Python package python/gremlins (docs/python.md) against the built binary.

    /usr/bin/python3 tests/python/package_test.py BINARY SOURCE_DIR

Exit 0 when every check passes, 1 otherwise, 77 (skipped) when pandas is not installed.
The binary is called through a wrapper script that logs each command, so the cache
checks can tell whether a run really ran.
"""
import json
import math
import os
import stat
import subprocess
import sys
import tempfile

try:
    import pandas  # noqa: F401
except ImportError:
    print("SKIP: pandas is not installed (apt-get install python3-pandas; scripts/install-deps.sh does)")
    sys.exit(77)

BIN, SRC = (os.path.abspath(a) for a in sys.argv[1:3])
sys.path.insert(0, os.path.join(SRC, "python"))
import gremlins  # noqa: E402
from gremlins import sweeps as gsweeps  # noqa: E402

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def ishigami(x1, x2, x3, a=7.0, b=0.1):
    return math.sin(x1) + a * math.sin(x2) ** 2 + b * x3 ** 4 * math.sin(x1)


work = tempfile.mkdtemp(prefix="gremlins-pkg-test.")
log = os.path.join(work, "calls.log")
wrapper = os.path.join(work, "gremlins")
WRAPPER = f"""#!/bin/sh
echo "$*" >> '{log}'
if [ "$1" = run ] && [ -n "$GREMLINS_TEST_FAIL_RUN" ]; then
  echo "gremlins: run of x failed: $GREMLINS_TEST_FAIL_RUN" >&2; exit 1
fi
if [ "$1" = describe ] && [ "$3" = --json ] && [ -n "$GREMLINS_TEST_DESCRIBE" ]; then
  cat "$GREMLINS_TEST_DESCRIBE"; exit 0
fi
exec '{BIN}' "$@"
"""
with open(wrapper, "w") as f:
    f.write(WRAPPER)
os.chmod(wrapper, os.stat(wrapper).st_mode | stat.S_IXUSR)


def calls(command):
    if not os.path.exists(log):
        return 0
    return sum(1 for line in open(log) if line.split(" ", 1)[0] == command)


exp = os.path.join(SRC, "experiments", "ishigami.json")
cache = os.path.join(work, "cache")

# --- gremlins resolve (contract 4): the config `run` would run, without running it
out = subprocess.run([BIN, "resolve", exp, "--set", "a=3", "--seed", "5", "--run", "2"],
                     capture_output=True, text=True)
doc = json.loads(out.stdout) if out.returncode == 0 else {}
check(list(doc) == ["experiment", "kind", "seed", "run", "config"] and doc["seed"] == 5
      and doc["run"] == 2 and doc["config"]["a"] == 3.0, "resolve prints experiment, kind, seed, run, config")
ran = json.loads(subprocess.run([BIN, "run", exp, "--set", "a=3"], capture_output=True, text=True).stdout)
check(ran["config"] == doc.get("config"), "resolve's config is the one run runs")
bad = subprocess.run([BIN, "resolve", exp, "--set", "nokey=1"], capture_output=True, text=True)
check(bad.returncode == 2 and "nokey" in bad.stderr and not bad.stdout, "resolve: bad key exits 2 naming it")

# --- run twice: the second is a cache hit (no `gremlins run` process)
r1 = gremlins.run(exp, {"a": 3, "x1": 0.25}, seed=2, run=[0, 1], binary=wrapper, cache_dir=cache)
n_run = calls("run")
r2 = gremlins.run(exp, {"a": 3, "x1": 0.25}, seed=2, run=[0, 1], binary=wrapper, cache_dir=cache)
check(n_run == 2 and calls("run") == 2, f"second run() is a cache hit ({n_run} then {calls('run')} run processes)")
want = ishigami(0.25, 0.5, -2.0, a=3)
check(list(r1.runs.columns[:6]) == ["index", "a", "x1", "replication", "seed", "run"]
      and list(r1.runs["run"]) == [0, 1] and list(r1.runs["seed"]) == [2, 2]
      and all(abs(y - want) < 1e-12 for y in r1.runs["y"]) and r1.runs["error"].isna().all(),
      "run(): point columns, replication, seed, run, metric y, error")
check(r1.runs.equals(r2.runs) and r1.documents == r2.documents, "the cached result equals the run one")
check(r1.build.get("version_line", "").startswith("gremlins ") and r1.build.get("build_type"),
      "Result.build has the version line and the build record")
key = gremlins.runner.cache_key(json.loads(subprocess.run(
    [BIN, "resolve", exp, "--set", "a=3", "--set", "x1=0.25", "--seed", "2", "--run", "0"],
    capture_output=True, text=True).stdout), gremlins._binary.version_line(wrapper))
check(os.path.exists(os.path.join(cache, key[:2], key + ".json")),
      "cache key: sha256 of the canonical resolve object plus the version line")
# another binary with the same version line (here: the wrapper edited) runs again
with open(wrapper, "a") as f:
    f.write("# edited\n")
gremlins.run(exp, {"a": 3, "x1": 0.25}, seed=2, run=0, binary=wrapper, cache_dir=cache)
check(calls("run") == 3, "a different binary with the same version line misses the cache")

# units and categorical metrics from `describe KIND --json` (here a synthetic answer)
desc = os.path.join(work, "describe.json")
with open(desc, "w") as f:
    json.dump({"kind": "ishigami", "params": [{"key": "a", "type": "number", "unit": "1/s"}],
               "metrics": [{"name": "y", "categorical": True}]}, f)
wrapper2 = os.path.join(work, "gremlins-describe")
with open(wrapper2, "w") as f:
    f.write(WRAPPER)
os.chmod(wrapper2, 0o755)
os.environ["GREMLINS_TEST_DESCRIBE"] = desc
rd = gremlins.run(exp, {"a": 3, "x1": 0.25}, seed=2, binary=wrapper2, cache_dir=cache)
del os.environ["GREMLINS_TEST_DESCRIBE"]
check(rd.runs.attrs["units"] == {"a": "1/s"} and rd.runs["y"].dtype == object,
      "describe --json: point units in attrs, categorical metrics as raw values")

# --- a failed run is a row with its error, and is not cached
os.environ["GREMLINS_TEST_FAIL_RUN"] = "model exploded"
rf = gremlins.run(exp, {"x1": 0.75}, run=[0, 1], binary=wrapper, cache_dir=cache)
del os.environ["GREMLINS_TEST_FAIL_RUN"]
check(len(rf.runs) == 2 and all("model exploded" in e for e in rf.runs["error"])
      and list(rf.runs["run"]) == [0, 1], "failed runs are rows with their error text")
before = calls("run")
ok = gremlins.run(exp, {"x1": 0.75}, run=[0, 1], binary=wrapper, cache_dir=cache)
check(calls("run") == before + 2 and ok.runs["error"].isna().all(), "failed runs are not cached")
try:
    gremlins.run(exp, {"nokey": 1}, binary=wrapper, cache_dir=cache)
    check(False, "bad input raises GremlinsError")
except gremlins.GremlinsError as e:
    check("nokey" in str(e), "bad input raises GremlinsError naming the key")

# --- a tiny sweep, resumed, and load_sweep
sw = os.path.join(work, "s.json")
with open(sw, "w") as f:
    json.dump({"sweep": "t", "base": exp, "grid": {"x1": [0.5, 1.0]}, "replications": 2, "seed": 1}, f)
s = gremlins.sweep(sw, os.path.join(work, "s"), jobs=1, binary=wrapper)
ys = [ishigami(x, 0.5, -2.0) for x in (0.5, 0.5, 1.0, 1.0)]
check(list(s.runs["x1"]) == [0.5, 0.5, 1.0, 1.0] and list(s.runs["replication"]) == [0, 1, 0, 1]
      and list(s.runs["point_index"]) == [0, 0, 1, 1]
      and all(abs(a - b) < 1e-12 for a, b in zip(s.runs["y"], ys)), "sweep(): one row per run")
check(s.summary["runs"] == 4 and s.manifest["grid"] == {"x1": [0.5, 1.0]}, "sweep(): summary and manifest")
lines = open(os.path.join(work, "s", "results.jsonl")).read()
s2 = gremlins.sweep(sw, os.path.join(work, "s"), jobs=1, binary=wrapper)
check(open(os.path.join(work, "s", "results.jsonl")).read() == lines and s2.runs.equals(s.runs),
      "sweep() again resumes: nothing re-run")
check(gremlins.load_sweep(os.path.join(work, "s")).runs.equals(s.runs), "load_sweep reads the same rows")

# a run stopped by max_events: a failed row with error and stopped
bw = os.path.join(work, "b.json")
with open(bw, "w") as f:
    json.dump({"base": {"kind": "phold", "lps": 10, "end_time_s": 5}, "grid": {"end_time_s": [1, 50]},
               "max_events": 1000}, f)
b = gremlins.sweep(bw, os.path.join(work, "b"), jobs=1, binary=wrapper)
metric = [c for c in b.runs.columns if c not in ("index", "point_index", "end_time_s", "replication",
                                                 "seed", "run", "error", "stopped")][0]
check(b.runs["error"].isna().tolist() == [True, False] and "after 1000 events" in b.runs["error"][1]
      and b.runs["stopped"].tolist() == [None, "max_events"] and not math.isnan(b.runs[metric][0])
      and math.isnan(b.runs[metric][1]), f"a stopped sweep run is a row with its error (NaN {metric})")

# sweep argv: --set, --jobs, --resume, and mpirun -n K in front
argv = gsweeps._sweep_argv("/x/gremlins", "f.json", "o", {"a": 3, "mode": "mac"}, 2, True, None)
check(argv == ["/x/gremlins", "sweep", "f.json", "--out", "o", "--quiet", "--resume", "--jobs", "2",
               "--set", "a=3", "--set", 'mode="mac"'], "sweep argv with overrides")
if subprocess.run(["sh", "-c", "command -v mpirun"], capture_output=True).returncode == 0:
    argv = gsweeps._sweep_argv("/x/gremlins", "f.json", "o", None, None, False, 3)
    check(argv[1:] == ["-n", "3", "/x/gremlins", "sweep", "f.json", "--out", "o", "--quiet"]
          and argv[0].endswith("mpirun"), "sweep argv under mpirun -n K")
try:
    so = gremlins.sweep(sw, os.path.join(work, "so"), overrides={"a": 3}, jobs=1, binary=wrapper)
    ys3 = [ishigami(x, 0.5, -2.0, a=3) for x in (0.5, 0.5, 1.0, 1.0)]
    check(all(abs(a - b) < 1e-12 for a, b in zip(so.runs["y"], ys3)), "sweep(overrides=) changes the runs")
except gremlins.GremlinsError as e:
    print(f"note: this binary's sweep has no --set ({str(e).splitlines()[0]}): only the argv is tested")

# --- series in long form and categorical metrics, from a synthetic sweep folder
syn = os.path.join(work, "syn")
os.makedirs(syn)
rows = [
    {"index": 0, "point_index": 0, "point": {"robots": 3}, "replication": 0, "status": "ok", "seed": 1,
     "run": 0, "metrics": {"t_s": 1.5, "leader": 2, "climb": {"outcome": "success", "robots": [0, 1]}},
     "series": {"in_class": {"unit": "robots", "t_s": [0.0, 1.0, 2.5], "values": [0, 1, 2]},
                "leader": {"unit": "id", "t_s": [0.0, 3.0], "values": [None, 2]}}},
    {"index": 1, "point_index": 0, "point": {"robots": 3}, "replication": 1, "status": "failed",
     "error": "boom", "experiment": "e", "kind": "k", "seed": 1, "run": 1},
    {"index": 2, "point_index": 1, "point": {"robots": 5}, "replication": 0, "status": "ok", "seed": 1,
     "run": 0, "metrics": {"t_s": 2.5, "leader": 4, "climb": {"outcome": "stuck"}},
     "series": {"in_class": {"unit": "robots", "t_s": [0.5], "values": [3]}}},
]
with open(os.path.join(syn, "results.jsonl"), "w") as f:
    f.write("".join(json.dumps(r) + "\n" for r in rows) + '{"index": 3, "poi')
with open(os.path.join(syn, "summary.json"), "w") as f:
    json.dump({"points": [{"point_index": 0, "metrics": {"leader": {"n": 1, "counts": {"2": 1}}}}]}, f)
ls = gremlins.load_sweep(syn)
ser = ls.series
check(list(ser.columns) == ["index", "run", "time", "series", "value"] and len(ser) == 6
      and ser[ser.series == "leader"]["value"].isna().tolist() == [True, False]
      and ser[ser["index"] == 2]["value"].tolist() == [3.0], "series: long form, null as NaN")
check(ser.attrs["units"] == {"in_class": "robots", "leader": "id"}, "series units in attrs")
check(ls.runs["error"].tolist()[1] == "boom" and math.isnan(ls.runs["t_s"][1])
      and ls.runs["climb.outcome"].tolist() == ["success", None, "stuck"] and "climb.robots" not in ls.runs,
      "runs: failed row with its error, nested metrics dotted, lists left out")
check(ls.runs["leader"].dtype == object and ls.runs["leader"].tolist() == [2, None, 4],
      "categorical metric (counted in the summary) keeps its raw values")
check(any("torn last line" in w for w in ls.warnings) and len(ls.runs) == 3, "torn last line skipped with a warning")
with open(os.path.join(syn, "results.jsonl"), "w") as f:
    f.write(json.dumps({"index": 0, "point": {}, "run": 0, "metrics": {},
                        "series": {"x": {"unit": "s", "t_s": [0, 1], "values": [1]}}}) + "\n")
try:
    gremlins.load_sweep(syn)
    check(False, "series of unequal lengths rejected")
except gremlins.GremlinsError as e:
    check("t_s has 2 entries, values 1" in str(e), "series of unequal lengths rejected")

# --- load_trace on a small trace
tr = os.path.join(work, "t.trace")
subprocess.run([BIN, "run", os.path.join(SRC, "experiments", "alliance-takeover.json"), "--set", "observers=2",
                "--trace", tr], check=True, stdout=subprocess.DEVNULL)
header, events = gremlins.trace.read_trace(tr)
t = gremlins.load_trace(tr)
check(len(t) == len(events) and list(t.columns[:2]) == ["t", "ev"] and t.attrs["header"] == header
      and t["t"].is_monotonic_increasing, "load_trace: one row per record, header in attrs")
act = gremlins.load_trace(tr, events=["activate"])
check(len(act) == sum(e["ev"] == "activate" for e in events) > 0 and set(act["ev"]) == {"activate"},
      "load_trace(events=) keeps only those records")
with open(os.path.join(work, "v9.trace"), "w") as f:
    f.write('{"format": "gremlins-trace", "version": 9}\n')
try:
    gremlins.load_trace(os.path.join(work, "v9.trace"))
    check(False, "an unknown trace version is refused")
except gremlins.TraceError as e:
    check("version" in str(e) and "v9.trace" in str(e), "an unknown trace version is refused")

# --- Sobol' indices of a tiny Ishigami sweep, without and with a grid
pi = math.pi
rng = {k: {"lo": -pi, "hi": pi} for k in ("x1", "x2", "x3")}
for name, extra in (("sob", {}), ("sobg", {"grid": {"a": [7, 3]}})):
    f = os.path.join(work, name + ".json")
    with open(f, "w") as fh:
        json.dump({"sweep": name, "base": {"kind": "ishigami"}, "seed": 4, **extra,
                   "design": {"method": "sobol", "samples": 64}, "ranges": rng,
                   "analysis": {"sensitivity": True, "bootstrap": 20}}, fh)
    res = gremlins.sweep(f, os.path.join(work, name), jobs=1, binary=wrapper)
    si = gremlins.sobol_indices(res)
    if not extra:
        block = res.summary["sensitivity"]["y"]
        check(list(si.columns) == ["metric", "key", "first", "first_lo", "first_hi", "total", "total_lo", "total_hi"]
              and si["key"].tolist() == ["x1", "x2", "x3"]
              and si["total"].tolist() == [block[k]["total"] for k in ("x1", "x2", "x3")]
              and si["first_lo"].tolist() == [block[k]["first_ci95"][0] for k in ("x1", "x2", "x3")],
              "sobol_indices: the summary's indices and intervals, one row per metric and key")
        check(si.set_index("key")["total"]["x3"] > 0.05 and abs(si.set_index("key")["first"]["x3"]) < 0.2,
              "sobol_indices: x3 acts only through interactions (total > 0, first near 0)")
        check(gremlins.sobol_indices(os.path.join(work, name)).equals(si), "sobol_indices of a folder")
    else:
        check(si["grid_point"].tolist() == [0, 0, 0, 1, 1, 1] and si["a"].tolist() == [7, 7, 7, 3, 3, 3],
              "sobol_indices with a grid: grid_point and the point's keys")

# --- Morris measures of a tiny Ishigami screening sweep (the binary's summary layout)
f = os.path.join(work, "mor.json")
with open(f, "w") as fh:
    json.dump({"sweep": "mor", "base": {"kind": "ishigami"}, "seed": 4,
               "design": {"method": "morris", "trajectories": 8}, "ranges": rng,
               "analysis": {"screening": True, "bootstrap": 20}}, fh)
res = gremlins.sweep(f, os.path.join(work, "mor"), jobs=1, binary=wrapper)
mi = gremlins.morris_indices(res)
block = res.summary["screening"]["y"]
check(mi["key"].tolist() == ["x1", "x2", "x3"]
      and list(mi.columns[:5]) == ["metric", "key", "mu", "mu_star", "sigma"]
      and mi["mu_star"].tolist() == [block[k]["mu_star"] for k in ("x1", "x2", "x3")]
      and mi["mu_star_lo"].tolist() == [block[k]["mu_star_ci95"][0] for k in ("x1", "x2", "x3")],
      "morris_indices: the summary's measures and intervals, one row per metric and key")
try:
    gremlins.morris_indices(os.path.join(work, "sob"))
    check(False, "morris_indices of a Sobol' sweep is refused")
except gremlins.GremlinsError as e:
    check("sobol_indices" in str(e), "morris_indices of a Sobol' sweep is refused")

if not failures:
    subprocess.run(["rm", "-rf", work])
print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
