#!/usr/bin/python3
"""Cross-checks the sweep's Sobol indices against OpenTURNS (Debian's python3-openturns).

Runs a Saltelli-scheme sweep of the "ishigami" kind with a grid beside the design, rebuilds
the matrices A, B and E_i = A with column i from B from results.jsonl, checks that the
points really have that structure, feeds the same matrices and outputs to OpenTURNS'
MauntzKucherenkoSensitivityAlgorithm (the first-order estimator of Saltelli et al. 2010)
and JansenSensitivityAlgorithm (Jansen's total-order estimator), and requires the two
implementations to agree to 1e-9 for every key and grid point.

Usage: sensitivity_openturns_test.py GREMLINS_BINARY
"""
import json
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile

import openturns as ot

N = 256
KEYS = ["x1", "x2", "x3"]


def main():
    binary = sys.argv[1]
    work = pathlib.Path(tempfile.mkdtemp(prefix="gremlins-ot-"))
    try:
        return check(binary, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def check(binary, work):
    sweep = {
        "sweep": "ishigami-ot",
        "base": {"kind": "ishigami"},
        "seed": 11,
        "grid": {"b": [0.1, 0.3]},
        "design": {"method": "sobol", "samples": N, "scramble": "digital_shift"},
        "ranges": {k: {"lo": -math.pi, "hi": math.pi} for k in KEYS},
        "analysis": {"sensitivity": True, "bootstrap": 20},
    }
    (work / "s.json").write_text(json.dumps(sweep))
    subprocess.run([binary, "sweep", str(work / "s.json"), "--out", str(work / "o"), "--quiet",
                    "--jobs", "2"], check=True)
    lines = [json.loads(l) for l in open(work / "o" / "results.jsonl")]
    summary = json.load(open(work / "o" / "summary.json"))
    d = len(KEYS)
    rows = N * (d + 2)
    failures = 0
    for g, block in enumerate(summary["sensitivity_by_point"]):
        pts = lines[g * rows:(g + 1) * rows]
        x = [[p["point"][k] for k in KEYS] for p in pts]
        y = [p["metrics"]["y"] for p in pts]
        A = [x[k * (d + 2)] for k in range(N)]
        B = [x[k * (d + 2) + 1] for k in range(N)]
        E = [[x[k * (d + 2) + 2 + i] for k in range(N)] for i in range(d)]
        for i in range(d):
            for k in range(N):
                want = list(A[k])
                want[i] = B[k][i]
                if E[i][k] != want:
                    print(f"grid point {g}: row E_{i}[{k}] is not A with column {i} from B")
                    return 1
        X = A + B + [row for i in range(d) for row in E[i]]
        Y = [y[k * (d + 2)] for k in range(N)] + [y[k * (d + 2) + 1] for k in range(N)] + \
            [y[k * (d + 2) + 2 + i] for i in range(d) for k in range(N)]
        xs, ys = ot.Sample(X), ot.Sample([[v] for v in Y])
        first = ot.MauntzKucherenkoSensitivityAlgorithm(xs, ys, N).getFirstOrderIndices()
        total = ot.JansenSensitivityAlgorithm(xs, ys, N).getTotalOrderIndices()
        for i, key in enumerate(KEYS):
            ours = block["sensitivity"]["y"][key]
            for name, theirs in (("first", first[i]), ("total", total[i])):
                diff = abs(ours[name] - theirs)
                status = "ok" if diff <= 1e-9 * max(1.0, abs(theirs)) else "MISMATCH"
                failures += status != "ok"
                print(f"grid point {g} {key} {name}: ours {ours[name]:.12f} "
                      f"openturns {theirs:.12f} {status}")
    print(f"{failures} mismatches")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
