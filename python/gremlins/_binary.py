"""The `gremlins` binary as a subprocess: where it is, what it is, and calls to it.

Standard library only. Everything the package runs goes through `call`, so one place
decides how stderr is shown (forwarded while it runs when stderr is a terminal, quiet
otherwise) and what an error says.
"""
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

# The repository root: python/gremlins/_binary.py -> python/gremlins -> python -> root.
REPO_ROOT = Path(__file__).resolve().parents[2]


class GremlinsError(RuntimeError):
    """Bad input or a binary that cannot be used: the message names the file or command."""


def find_binary(binary=None):
    """The binary's absolute path: `binary`, else $GREMLINS_BIN, else
    build/apps/gremlins under the repository root. Raises GremlinsError if it is not an
    executable file."""
    chosen = binary or os.environ.get("GREMLINS_BIN") or REPO_ROOT / "build" / "apps" / "gremlins"
    path = Path(chosen).expanduser().resolve()
    if not (path.is_file() and os.access(path, os.X_OK)):
        origin = "binary=" if binary else "$GREMLINS_BIN" if os.environ.get("GREMLINS_BIN") else "default"
        raise GremlinsError(f"{path}: no gremlins binary there ({origin}); build it "
                            "(cmake --build build) or pass binary= / set GREMLINS_BIN")
    return str(path)


_memo = {}


def _stamp(path):
    st = os.stat(path)
    return (path, st.st_mtime_ns, st.st_size)


def version_line(binary):
    """The first line of `gremlins --version`, e.g. "gremlins 0.1.0 (a0e2352)"."""
    key = ("version",) + _stamp(binary)
    if key not in _memo:
        rc, out, err = call([binary, "--version"])
        if rc != 0 or not out.strip():
            raise GremlinsError(f"{binary} --version failed (status {rc}): {err.strip()}")
        _memo[key] = out.splitlines()[0].strip()
    return _memo[key]


def binary_sha256(binary):
    """sha256 of the binary's bytes (hex): tells two builds with one version line apart."""
    key = ("sha256",) + _stamp(binary)
    if key not in _memo:
        h = hashlib.sha256()
        with open(binary, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _memo[key] = h.hexdigest()
    return _memo[key]


def describe(binary, kind):
    """`gremlins describe KIND --json` as a dict, or None if this binary has no --json."""
    key = ("describe", kind) + _stamp(binary)
    if key not in _memo:
        rc, out, _ = call([binary, "describe", kind, "--json"])
        try:
            doc = json.loads(out) if rc == 0 else None
        except json.JSONDecodeError:
            doc = None
        _memo[key] = doc if isinstance(doc, dict) else None
    return _memo[key]


def set_args(overrides):
    """--set arguments from {dotted key: value}; every value is passed as JSON, so "mac" is
    the string and 3 the number."""
    args = []
    for k, v in (overrides or {}).items():
        if not isinstance(k, str) or not k:
            raise GremlinsError(f"overrides: expected dotted keys (non-empty strings), got {k!r}")
        args += ["--set", f"{k}={json.dumps(v)}"]
    return args


def call(argv, forward_stderr=False):
    """Runs argv; returns (status, stdout, stderr). With forward_stderr (for sweeps, whose
    stdout is empty): stdout goes to ours, and stderr is also copied line by line to ours
    while the command runs when ours is a terminal (the sweep's progress lines)."""
    show = forward_stderr and sys.stderr.isatty()
    try:
        p = subprocess.Popen(argv, stdout=None if forward_stderr else subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, encoding="utf-8", errors="replace")
    except OSError as e:
        raise GremlinsError(f"{argv[0]}: cannot run: {e.strerror}") from None
    if not show:
        out, err = p.communicate()
        return p.returncode, out or "", err
    lines = []
    for line in p.stderr:
        lines.append(line)
        sys.stderr.write(line)
        sys.stderr.flush()
    p.wait()
    return p.returncode, "", "".join(lines)
