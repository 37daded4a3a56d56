#!/usr/bin/python3
"""The speed tables of docs/performance.md ("Quick figures", "The mission against team
size"), from the current binary: runs each command one after another under `nice` and
prints markdown with the wall time, CPU time and real-time factors each run reported in
its `timing` block, and the machine's load average at the start.

    /usr/bin/python3 scripts/speed_table.py [--bin build/apps/gremlins] > speed.md

About 1.5 minutes of CPU on the 2-core machine. Copy the output into docs/performance.md;
never edit numbers there by hand.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

QUICK = [
    ("the default mission (3 robots, climb included)", []),
    ("figure 7.9: 200 docking missions", ["experiments/docking-trials.json", "--set", "trials=200", "--seed", "7"]),
    ("1000 observers claim a stalled class", ["experiments/alliance-takeover.json", "--set", "observers=1000"]),
    ("a 30-robot team forms its chain", ["experiments/team-mission.json", "--set", "robots=30"]),
    ("the 30-robot team with the climbing faults off",
     ["experiments/team-mission.json", "--set", "robots=30"] +
     [a for f in ("lift_jam_per_move", "shaft_coupling_per_move", "opto_miss_per_limit", "bumper_snag_per_contact",
                  "coupling_disengage_per_drive", "stair_switch_stuck_per_event")
      for a in ("--set", f"climb_params.faults.{f}=0")]),
    ("a 50-robot team forms its chain", ["experiments/team-mission.json", "--set", "robots=50"]),
    ("a 100-robot team forms its chain", ["experiments/team-mission.json", "--set", "robots=100"]),
    ("1000 climbing trials on 2 threads", ["experiments/climb-trials.json", "--set", "trials=1000", "--set", "threads=2"]),
    ("the 100-robot climb", ["experiments/climb-chain-100.json"]),
    ("AR-TDMA frame, 100 robots, 1 simulated hour", ["experiments/frame.json", "--set", "robots=100", "--set", "duration_s=3600"]),
    ("AR-TDMA frame, 1000 robots, 600 s", ["experiments/frame.json", "--set", "robots=1000", "--set", "mac.id_bytes=2",
                                           "--set", "duration_s=600"]),
]


def run(binary, args):
    r = subprocess.run(["nice", "-n", "10", binary, "run"] + args, capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        sys.exit(f"speed_table.py: {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def rtf(t, key):
    v = t.get(key)
    return "-" if v is None else f"{v:,.0f}x".replace(",", " ")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.environ.get("GREMLINS_BIN", "build/apps/gremlins"))
    a = ap.parse_args()
    b = a.bin if os.path.isabs(a.bin) else os.path.abspath(os.path.join(ROOT, a.bin))
    version = subprocess.run([b, "--version"], capture_output=True, text=True).stdout.strip()
    print(f"`{version}`, load average {os.getloadavg()[0]:.1f} at the start.\n")
    print("| run | command | result | wall (s) | CPU (s) | real-time factor, wall (CPU) |")
    print("| --- | --- | --- | --: | --: | --- |")
    for label, args in QUICK:
        d = run(b, args)
        m, t = d["metrics"], d["timing"]
        res = m.get("result", "-")
        cmd = "gremlins run " + " ".join(args).replace("--set climb_params.faults.", "--set $f.")
        print(f"| {label} | `{cmd.strip()}` | {res} | {t['wall_s']:.2f} | {t.get('cpu_s', float('nan')):.2f} | "
              f"{rtf(t, 'real_time_factor')} ({rtf(t, 'real_time_factor_cpu')}) |")
    print("\nThe mission against team size (`experiments/mission.json`, medium mac, bit-level PHY, "
          "`--set climb=false` for N > 3, seeds 1 and 2):\n")
    print("| robots | real-time factor, wall (CPU) | docks | chain time (s) | election (s), frame period (s) |")
    print("| --- | --- | --- | --- | --- |")
    for n in (3, 10, 30, 100):
        cells = {"rtf": [], "docks": [], "chain": [], "el": []}
        for seed in (1, 2):
            args = ["experiments/mission.json", "--set", f"robots={n}", "--seed", str(seed)]
            if n > 3:
                args += ["--set", "climb=false"]
            d = run(b, args)
            m, t = d["metrics"], d["timing"]
            cells["rtf"].append(f"{rtf(t, 'real_time_factor')} ({rtf(t, 'real_time_factor_cpu')})")
            cells["docks"].append(f"{len(m.get('docks', []))} of {n - 1}")
            ct = m.get("chain_time_s")
            cells["chain"].append("none (" + str(m.get("result")) + ")" if ct is None else f"{ct:.0f}")
            fp = m.get("frame_period_s")
            fp = fp.get("mean") if isinstance(fp, dict) else fp
            el = m.get("election_time_s")
            cells["el"].append(f"{el:.0f}, {fp:.2f}" if el is not None and fp is not None else "-")
        label = f"{n} (with climb)" if n == 3 else str(n)
        print(f"| {label} | {', '.join(cells['rtf'])} | {', '.join(cells['docks'])} | {', '.join(cells['chain'])} | "
              f"{'; '.join(cells['el'])} |")


if __name__ == "__main__":
    main()
