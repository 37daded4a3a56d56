"""Sweeps: `gremlins sweep` run or resumed, its output folder read back, and the
sensitivity blocks of its summary.json as DataFrames."""
import json
import math
import os
import shutil
import sys
from pathlib import Path

import pandas as pd

from . import _binary
from ._binary import GremlinsError
from .result import Result, build_result


def _sweep_argv(binary, sweep_file, out, overrides=None, jobs=None, resume=True, mpi_ranks=None,
                quiet=True):
    """The command `sweep` runs (a list of arguments)."""
    argv = [binary, "sweep", os.fspath(sweep_file), "--out", os.fspath(out)] + (["--quiet"] if quiet else [])
    if resume:
        argv.append("--resume")
    if jobs is not None:
        argv += ["--jobs", str(int(jobs))]
    argv += _binary.set_args(overrides)
    if mpi_ranks is not None:
        if int(mpi_ranks) < 1:
            raise GremlinsError(f"mpi_ranks: expected at least 1, got {mpi_ranks!r}")
        mpirun = shutil.which("mpirun")
        if not mpirun:
            raise GremlinsError("mpi_ranks: mpirun is not on PATH (Debian: openmpi-bin)")
        argv = [mpirun, "-n", str(int(mpi_ranks))] + argv
    return argv


def sweep(sweep_file, out, *, overrides=None, jobs=None, resume=True, mpi_ranks=None, binary=None):
    """Runs `gremlins sweep SWEEP_FILE --out OUT` (or finishes it) and returns load_sweep(out).

    overrides  {dotted key: value}, passed as `--set key=JSON(value)` (they change the base
               experiment of every point).
    jobs       --jobs N (default: the binary's, all cores).
    resume     True (default): --resume, so the runs already in OUT are kept and only the
               missing ones run (a fresh folder runs everything); False: a folder that
               already holds results is an error.
    mpi_ranks  K: runs `mpirun -n K gremlins sweep ...` (docs/sweeps.md, README "Across
               machines with MPI": rank 0 dispatches, K - 1 ranks run). As root, OpenMPI
               needs OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 in the
               environment; this function passes the environment unchanged.
    binary     as for `run`.

    The sweep's progress lines are shown on stderr when stderr is a terminal. A sweep with
    failed runs (status 1) returns them as rows with their error; bad input (status 2)
    raises GremlinsError with the binary's message.
    """
    exe = _binary.find_binary(binary)
    # Progress: without --quiet the binary (its stderr a pipe) prints a line every few
    # seconds, which call() forwards; wanted only when our stderr is a terminal.
    argv = _sweep_argv(exe, sweep_file, out, overrides, jobs, resume, mpi_ranks,
                       quiet=not sys.stderr.isatty())
    rc, _, err = _binary.call(argv, forward_stderr=True)
    if rc not in (0, 1) or not (Path(out) / "results.jsonl").exists():
        raise GremlinsError(err.strip() or f"{' '.join(argv)}: exited with status {rc}")
    result = load_sweep(out)
    result.build.update(binary=exe, version_line=_binary.version_line(exe))
    return result


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except ValueError as e:
        raise GremlinsError(f"{path}: not JSON: {e}") from None


def _categorical_metrics(summary):
    """Metrics the summary gives counts for (contract: categorical metrics)."""
    names = {}
    for p in (summary or {}).get("points", []):
        for m, stats in (p.get("metrics") or {}).items():
            if isinstance(stats, dict) and "counts" in stats:
                names[m] = True
    return list(names)


def load_sweep(directory):
    """Reads a sweep folder (`gremlins sweep --out DIR`) into a Result: results.jsonl (one
    row per line, failed lines as rows with "error"; series in long form), sweep.json as
    `manifest` and summary.json as `summary` (None while the sweep is unfinished).
    Categorical metrics are those the summary gives counts for. A torn last line (a
    crashed sweep; `--resume` cuts it off) is skipped with a warning. Raises GremlinsError
    if results.jsonl is missing or another line is not JSON."""
    d = Path(directory)
    results = d / "results.jsonl"
    try:
        text = results.read_text(encoding="utf-8")
    except OSError as e:
        raise GremlinsError(f"{results}: cannot read the sweep's results: {e.strerror}") from None
    lines, warnings = text.split("\n"), []
    records = []
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except ValueError as e:
            if n == len(lines) and not text.endswith("\n"):
                warnings.append(f"{results}: line {n}: torn last line skipped")
                continue
            raise GremlinsError(f"{results}: line {n}: not JSON: {e}") from None
    summary = _read_json(d / "summary.json")
    builds = []
    for r in records:
        if isinstance(r.get("build"), dict) and r["build"] not in builds:
            builds.append(r["build"])
    if len(builds) > 1:
        warnings.append(f"{results}: runs of {len(builds)} different builds: {builds}")
    return build_result(records, categorical=_categorical_metrics(summary),
                        build=dict(builds[0]) if builds else {}, summary=summary,
                        manifest=_read_json(d / "sweep.json"), directory=str(d),
                        warnings=warnings)


