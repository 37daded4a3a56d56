#!/usr/bin/python3
"""Climbing at scale (docs/robot.md): pools the climb-trials runs of
experiments/study-climb-length[-quick].json per point, prints the table (success with a
Wilson 95 % interval, mean and p95 climb time, failure mechanisms and positions, the
stair reached, the exposure per climb), fits the per-opportunity law and plots success
against N.

    scripts/plot_climb_length.py SWEEP_DIR OUT_DIR

SWEEP_DIR is the folder `gremlins sweep ... --out SWEEP_DIR` wrote (results.jsonl);
OUT_DIR receives climb-length.png and climb-length.json (every number printed)."""
import collections
import json
import math
import pathlib
import sys

# The calibrated hazards (sim/experiments/robot_params.cpp) and the opportunity each uses.
HAZARDS = {"riser_contacts": 0.025, "lift_moves": 0.0085 + 0.0057, "limit_events": 0.0043,
           "switch_events": 0.0036, "drive_starts": 0.011}
Z = 1.959963984540054


def wilson(k, n):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    c = (p + Z * Z / (2 * n)) / (1 + Z * Z / n)
    h = Z / (1 + Z * Z / n) * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n))
    return max(0.0, c - h), min(1.0, c + h)


def quantile(v, q):
    v = sorted(v)
    if not v:
        return None
    x = (len(v) - 1) * q
    i = int(math.floor(x))
    return v[i] if i + 1 >= len(v) else v[i] + (v[i + 1] - v[i]) * (x - i)


