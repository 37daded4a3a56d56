#!/usr/bin/python3
"""Writes a synthetic mission trace in the format of docs/trace.md (version 2) for the
replay's tests, before and besides the mission experiment's own traces.

    /usr/bin/python3 tests/replay/make_trace.py OUT [--robots N] [--duration S] [--seed K]
        [--pose-rate HZ] [--segment-s MIN,MAX]

What it is: a deterministic (seeded) script of a mission, not a model. Robots power up,
one becomes the MAC and docking leader, the others wander on arcs and turns inside the
arena (pose records at every change of motion and at 2 Hz while moving, exactly on the
arc), their LEDs, IR receivers and bumpers change, they dock behind the leader in a
line, the chain climbs the stairs (climb records with lift masks), decouples and ends.
Every record type of the version-2 table appears at least once. The record mix is the
mission experiment's: every powered robot's battery at the pose rate until the climb,
climb_sample records (every robot's five values) at the pose rate during the climb, a
mac_frame per frame period (docs/trace.md, version 2).
"""
import argparse
import json
import math
import random

SETS = ["find leader", "wander", "placement", "find partner", "perform dock", "climb",
        "decouple", "report"]
FSM = ["power_up", "election", "placement", "docking", "climbing", "decoupling", "done", "failed"]


def r6(v):
    return round(v, 6)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--robots", type=int, default=3)
    ap.add_argument("--duration", type=float, default=300.0, help="simulated seconds")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--pose-rate", type=float, default=2.0)
    ap.add_argument("--segment-s", default="1.5,4.0", help="range of a motion segment's duration (s): MIN,MAX")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    n, T = a.robots, a.duration
    seg_lo, seg_hi = (float(v) for v in a.segment_s.split(","))
    side = max(2.0, 0.6 * math.sqrt(n))
    W, Y0 = 0.6, side / 2 - 0.3
    L, B = 0.17, 0.12
    ev = []

    def add(t, name, **kw):
        d = {"t": r6(t), "ev": name}
        d.update(kw)
        ev.append(d)

    t_elect, t_place, t_dock, t_climb, t_decouple = 0.05 * T, 0.10 * T, 0.60 * T, 0.75 * T, 0.95 * T
    leader = n - 1
    # power up and election
    p_on = []
    for r in range(n):
        tp = rng.uniform(0, 0.02 * T)
        p_on.append(tp)
        add(tp, "power", robot=r, on=True)
        add(tp, "fsm", robot=r, state="power_up")
        add(tp + 0.01, "fsm", robot=r, state="election")
        add(tp + 0.01, "activate", robot=r, set=1, cause="impatience")
        add(tp + 0.01, "motivation", robot=r, set=1, m=0, rate=12.8, theta=128, reason="fast")
    add(t_elect, "role", robot=leader, role="mac_leader", on=True)
    add(t_elect, "role", robot=leader, role="docking_leader", on=True)
    period = 0.25 + 0.17 * n
    t = t_elect
    while t < T:
        add(t, "mac_frame", leader=leader, slots=list(range(n)), period_s=r6(period))
        t += period
    # battery of every powered robot at the pose rate until the climb (as the mission)
    t_climb0 = t_climb
    for r in range(n):
        k = math.floor(p_on[r] * a.pose_rate) + 1
        while k / a.pose_rate < t_climb0:
            tb = k / a.pose_rate
            # as the mission's drive plant: 0.12 A of electronics (0.033 mAh/s), the bus
            # voltage held per motion segment (here: 1 mV steps every 50 s)
            add(tb, "battery", robot=r, charge_ah=r6(0.226 + 3.4e-5 * tb + 1e-4 * r),
                v=r6(round(7.37 - 2e-5 * tb - 0.001 * (r % 7), 3)))
            k += 1
    # placement: wander on arcs and turns
    for r in range(n):
        x, y, th = rng.uniform(0.2, side - 0.4), rng.uniform(0.2, side - 0.2), rng.uniform(-math.pi, math.pi)
        t = t_place + rng.uniform(0, 1)
        add(t, "deactivate", robot=r, set=1, cause="completed")
        add(t, "motivation", robot=r, set=1, m=0, rate=0, theta=128, reason="reset")
        add(t, "fsm", robot=r, state="placement")
        add(t, "activate", robot=r, set=2, cause="ordered")
        add(t, "leds", robot=r, quadrants=1 << (r % 4), fine=False)
        add(t, "motivation", robot=r, set=3, m=0, rate=6.4, theta=128, reason="slow")
        theta = 128
        m3, t3 = 0.0, t
        while t < t_dock - 6:
            straight = rng.random() < 0.6
            v, om = (0.08, 0.0) if straight else (0.0, rng.choice([-1, 1]) * 0.9)
            if straight and not (0.25 < x < side - 0.25 and 0.25 < y < side - 0.25):
                v, om = 0.06, 0.9 * (1 if ((side / 2 - x) * math.sin(th) - (side / 2 - y) * math.cos(th)) < 0 else -1)
            dur = rng.uniform(seg_lo, seg_hi)
            add(t, "pose", robot=r, x=r6(x), y=r6(y), theta=r6(th), v=v, omega=om)
            k = 1
            while k / a.pose_rate < dur:
                px, py, pth = arc(x, y, th, v, om, k / a.pose_rate)
                add(t + k / a.pose_rate, "pose", robot=r, x=r6(px), y=r6(py), theta=r6(pth), v=v, omega=om)
                k += 1
            x, y, th = arc(x, y, th, v, om, dur)
            x, y = min(max(x, 0.1), side - 0.1), min(max(y, 0.1), side - 0.1)
            t += dur
            if rng.random() < 0.3:
                add(t, "ir", robot=r, receivers=rng.randrange(16))
            if rng.random() < 0.1:
                add(t, "bumper", robot=r, front_left=True, front_right=False, stair=False)
                add(t + 0.2, "bumper", robot=r, front_left=False, front_right=False, stair=False)
            if rng.random() < 0.2:
                add(t, "leds", robot=r, quadrants=rng.randrange(16), fine=rng.random() < 0.5)
            if rng.random() < 0.25:
                add(t, "battery", robot=r, charge_ah=r6(0.002 * t), v=r6(7.2 - 0.0004 * t))
            m3 = min(theta, m3 + 6.4 * (t - t3) * 0.05)
            t3 = t
        add(t, "pose", robot=r, x=r6(x), y=r6(y), theta=r6(th), v=0.0, omega=0.0)
        add(t_dock - 5 + 0.1 * r, "motivation", robot=r, set=3, m=r6(m3), rate=0, theta=128, reason="suppressed")
    # docking: a line behind the leader, facing the stairs (+x)
    yc = Y0 + W / 2
    for r in range(n):
        k = leader - r
        add(t_dock + 0.01 * r, "deactivate", robot=r, set=2, cause="completed")
        add(t_dock + 0.01 * r, "fsm", robot=r, state="docking")
        add(t_dock + 0.01 * r, "activate", robot=r, set=5, cause="ordered")
        add(t_dock + 0.01 * r, "pose", robot=r, x=r6(side - 0.3 - k * (L + 0.01)), y=r6(yc), theta=0.0, v=0.0, omega=0.0)
    td = t_dock + 1
    for r in range(leader - 1, -1, -1):
        front = r + 1
        add(td, "request", **{"from": front, "to": r, "what": "will_dock", "arg": 0})
        if r % 2 == 0:
            add(td + 2, "dock_attempt", follower=r, leader=front, ok=False, offset_m=0.012, heading_deg=4.0)
            td += 30
        add(td + 3, "dock_attempt", follower=r, leader=front, ok=True, offset_m=0.002, heading_deg=0.5)
        add(td + 3, "couple", follower=r, leader=front)
        add(td + 3, "leds", robot=r, quadrants=0, fine=True)
        td += 5
    # climbing
    x_m = 0.0
    state, tc = 0, max(t_climb, td + 1)
    for r in range(n):
        add(tc, "deactivate", robot=r, set=5, cause="completed")
        add(tc, "fsm", robot=r, state="climbing")
        add(tc, "activate", robot=r, set=6, cause="ordered")
    while tc < t_decouple:
        lifts = [(1 if (state + i) % 3 == 0 else (-1 if (state + i) % 3 == 1 else 0)) for i in range(n)]
        add(tc, "climb", state=state, lifts=lifts, x_m=r6(x_m), chain=list(range(leader, -1, -1)))
        add(tc, "battery", robot=state % n, charge_ah=r6(0.002 * tc), v=r6(7.1 - 0.0005 * tc))
        dt = rng.uniform(2, 6)
        k = 0
        while k / a.pose_rate < dt:  # climb samples at the pose rate, as the mission writes them
            ts, f = tc + k / a.pose_rate, k / a.pose_rate / dt
            ext = [r6(0.06 * f if l > 0 else 0.06 * (1 - f) if l < 0 else 0.0) for l in lifts]
            add(ts, "climb_sample", x_m=r6(x_m + 0.03 * f),
                base_z_m=[r6(min(3, (state + i) // 3) * 0.05 + e) for i, e in enumerate(ext)],
                lift_extension_m=ext, lift_current_a=[r6(0.4 * abs(l)) for l in lifts],
                drive_current_a=[r6(0.15 + 0.01 * (i % 5)) for i in range(n)],
                bus_v=[r6(7.1 - 0.0005 * ts - 0.001 * (i % 7)) for i in range(n)])
            k += 1
        state += 1
        x_m += 0.03
        tc += dt
    add(tc, "climb_end", outcome="success", mechanism="none")
    for r in range(n):
        add(tc + 0.1 * r, "decouple", robot=r)
        add(tc + 0.1 * r, "deactivate", robot=r, set=6, cause="completed")
        add(tc + 0.1 * r, "fsm", robot=r, state="decoupling")
        add(tc + 0.5 + 0.1 * r, "fsm", robot=r, state="done")
    if n > 1:
        add(tc + 1, "power", robot=0, on=False)
    t_end = max(T, tc + 2)
    ev.sort(key=lambda e: e["t"])  # stable: same-time records keep their order
    ev = [e for e in ev if e["t"] <= t_end]
    add(t_end, "end", reason="done")
    header = {
        "format": "gremlins-trace", "version": 2, "kind": "mission", "robots": n, "medium": "mac",
        "sets": [{"id": i + 1, "name": s, "class": 0 if i in (4, 5) else -1, "task": i + 1} for i, s in enumerate(SETS)],
        "classes": [{"name": "dock and climb", "sets": [5, 6]}],
        "arena": {"side_m": r6(side), "stairs_width_m": W, "stairs_y0_m": r6(Y0)},
        "footprint": {"length_m": L, "width_m": B},
        "staircase": {"rise_m": 0.05, "tread_m": 0.1, "steps": 3},
        "pose_rate_hz": a.pose_rate,
        "fsm_states": FSM,
        "synthetic": "tests/replay/make_trace.py",
    }
    with open(a.out, "w", encoding="utf-8") as f:
        f.write(json.dumps(header, separators=(",", ":")) + "\n")
        for e in ev:
            f.write(json.dumps(e, separators=(",", ":")) + "\n")


def arc(x, y, th, v, om, dt):
    if abs(om) < 1e-12:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    t2 = th + om * dt
    return x + v / om * (math.sin(t2) - math.sin(th)), y - v / om * (math.cos(t2) - math.cos(th)), t2


if __name__ == "__main__":
    main()
