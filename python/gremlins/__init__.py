"""Python access to the Gremlins simulator's runs (docs/python.md).

    import gremlins
    r = gremlins.run("experiments/mission.json", {"robots": 5}, seed=1, run=range(3))
    r.runs            # one row per run: point keys, replication, seed, run, metrics, error
    r.series          # long form: index, run, time, series, value
    s = gremlins.sweep("experiments/sweep-ishigami.json", "out/ishigami-sobol")
    gremlins.sobol_indices(s)

The binary runs as a subprocess (one process per run); results are cached. Needs pandas
(Debian: python3-pandas) for everything but `gremlins.trace`, which is the standard
library's only and is imported without pandas.
"""

__all__ = ["run", "sweep", "load_sweep", "load_trace", "sobol_indices", "morris_indices",
           "Result", "GremlinsError", "TraceError", "read_trace"]

from ._binary import GremlinsError
from .trace import TraceError, read_trace

# The DataFrame functions load pandas when first used (PEP 562), so that scripts reading
# traces through gremlins.trace do not need it.
_LAZY = {"run": "runner", "sweep": "sweeps", "load_sweep": "sweeps", "sobol_indices": "sweeps",
         "morris_indices": "sweeps", "load_trace": "result", "Result": "result"}


def __getattr__(name):
    if name in _LAZY:
        import importlib
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'gremlins' has no attribute '{name}'")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