def position(robot, n):
    if robot <= 0:
        return "chain"
    at = (robot - 1) / max(1, n - 1)
    return "front" if at < 1 / 3 else ("rear" if at > 2 / 3 else "middle")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    pts = collections.OrderedDict()
    for line in (src / "results.jsonl").read_text().splitlines():
        r = json.loads(line)
        m = r.get("metrics")
        if not m:
            continue
        p = r["point"]
        n = int(str(p["gait"]).split("-")[1])
        stairs = p.get("stairs.count", 3)
        key = (r["arm"], n, stairs, p.get("faults.scale", 1))
        d = pts.setdefault(key, {"trials": [], "exposure": collections.Counter(), "runs": 0})
        d["trials"] += m["trials"]
        d["runs"] += 1
        for k, v in m["scale"]["exposure_per_climb"].items():
            d["exposure"][k] += v * len(m["trials"])
    rows = []
    for (arm, n, stairs, scale), d in pts.items():
        t = d["trials"]
        k = sum(x["outcome"] == "success" for x in t)
        lo, hi = wilson(k, len(t))
        times = [x["time_s"] for x in t if x["outcome"] == "success"]
        failed = [x for x in t if x["outcome"] != "success"]
        mech = collections.Counter(x["mechanism"] for x in failed)
        where = collections.Counter(position(x.get("robot", 0), n) for x in failed)
        stair = collections.Counter(x["stair_reached"] for x in failed)
        exp = {k2: v / len(t) for k2, v in d["exposure"].items()}
        rows.append({"arm": arm, "robots": n, "stairs": stairs, "faults_scale": scale,
                     "trials": len(t), "success": k, "success_share": k / len(t),
                     "wilson95": [lo, hi],
                     "mean_time_s": sum(times) / len(times) if times else None,
                     "p95_time_s": quantile(times, 0.95),
                     "mechanism_shares": {m2: c / len(t) for m2, c in mech.most_common()},
                     "failure_position_shares": {w: c / max(1, len(failed)) for w, c in where.items()},
                     "failed_stair_reached": dict(sorted(stair.items())),
                     "exposure_per_climb": exp})
    # The law: a full climb's exposure (from the fault-free arm at the same N and stairs),
    # the expected number of faults at the calibrated hazards, and the success it predicts.
    full = {(r["robots"], r["stairs"]): r["exposure_per_climb"] for r in rows
            if r["faults_scale"] == 0 and r["arm"] in ("fault-free", "ten-stairs")}
    law = []
    for r in rows:
        if r["faults_scale"] != 1 or (r["robots"], r["stairs"]) not in full:
            continue
        e = full[(r["robots"], r["stairs"])]
        lam = sum(HAZARDS[k] * e.get(k, 0) for k in HAZARDS)
        opp = sum(e.get(k, 0) for k in HAZARDS)
        s = r["success_share"]
        free = next((f["success_share"] for f in rows if f["faults_scale"] == 0 and
                     f["robots"] == r["robots"] and f["stairs"] == r["stairs"] and
                     f["arm"] in ("fault-free", "ten-stairs")), 1.0)
        law.append({"robots": r["robots"], "stairs": r["stairs"], "opportunities": opp,
                    "lift_moves": e.get("lift_moves", 0), "expected_faults": lam,
                    "predicted_success": free * math.exp(-lam), "success": s,
                    "wilson95": r["wilson95"],
                    "per_opportunity_reliability": s ** (1 / opp) if s > 0 else None,
                    "hazard_per_opportunity_for_half": 1 - 0.5 ** (1 / opp) if opp else None,
                    "faults_scale_for_half": math.log(2) / lam if lam > 0 else None})
    (out / "climb-length.json").write_text(json.dumps({"points": rows, "law": law}, indent=1))
    print("arm          N  stairs scale  trials success [Wilson 95 %]      mean / p95 time [s]  failed: mechanisms; position; stair")
    for r in rows:
        mt = "-" if r["mean_time_s"] is None else "%.0f / %.0f" % (r["mean_time_s"], r["p95_time_s"])
        mech = ", ".join("%s %.0f%%" % (k, 100 * v) for k, v in list(r["mechanism_shares"].items())[:3])
        pos = ", ".join("%s %.0f%%" % (k, 100 * v) for k, v in sorted(r["failure_position_shares"].items()))
        print("%-11s %4d %3d %6g %6d  %.2f [%.2f, %.2f]  %22s  %s; %s; %s" % (
            r["arm"], r["robots"], r["stairs"], r["faults_scale"], r["trials"], r["success_share"],
            *r["wilson95"], mt, mech, pos, r["failed_stair_reached"]))
    print("\nexposure per climb (fault-free arm): N, lift moves, limit events, switch events, riser contacts, drive starts")
    for (n, st), e in sorted(full.items()):
        print("%4d %2d stairs: %s" % (n, st, ", ".join("%.0f" % e.get(k, 0) for k in
              ("lift_moves", "limit_events", "switch_events", "riser_contacts", "drive_starts"))))
    print("\nlaw: N, stairs, opportunities, expected faults at the calibration, predicted success "
          "(fault-free share x exp(-faults)), measured [Wilson], hazard per opportunity for 50 %, faults.scale for 50 %")
    for l in law:
        print("%4d %2d %7.0f %7.2f  %.3g  %.2f [%.2f, %.2f]  %.2e  %.3g" % (
            l["robots"], l["stairs"], l["opportunities"], l["expected_faults"],
            l["predicted_success"], l["success"], *l["wilson95"],
            l["hazard_per_opportunity_for_half"], l["faults_scale_for_half"]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for arm, style in (("fault-free", "o-"), ("calibrated", "s-"), ("c1-charge", "^-")):
        rs = [r for r in rows if r["arm"] == arm]
        if not rs:
            continue
        x = [r["robots"] for r in rs]
        y = [r["success_share"] for r in rs]
        err = [[r["success_share"] - r["wilson95"][0] for r in rs],
               [r["wilson95"][1] - r["success_share"] for r in rs]]
        label = {"fault-free": "hazards off (faults.scale 0), full 700 mAh packs",
                 "calibrated": "hazards as calibrated on table C.1, full 700 mAh packs",
                 "c1-charge": "hazards off, table C.1's charge (350 mAh, 7-35 %)"}[arm]
        ax.errorbar(x, y, yerr=err, fmt=style, capsize=3, label=label)
    lx = [l["robots"] for l in law if l["stairs"] == 3]
    ax.plot(lx, [l["predicted_success"] for l in law if l["stairs"] == 3], "k:",
            label="predicted: exp(-sum of hazard x exposure)")
    ax.set_xscale("log")
    ax.set_xlabel("robots in the chain (wave-N, 3 stairs)")
    ax.set_ylabel("success share (Wilson 95 %)")
    ax.set_ylim(-0.03, 1.03)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "climb-length.png", dpi=120)
    print("\nwrote", out / "climb-length.png", "and", out / "climb-length.json")


if __name__ == "__main__":
    main()
