"""`gremlins.run`: experiments run by the binary, one process per run, results cached."""
import hashlib
import json
import numbers
import os
import sys
import tempfile
from pathlib import Path

from . import _binary
from ._binary import GremlinsError
from .result import build_result

CACHE_FORMAT = "gremlins-cache-1"


def default_cache_dir():
    """$GREMLINS_CACHE, else $XDG_CACHE_HOME/gremlins, else ~/.cache/gremlins."""
    if os.environ.get("GREMLINS_CACHE"):
        return Path(os.environ["GREMLINS_CACHE"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "gremlins"


def canonical(obj):
    """The canonical JSON text of the cache key (contract: sorted keys, no spaces)."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))


def cache_key(resolved, version_line):
    """sha256 (hex) of the canonical `gremlins resolve` object followed by the binary's
    `--version` line."""
    return hashlib.sha256((canonical(resolved) + version_line).encode("utf-8")).hexdigest()


class _Cache:
    """cache_dir/KEY[:2]/KEY.json: {"format", "version_line", "binary_sha256", "resolved",
    "document"}. An entry counts only if its resolved object, version line and binary
    hash are this run's (so a rebuild with the same version line runs again); unreadable
    entries count as missing and are overwritten."""

    def __init__(self, directory, version_line, sha256):
        self.dir = Path(directory).expanduser()
        self.version_line, self.sha256 = version_line, sha256

    def _path(self, key):
        return self.dir / key[:2] / f"{key}.json"

    def get(self, key, resolved):
        try:
            with open(self._path(key), encoding="utf-8") as f:
                entry = json.load(f)
        except (OSError, ValueError):
            return None
        ok = (isinstance(entry, dict) and entry.get("format") == CACHE_FORMAT
              and entry.get("version_line") == self.version_line
              and entry.get("binary_sha256") == self.sha256 and entry.get("resolved") == resolved)
        return entry.get("document") if ok else None

    def put(self, key, resolved, document):
        path = self._path(key)
        path.parent.mkdir(parents=True, exist_ok=True)
        entry = {"format": CACHE_FORMAT, "version_line": self.version_line,
                 "binary_sha256": self.sha256, "resolved": resolved, "document": document}
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".json")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                json.dump(entry, f)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise


def _resolve(binary, path, sets, seed, run_index):
    rc, out, err = _binary.call([binary, "resolve", path, *sets, "--seed", str(seed),
                                 "--run", str(run_index)])
    if rc != 0:
        raise GremlinsError(err.strip() or f"gremlins resolve {path} failed with status {rc}")
    warnings = [w.strip() for w in err.splitlines() if w.strip()]
    return json.loads(out), warnings


def _execute(binary, path, sets, seed, run_index, trace):
    """(document, None) or (None, error text) for a run that failed (status 1)."""
    argv = [binary, "run", path, *sets, "--seed", str(seed), "--run", str(run_index)]
    if trace is not None:
        argv += ["--trace", os.fspath(trace)]
    rc, out, err = _binary.call(argv)
    if rc == 0:
        return json.loads(out), None
    if rc == 2:
        raise GremlinsError(err.strip() or f"gremlins run {path}: bad input (status 2)")
    return None, err.strip() or f"gremlins run exited with status {rc}"


def _point_units(binary, kind, keys):
    info = _binary.describe(binary, kind) if keys else None
    units = {p.get("key"): p.get("unit") for p in (info or {}).get("params", []) if isinstance(p, dict)}
    return {k: units[k] for k in keys if units.get(k)}


def _categorical(binary, kind):
    info = _binary.describe(binary, kind) or {}
    return [m["name"] for m in info.get("metrics", []) if isinstance(m, dict) and m.get("categorical")]


def run(experiment, overrides=None, *, seed=1, run=0, trace=None, binary=None, cache_dir=None):
    """Runs an experiment with the binary, one process per run, and returns a Result.

    experiment  an experiment file (path), or a dict holding one (written to a temporary
                file named inline.json, so its name is "inline" unless it has "experiment").
    overrides   {dotted key: value}: each becomes `--set key=JSON(value)`; the keys are the
                point columns of `runs`.
    seed        passed as --seed (default 1, whatever the file says: seeds are explicit).
    run         a run index, or a sequence of them (one row each; `replication` is the
                position in the sequence).
    trace       a path: the run writes its trace there (one run only; such a run always
                runs, and its result is then cached).
    binary      the gremlins binary (default $GREMLINS_BIN, then build/apps/gremlins
                under the repository root).
    cache_dir   the result cache (default $GREMLINS_CACHE, $XDG_CACHE_HOME/gremlins or
                ~/.cache/gremlins).

    Each run is first resolved (`gremlins resolve`, milliseconds); its cache key is sha256
    of the canonical resolved object plus the `--version` line, and an entry is used only
    if it was written by a binary with the same bytes. Only runs without a usable entry
    run; successful runs are stored, failed runs (status 1) are not stored and appear as
    rows with their error text. Bad input (status 2) raises GremlinsError.
    """
    exe = _binary.find_binary(binary)
    version = _binary.version_line(exe)
    indices = [int(run)] if isinstance(run, numbers.Integral) else [int(r) for r in run]
    if trace is not None and len(indices) != 1:
        raise GremlinsError(f"trace= writes one run's trace; got {len(indices)} runs")
    cache = _Cache(cache_dir or default_cache_dir(), version, _binary.binary_sha256(exe))
    sets = _binary.set_args(overrides)
    point = dict(overrides or {})
    records, warnings, kind = [], [], None
    with tempfile.TemporaryDirectory(prefix="gremlins-") as tmp:
        if isinstance(experiment, dict):
            path = os.path.join(tmp, "inline.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(experiment, f)
        else:
            path = os.fspath(experiment)
        progress = sys.stderr.isatty() and len(indices) > 1
        for i, r in enumerate(indices):
            resolved, warn = _resolve(exe, path, sets, seed, r)
            warnings += [w for w in warn if w not in warnings]
            kind = resolved.get("kind")
            key = cache_key(resolved, version)
            doc = cache.get(key, resolved) if trace is None else None
            error = None
            if doc is None:
                doc, error = _execute(exe, path, sets, seed, r, trace)
                if doc is not None:
                    cache.put(key, resolved, doc)
            if progress:
                print(f"\rgremlins.run: {i + 1}/{len(indices)} runs", end="", file=sys.stderr)
            record = dict(doc) if doc is not None else {
                "experiment": resolved.get("experiment"), "kind": kind, "seed": seed, "run": r,
                "error": error}
            record.update(index=i, point=point, replication=i)
            records.append(record)
        if progress:
            print(file=sys.stderr)
    builds = [d["build"] for d in records if isinstance(d.get("build"), dict)]
    build = dict(builds[0]) if builds else {}
    build.update(binary=exe, version_line=version)
    return build_result(records, categorical=_categorical(exe, kind) if kind else (),
                        point_units=_point_units(exe, kind, list(point)) if kind else None,
                        build=build, warnings=warnings)
