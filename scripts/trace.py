"""Reader of gremlins traces (docs/trace.md), shared by the plotting scripts.

    from trace import read_trace, motivation_curves, active_intervals, lift_timeline
    header, events = read_trace("run.trace")
"""
import json

SUPPORTED_VERSIONS = {1, 2}


def read_trace(path):
    """Returns (header, events); raises ValueError on a file that is not a trace."""
    with open(path, encoding="utf-8") as f:
        first = f.readline()
        try:
            header = json.loads(first)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: line 1 is not JSON: {e}") from None
        if header.get("format") != "gremlins-trace":
            raise ValueError(f"{path}: not a gremlins trace (format {header.get('format')!r})")
        if header.get("version") not in SUPPORTED_VERSIONS:
            raise ValueError(f"{path}: trace version {header.get('version')} not supported")
        events = []
        for n, line in enumerate(f, start=2):
            if line.strip():
                try:
                    events.append(json.loads(line))
                except json.JSONDecodeError as e:
                    raise ValueError(f"{path}: line {n}: {e}") from None
    return header, events


def motivation_curves(events, t_end=None):
    """{(robot, set): (times, values, theta)}: piecewise-linear m(t) from the change points."""
    points = {}
    for e in events:
        if e["ev"] == "motivation":
            points.setdefault((e["robot"], e["set"]), []).append(e)
    if t_end is None:
        t_end = max((e["t"] for e in events), default=0.0)
    curves = {}
    for key, pts in points.items():
        ts, ms = [], []
        for i, p in enumerate(pts):
            ts.append(p["t"])
            ms.append(p["m"])
            t_next = pts[i + 1]["t"] if i + 1 < len(pts) else t_end
            if t_next > p["t"]:
                ts.append(t_next)
                ms.append(p["m"] + p["rate"] * (t_next - p["t"]))
        curves[key] = (ts, ms, pts[-1]["theta"])
    return curves


def active_intervals(events, t_end=None):
    """{robot: [(start, end, set)]}: each robot's active behaviour sets."""
    if t_end is None:
        t_end = max((e["t"] for e in events), default=0.0)
    open_, out = {}, {}
    for e in events:
        if e["ev"] == "activate":
            open_[e["robot"]] = (e["t"], e["set"])
        elif e["ev"] == "deactivate" and e["robot"] in open_:
            t0, s = open_.pop(e["robot"])
            out.setdefault(e["robot"], []).append((t0, e["t"], s))
    for r, (t0, s) in open_.items():
        out.setdefault(r, []).append((t0, t_end, s))
    return out


def lift_timeline(header, events, t_end=None):
    """{robot: [(start, end, state)]} for a climb trace (kind "climb"): each lift's state,
    "retracted", "extending", "extended" or "retracting", from the `climb` records (the
    lifts' motion after each gait state's commands) and the `lift` limit-switch records.
    Lifts start retracted at t = 0; a lift stopped between its limits (a jam) keeps its
    last motion until the end."""
    if t_end is None:
        t_end = max((e["t"] for e in events), default=0.0)
    robots = header["robots"]
    state = {r: ("retracted", 0.0) for r in range(1, robots + 1)}
    out = {r: [] for r in state}

    def change(r, t, s):
        s0, t0 = state[r]
        if s0 == s:
            return
        if t > t0:
            out[r].append((t0, t, s0))
        state[r] = (s, t)

    for e in events:
        if e["ev"] == "climb":
            for r, m in enumerate(e["lifts"], start=1):
                if m:
                    change(r, e["t"], "extending" if m > 0 else "retracting")
        elif e["ev"] == "lift":
            change(e["robot"], e["t"], "extended" if e["at"] > 0 else "retracted")
    for r, (s, t0) in state.items():
        if t_end > t0:
            out[r].append((t0, t_end, s))
    return out
