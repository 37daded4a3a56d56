"""Result documents and sweep lines as pandas DataFrames; traces as a DataFrame."""
import math

import pandas as pd

from . import trace as _trace
from ._binary import GremlinsError

# Columns of Result.runs that are not point keys or metrics, in their order.
_META = ("index", "point_index", "arm", "replication", "seed", "run")
_TAIL = ("error", "stopped")


class Result:
    """What `run`, `sweep` and `load_sweep` return.

    runs       DataFrame, one row per run: `index` (0, 1, ... in row order; a sweep's run
               index), [`point_index`, `arm` for sweeps], one column per point key (the
               dotted keys as given: `run`'s overrides, a sweep's "point"), `replication`,
               `seed`, `run` (the run index the binary ran), one column per scalar metric
               (nested objects flattened with dots; lists left out: they are in
               `documents`), `error` (None, or the failed run's message) and, when a sweep
               bound stopped a run, `stopped`. A metric named like one of the other
               columns is `metrics.NAME`, a point key named like one of index ... run,
               error, stopped (e.g. a grid over `seed`) `point.NAME`. Categorical metrics (ids, outcomes, names) keep
               their raw values in object columns. `.attrs["units"]`: {column: unit} where
               known (point keys, from `gremlins describe KIND --json` when the binary has
               it).
    series     DataFrame in long form, columns `index`, `run`, `time` (simulated s),
               `series`, `value` (NaN for null), from the documents' "series" objects;
               `index` joins it to `runs`. `.attrs["units"]`: {series name: unit}.
    build      dict: the documents' "build" record (version, git_describe, build_type), and
               `binary`, `version_line` when a binary was run or consulted.
    documents  the result documents in row order: a sweep's results.jsonl lines; for `run`
               each document with "index", "point" and "replication" added as in those
               lines (a failed run: experiment, kind, seed, run and error).
    summary    a sweep's summary.json as a dict (None for `run`, or before a sweep finished).
    manifest   a sweep's sweep.json as a dict (None for `run`).
    directory  a sweep's output folder (None for `run`).
    warnings   messages about what ran (the binary's warnings on overridden values, mixed
               builds in one sweep folder, a torn last line).
    """

    def __init__(self, documents, runs, series, build, summary=None, manifest=None,
                 directory=None, warnings=None):
        self.documents = documents
        self.runs = runs
        self.series = series
        self.build = build
        self.summary = summary
        self.manifest = manifest
        self.directory = directory
        self.warnings = list(warnings or [])

    def __repr__(self):
        where = f", directory={self.directory!r}" if self.directory else ""
        failed = int(self.runs["error"].notna().sum()) if len(self.runs) else 0
        return f"<gremlins.Result: {len(self.runs)} runs ({failed} failed){where}>"


def flatten(obj, prefix=""):
    """{dotted path: value} of the scalar leaves (numbers, booleans, strings, null) of nested
    objects; lists are left out."""
    out = {}
    for k, v in obj.items():
        path = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            out.update(flatten(v, path))
        elif not isinstance(v, list):
            out[path] = v
    return out


def _column(values, raw=False):
    """A column: pandas' inferred dtype, or object (raw values) for categorical metrics and
    for lists or objects."""
    if raw or any(isinstance(v, (list, dict)) for v in values):
        return pd.Series(values, dtype=object)
    return pd.Series(values)


def build_result(records, categorical=(), point_units=None, **extra):
    """A Result from records: result documents or sweep lines, each with "index", "point"
    ({key: value}), "replication", "seed", "run", "metrics" or, for a failed run, "error"
    (see Result). `categorical`: metric paths kept as raw values."""
    categorical = set(categorical)
    flat = [flatten(r.get("metrics") or {}) for r in records]
    point = [r.get("point") or {} for r in records]
    points = list(dict.fromkeys(k for p in point for k in p))
    metrics = list(dict.fromkeys(k for f in flat for k in f))
    meta = [c for c in _META if any(c in r for r in records)]
    get = lambda key: [r.get(key) for r in records]  # noqa: E731
    cols = {c: _column(get(c)) for c in meta if c in ("index", "point_index", "arm")}
    reserved = set(_META) | set(_TAIL)
    cols.update({f"point.{k}" if k in reserved else k: _column([p.get(k) for p in point]) for k in points})
    cols.update({c: _column(get(c)) for c in meta if c not in cols})
    taken = set(cols) | reserved
    for m in metrics:
        cols[f"metrics.{m}" if m in taken else m] = _column([f.get(m) for f in flat], m in categorical)
    cols["error"] = _column(get("error"), raw=True)
    if any(r.get("stopped") is not None for r in records):
        cols["stopped"] = _column(get("stopped"), raw=True)
    runs = pd.DataFrame(cols)
    runs.attrs["units"] = {k: u for k, u in (point_units or {}).items() if k in points and u}
    return Result(list(records), runs, series_frame(records), **extra)


def series_frame(records):
    """The long DataFrame (index, run, time, series, value) of the records' "series"."""
    cols = {"index": [], "run": [], "time": [], "series": [], "value": []}
    units = {}
    for r in records:
        for name, s in (r.get("series") or {}).items():
            ts, vs = s.get("t_s", []), s.get("values", [])
            if len(ts) != len(vs):
                raise GremlinsError(f"run {r.get('index')}: series '{name}': t_s has {len(ts)} "
                                    f"entries, values {len(vs)} (expected equal lengths)")
            units.setdefault(name, s.get("unit"))
            n = len(ts)
            cols["index"] += [r.get("index")] * n
            cols["run"] += [r.get("run")] * n
            cols["time"] += ts
            cols["series"] += [name] * n
            cols["value"] += [math.nan if v is None else v for v in vs]
    frame = pd.DataFrame({
        "index": pd.Series(cols["index"], dtype="int64"),
        "run": pd.Series(cols["run"], dtype="int64"),
        "time": pd.Series(cols["time"], dtype="float64"),
        "series": pd.Series(cols["series"], dtype=object),
        "value": pd.Series(cols["value"], dtype="float64"),
    })
    frame.attrs["units"] = units
    return frame


def load_trace(path, events=None):
    """A trace (docs/trace.md, versions 1 and 2) as a DataFrame: one row per record, columns
    `t`, `ev`, then every other field in first-seen order (missing fields NaN/None; lists and
    objects kept as Python objects). `events`: an event name or a collection of names to
    keep only those records. The header dict is in `.attrs["header"]`. Raises
    gremlins.trace.TraceError on a file that is not a supported trace."""
    header, records = _trace.read_trace(path)
    if events is not None:
        wanted = {events} if isinstance(events, str) else set(events)
        records = [e for e in records if e["ev"] in wanted]
    fields = {"t": None, "ev": None}
    for e in records:
        fields.update(dict.fromkeys(e))
    frame = pd.DataFrame.from_records(records, columns=list(fields))
    frame.attrs["header"] = header
    return frame
