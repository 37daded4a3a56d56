"""Reader of gremlins traces (docs/trace.md), shared by the plotting scripts and the replay
tests. It reads versions 1 and 2 and refuses any other version with a message naming the
file and the version. Standard library only (no pandas): `gremlins.load_trace` gives the
same records as a DataFrame.

    from gremlins.trace import read_trace, motivation_curves, active_intervals, poses, pose_at
    header, events = read_trace("run.trace")

Reader rules (docs/trace.md): unknown fields and unknown events are ignored; events are
in simulated-time order; every event has `t` (s) and `ev`.
"""
import bisect
import json
import math

SUPPORTED_VERSIONS = (1, 2)


class TraceError(ValueError):
    """A file that is not a trace this reader understands (the message names the file)."""


def read_trace(path):
    """Returns (header, events); raises TraceError on a file that is not a supported trace."""
    try:
        f = open(path, encoding="utf-8")
    except OSError as e:
        raise TraceError(f"{path}: cannot open the trace: {e.strerror}") from None
    with f:
        first = f.readline()
        try:
            header = json.loads(first)
        except json.JSONDecodeError as e:
            raise TraceError(f"{path}: line 1: expected the trace header (a JSON object), {e}") from None
        if not isinstance(header, dict) or header.get("format") != "gremlins-trace":
            got = header.get("format") if isinstance(header, dict) else header
            raise TraceError(f"{path}: line 1: key 'format': expected \"gremlins-trace\", got {got!r}")
        version = header.get("version")
        if version not in SUPPORTED_VERSIONS:
            raise TraceError(
                f"{path}: line 1: key 'version': expected one of {list(SUPPORTED_VERSIONS)}, got {version!r}"
                " (this reader is older than the trace)")
        events = []
        for n, line in enumerate(f, start=2):
            if not line.strip():
                continue
            try:
                e = json.loads(line)
            except json.JSONDecodeError as err:
                raise TraceError(f"{path}: line {n}: expected a JSON object, {err}") from None
            if not isinstance(e, dict) or not isinstance(e.get("t"), (int, float)) or not isinstance(e.get("ev"), str):
                raise TraceError(f"{path}: line {n}: expected an event with a number 't' and a string 'ev'")
            events.append(e)
    return header, events


def end_time(events, default=0.0):
    return max((e["t"] for e in events), default=default)


def motivation_curves(events, t_end=None):
    """{(robot, set): (times, values, theta)}: piecewise-linear m(t) from the change points."""
    points = {}
    for e in events:
        if e["ev"] == "motivation":
            points.setdefault((e["robot"], e["set"]), []).append(e)
    if t_end is None:
        t_end = end_time(events)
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


def motivation_at(events, robot, set_id, t):
    """m(t) of (robot, set) from its last change point at or before t (0 before the first)."""
    last = None
    for e in events:
        if e["ev"] == "motivation" and e["robot"] == robot and e["set"] == set_id and e["t"] <= t:
            last = e
    return 0.0 if last is None else last["m"] + last["rate"] * (t - last["t"])


def active_intervals(events, t_end=None):
    """{robot: [(start, end, set)]}: each robot's active behaviour sets."""
    if t_end is None:
        t_end = end_time(events)
    open_, out = {}, {}
    for e in events:
        if e["ev"] == "activate":
            if e["robot"] in open_:
                t0, s = open_.pop(e["robot"])
                out.setdefault(e["robot"], []).append((t0, e["t"], s))
            open_[e["robot"]] = (e["t"], e["set"])
        elif e["ev"] == "deactivate" and e["robot"] in open_:
            t0, s = open_.pop(e["robot"])
            out.setdefault(e["robot"], []).append((t0, e["t"], s))
    for r, (t0, s) in open_.items():
        out.setdefault(r, []).append((t0, t_end, s))
    return out


def active_set_at(events, robot, t):
    """The robot's active set at t (0 = idle): the state after every event with time <= t."""
    s = 0
    for e in events:
        if e["t"] > t:
            break
        if e.get("robot") != robot:
            continue
        if e["ev"] == "activate":
            s = e["set"]
        elif e["ev"] == "deactivate" and e["set"] == s:
            s = 0
    return s


def last_value(events, ev, key, robot, t, default=None):
    """The field `key` of the last `ev` event of `robot` at or before t."""
    v = default
    for e in events:
        if e["t"] > t:
            break
        if e["ev"] == ev and e.get("robot") == robot:
            v = e.get(key, v)
    return v


def arc(x, y, theta, v, omega, dt):
    """Pose after dt on the segment (v, omega) from (x, y, theta): the arc formula."""
    if abs(omega) < 1e-12:
        return x + v * dt * math.cos(theta), y + v * dt * math.sin(theta), theta
    th = theta + omega * dt
    r = v / omega
    return x + r * (math.sin(th) - math.sin(theta)), y - r * (math.cos(th) - math.cos(theta)), th


def poses(events):
    """{robot: [pose events in time order]}."""
    out = {}
    for e in events:
        if e["ev"] == "pose":
            out.setdefault(e["robot"], []).append(e)
    return out


def pose_at(robot_poses, t):
    """(x, y, theta) at t from one robot's pose records: the arc from the last record at or
    before t (the first record's pose before it); None without records."""
    if not robot_poses:
        return None
    i = bisect.bisect_right([p["t"] for p in robot_poses], t) - 1
    if i < 0:
        p = robot_poses[0]
        return p["x"], p["y"], p["theta"]
    p = robot_poses[i]
    return arc(p["x"], p["y"], p["theta"], p.get("v", 0.0), p.get("omega", 0.0), t - p["t"])