def _summary_of(result_or_dir):
    if isinstance(result_or_dir, Result):
        if result_or_dir.summary is None:
            raise GremlinsError("this result has no summary.json (not a finished sweep)")
        return result_or_dir.summary, result_or_dir.directory or "result"
    p = Path(result_or_dir)
    path = p / "summary.json" if p.is_dir() else p
    summary = _read_json(path)
    if summary is None:
        raise GremlinsError(f"{path}: no summary.json (is the sweep finished?)")
    return summary, str(path)


def _blocks(summary, name):
    """[(grid point index or None, point dict or None, {metric: {key: entry}})] of the block
    `name` ("sensitivity", "screening"): the by-point list when the sweep has a grid."""
    by_point = summary.get(f"{name}_by_point")
    if by_point:
        return [(b.get("grid_point"), b.get("point") or {}, b.get(name) or {}) for b in by_point]
    return [(None, None, summary[name])] if isinstance(summary.get(name), dict) else []


def _num(v):
    return math.nan if v is None else v


def _index_frame(summary, where, name, fields, marker):
    """Rows (metric, key, fields..., FIELD_lo, FIELD_hi for each FIELD_ci95) of a block."""
    rows, nulls, points = [], {}, {}
    for gp, point, block in _blocks(summary, name):
        for metric, per_key in block.items():
            if not isinstance(per_key, dict):
                continue
            if "nulls" in per_key:
                nulls[metric if gp is None else (gp, metric)] = per_key["nulls"]
                continue
            for key, e in per_key.items():
                if not isinstance(e, dict) or marker not in e:
                    continue
                row = {} if gp is None else {"grid_point": gp, **point}
                points.update(dict.fromkeys(point or {}))
                row.update(metric=metric, key=key)
                for f in fields:
                    row[f] = _num(e.get(f))
                for f, v in e.items():
                    if f.endswith("_ci95") and isinstance(v, list) and len(v) == 2:
                        row[f[:-5] + "_lo"], row[f[:-5] + "_hi"] = _num(v[0]), _num(v[1])
                    elif f not in fields and not isinstance(v, (list, dict)):
                        row[f] = _num(v)
                rows.append(row)
    if not rows and not nulls:
        raise GremlinsError(f"{where}: no \"{name}\" block in the summary")
    frame = pd.DataFrame(rows)
    frame.attrs["nulls"] = nulls
    return frame


def sobol_indices(result_or_dir):
    """The Sobol' indices of a sensitivity sweep as a DataFrame: columns metric, key, first,
    first_lo, first_hi, total, total_lo, total_hi (the bootstrap 95 % intervals; NaN where
    the summary has null), with `grid_point` and the point's keys first when the sweep has
    a grid (summary.json "sensitivity_by_point"; else "sensitivity", docs/sweeps.md).
    Metrics with missing values have no indices: {metric: null count} (with a grid,
    {(grid_point, metric): count}) in `.attrs["nulls"]`.

    result_or_dir: a Result of `sweep`/`load_sweep`, a sweep folder or a summary.json path.
    """
    summary, where = _summary_of(result_or_dir)
    frame = _index_frame(summary, where, "sensitivity", ("first", "total"), "first")
    last = [c for c in ("first", "first_lo", "first_hi", "total", "total_lo", "total_hi") if c in frame]
    return frame[[c for c in frame.columns if c not in last] + last]


def morris_indices(result_or_dir):
    """The Morris elementary-effect measures of a sweep with design.method "morris" as a
    DataFrame: columns metric, key, mu, mu_star, sigma, then FIELD_lo, FIELD_hi for every
    interval FIELD_ci95 = [lo, hi] (e.g. mu_star_lo, mu_star_hi) and any other scalar
    field of an entry, with `grid_point` and the point's keys first when the sweep has a
    grid.

    The layout read (docs/sweeps.md, "Morris screening") is summary.json
    ["screening"] = {metric: {key: {"mu", "mu_star", "sigma", "mu_ci95": [lo, hi],
    "mu_star_ci95": [lo, hi], "sigma_ci95": [lo, hi]}}}, or with a grid
    ["screening_by_point"] = [{"grid_point", "point", "screening": {...}}]. Metrics given as
    {"nulls": count} are in `.attrs["nulls"]`, as for sobol_indices.

    result_or_dir: a Result of `sweep`/`load_sweep`, a sweep folder or a summary.json path.
    """
    summary, where = _summary_of(result_or_dir)
    if not (summary.get("screening") or summary.get("screening_by_point")):
        extra = " (it holds Sobol' indices: see sobol_indices)" if "sensitivity" in summary else ""
        raise GremlinsError(f"{where}: no \"screening\" block in the summary{extra}")
    return _index_frame(summary, where, "screening", ("mu", "mu_star", "sigma"), "mu_star")
