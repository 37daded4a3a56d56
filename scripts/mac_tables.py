#!/usr/bin/python3
"""The measured tables of docs/mac.md ("Measured results"), from the current binary.

Runs every command the tables name, one after another (single-threaded kinds, under
`nice`), and prints the tables as markdown, each with the commands that made it:

    /usr/bin/python3 scripts/mac_tables.py [--bin build/apps/gremlins] [--only NAME...] > tables.md

NAME: frame-equal, frame-ring, frame-ring-speed, fd-ring, fd-1000, fd-equal, schedules,
election, election-window, bit-errors. About 6 minutes of CPU in all on the 2-core machine
(frame-ring-speed's N = 1000 and fd-1000 are most of it). Wall-clock real-time factors
depend on the machine's load; `real_time_factor_cpu` (simulated time / the process's CPU
time) is the steadier figure. Copy the output into docs/mac.md; never edit numbers there
by hand.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def run(binary, args):
    cmd = ["nice", "-n", "10", binary, "run"] + args
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        sys.exit(f"mac_tables.py: {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def f3(v):
    return "-" if v is None else f"{v:.3f}"


def f0(v):
    return "-" if v is None else f"{v:.0f}"


def dist(d, keys=("mean", "p50", "p95", "max")):
    if not d or not d.get("n"):
        return "-"
    return " / ".join(f3(d[k]) for k in keys)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def block(title, commands, header, rows, note=""):
    print(f"#### {title}\n")
    for c in commands:
        print(f"    {c}")
    print()
    print(table(header, rows))
    if note:
        print("\n" + note)
    print()


G = "$G"


def frame_equal(b):
    rows = []
    for n, ids in [(3, 1), (10, 1), (50, 1), (100, 1), (200, 1), (1000, 2)]:
        args = ["experiments/frame.json", f"--set=robots={n}", "--set=duration_s=3600", "--set=layout=equal_snr",
                f"--set=mac.id_bytes={ids}"] + (["--set=board_ages=false"] if n == 1000 else [])
        d = run(b, args)
        m, t = d["metrics"], d["timing"]
        ba = m["board_age_s"]
        rows.append([n, f3(m["predicted_frame_period_s"]), f"{f3(m['frame_period_s']['mean'])} / {f3(m['frame_period_s']['max'])}",
                     m["frames"], f"{m['channel_utilisation']:.3f}",
                     "not sampled" if not ba.get("n") else f"{f3(ba['mean'])} / {f3(ba['p95'])} / {f3(ba['max'])}",
                     f"{m['board_delivery_ratio']:.4f}", m["false_removals"], f0(t["real_time_factor"]),
                     f0(t["real_time_factor_cpu"])])
    block("frame (equal_snr, 30 dB, 3600 s)",
          [f"for n in 3 10 50 100 200; do {G} run experiments/frame.json --set robots=$n --set duration_s=3600 --set layout=equal_snr; done",
           f"{G} run experiments/frame.json --set robots=1000 --set mac.id_bytes=2 --set duration_s=3600 --set layout=equal_snr --set board_ages=false"],
          ["N", "predicted F (s)", "measured F mean / max (s)", "frames", "utilisation", "board age mean / p95 / max (s)",
           "delivery ratio", "false removals", "RTF wall", "RTF cpu"], rows)


def frame_ring(b):
    rows = []
    for n in (3, 10, 50, 100):
        d = run(b, ["experiments/frame.json", f"--set=robots={n}", "--set=duration_s=600", "--set=board_ages=false"])
        m, t = d["metrics"], d["timing"]
        rows.append([n, f3(m["frame_period_s"]["mean"]), m["false_removals"], f0(t["real_time_factor"]),
                     f0(t["real_time_factor_cpu"])])
    block("frame, layout ring (600 s)",
          [f"for n in 3 10 50 100; do {G} run experiments/frame.json --set robots=$n --set duration_s=600 --set board_ages=false; done"],
          ["N", "measured F (s)", "false removals", "RTF wall", "RTF cpu"], rows)


def frame_ring_speed(b):
    rows = []
    for n, dur, ids in [(10, 3600, 1), (30, 1200, 1), (100, 3600, 1), (300, 600, 2), (1000, 600, 2)]:
        d = run(b, ["experiments/frame.json", f"--set=robots={n}", f"--set=duration_s={dur}", f"--set=mac.id_bytes={ids}"])
        m, t = d["metrics"], d["timing"]
        cpu = dur / t["real_time_factor_cpu"]
        ns_bit = cpu * 1e9 / ((n - 1) * 2400 * dur)
        rows.append([n, ids, f"{dur} s", f0(t["real_time_factor"]), f0(t["real_time_factor_cpu"]), f"{ns_bit:.1f}",
                     m["false_removals"], m["leader_losses"], m["kernel_events"]])
    block("frame, ring layout, 30 dB: speed against N",
          ['for spec in "10 3600 1" "30 1200 1" "100 3600 1" "300 600 2" "1000 600 2"; do set -- $spec',
           f"  {G} run experiments/frame.json --set robots=$1 --set duration_s=$2 --set mac.id_bytes=$3; done"],
          ["N", "id bytes", "simulated", "RTF wall", "RTF CPU", "CPU ns per simulated receiver-bit", "false removals",
           "leader losses", "kernel events"], rows,
          "A receiver-bit is (N - 1) receivers x 2400 bit/s x simulated time.")


def fd_row(n, victim, m, t, extra=()):
    pred = m["predicted_detection_latency_s"]
    return [n, victim, m["trials_done"], *extra, dist(m["detection_latency_s"]),
            f"{f3(pred['min'])} / {f3(pred['mean'])} / {f3(pred['max'])}", f3(m["predicted_frame_period_s"]),
            f"{m['false_removals']} ({m['false_removals_per_robot_hour']:.2g}, {m['healthy_robot_hours']:.1f} h)",
            m["false_leader_losses"], f"{m['elections']} / {m['leadership_conflicts']}",
            f3(m["reform_time_s"]["mean"]) if m["reform_time_s"].get("n") else "-", f"{m['simulated_s']:.0f} s",
            f"{t['cpu_s']:.1f} s"]


FD_HEADER = ["N", "victim", "trials", "latency mean / p50 / p95 / max (s)", "predicted min / mean / max (s)", "F (s)",
             "false removals (per robot-hour, robot-hours)", "false leader losses", "elections / conflicts",
             "reform mean (s)", "simulated", "CPU"]


def fd_ring(b):
    rows = []
    for n in (3, 50, 100):
        for v in ("follower", "leader"):
            d = run(b, ["experiments/failure-detection.json", f"--set=robots={n}", f"--set=victim={v}"])
            rows.append(fd_row(n, v, d["metrics"], d["timing"]))
    block("failure-detection, ring layout, 30 dB, as shipped (20 trials, missed_polls 2)",
          ["for n in 3 50 100; do for v in follower leader; do",
           f"  {G} run experiments/failure-detection.json --set robots=$n --set victim=$v; done; done"],
          FD_HEADER, rows,
          "A run stops after its 20th trial, so small teams simulate little time and their false-removal "
          "rates rest on few robot-hours.")


def fd_1000(b):
    d = run(b, ["experiments/failure-detection.json", "--set=robots=1000", "--set=mac.id_bytes=2", "--set=victim=leader",
                "--set=duration_s=2400"])
    block("failure-detection at N = 1000, dead leader (one run)",
          [f"{G} run experiments/failure-detection.json --set robots=1000 --set mac.id_bytes=2 --set victim=leader --set duration_s=2400"],
          FD_HEADER, [fd_row(1000, "leader", d["metrics"], d["timing"])],
          "A usable latency distribution at N = 1000 needs `--set duration_s=` of about 3600 x trials "
          "(tens of CPU-minutes for 20 trials); not run.")


def fd_equal(b):
    out = {}
    rows = []
    for n in (3, 10, 50, 100, 200):
        trials = 20 if n < 100 else 10
        for v in ("follower", "leader"):
            d = run(b, ["experiments/failure-detection.json", f"--set=robots={n}", "--set=layout=equal_snr",
                        f"--set=victim={v}", f"--set=trials={trials}", "--set=duration_s=20000"])
            m = d["metrics"]
            out[(n, v)] = m
            rows.append(fd_row(n, v, m, d["timing"]) + [f"{m['detection_latency_s']['mean'] / m['predicted_frame_period_s']:.2f}"
                                                        if m["detection_latency_s"].get("n") else "-"])
    block("failure-detection (equal_snr, 30 dB)",
          ["for n in 3 10 50 100 200; do for v in follower leader; do",
           f"  {G} run experiments/failure-detection.json --set robots=$n --set layout=equal_snr --set victim=$v --set trials=20 --set duration_s=20000; done; done   # trials=10 for N >= 100"],
          FD_HEADER + ["mean / F"], rows)
    return out


def schedules(b, fd):
    rows = []
    for n in (10, 100):
        trials = 20 if n < 100 else 10
        for s in ("ar_tdma", "sync_assigned"):
            fr = run(b, ["experiments/frame.json", f"--set=robots={n}", "--set=duration_s=3600", "--set=layout=equal_snr",
                         f"--set=mac.schedule={s}"])["metrics"]
            ms = {}
            for v in ("follower", "leader"):
                if s == "ar_tdma" and fd and (n, v) in fd:
                    ms[v] = fd[(n, v)]
                else:
                    ms[v] = run(b, ["experiments/failure-detection.json", f"--set=robots={n}", "--set=layout=equal_snr",
                                    f"--set=victim={v}", f"--set=trials={trials}", "--set=duration_s=20000",
                                    f"--set=mac.schedule={s}"])["metrics"]
            rf = ms["leader"]["reform_time_s"]
            rows.append([n, s, f3(fr["frame_period_s"]["mean"]), f3(fr["predicted_frame_period_s"]),
                         f3(ms["follower"]["detection_latency_s"]["mean"]), f3(ms["leader"]["detection_latency_s"]["mean"]),
                         f3(rf["mean"]) if rf.get("n") else "-"])
    block("schedules compared (equal_snr, 30 dB)",
          ["the frame and failure-detection commands above with --set mac.schedule=sync_assigned, for n in 10 100"],
          ["N", "schedule", "F measured (s)", "F predicted (s)", "follower detection mean (s)", "leader detection mean (s)",
           "reform mean (s)"], rows)


def election(b):
    rows = []
    for n in (3, 10, 50, 100):
        for p in ("sequential", "window"):
            if n == 100 and p == "window":
                continue
            d = run(b, ["experiments/election.json", f"--set=robots={n}", "--set=layout=equal_snr", f"--set=power_up={p}"])
            m, t = d["metrics"], d["timing"]
            rows.append([n, "sequential 2 s" if p == "sequential" else "window 1 s", m["formed"],
                         f3(m["formation_time_s"]) if m["formed"] else "-",
                         f3(m["formation_after_last_s"]) if m["formed"] else "-", m["leaders_elected"],
                         m["leadership_conflicts"], m["join_attempts"], m["join_collisions"], f0(t["real_time_factor_cpu"])])
    block("election (equal_snr, 30 dB; experiments/election.json, missed_polls 1)",
          [f"for n in 3 10 50; do {G} run experiments/election.json --set robots=$n --set layout=equal_snr [--set power_up=window]; done",
           f"{G} run experiments/election.json --set robots=100 --set layout=equal_snr"],
          ["N", "power-up", "formed", "time to formed team from first power-up (s)", "after last power-up (s)",
           "leaders elected", "conflicts", "join attempts", "join collisions", "RTF cpu"], rows)


def election_window(b):
    times, leaders = [], []
    for r in range(10):
        m = run(b, ["experiments/election.json", "--set=robots=100", "--set=power_up=window", "--set=window_s=1",
                    f"--run={r}"])["metrics"]
        times.append(m["formation_time_s"] if m["formed"] else None)
        leaders.append(m["leaders_elected"])
    thesis = []
    for r in range(3):
        m = run(b, ["experiments/election.json", "--set=robots=100", "--set=power_up=window", "--set=window_s=1",
                    "--set=mac.join_scheme=thesis", "--set=duration_s=1200", f"--run={r}"])["metrics"]
        thesis.append((m["formed"], m["leaders_elected"]))
    ok = sorted(t for t in times if t is not None)
    rows = [["bursts (default)", f"{sum(t is not None for t in times)} of 10",
             f3(statistics.median(ok)) if ok else "-", " ".join(f"{t:.0f}" for t in ok), " ".join(map(str, leaders))],
            ["thesis, duration_s 1200", f"{sum(f for f, _ in thesis)} of 3", "-", "-", " ".join(str(l) for _, l in thesis)]]
    block("election, 100 robots powered within 1 s (ring, 30 dB)",
          [f"for r in 0 1 2 3 4 5 6 7 8 9; do {G} run experiments/election.json --set robots=100 --set power_up=window --set window_s=1 --run $r; done",
           f"for r in 0 1 2; do {G} run experiments/election.json --set robots=100 --set power_up=window --set window_s=1 --set mac.join_scheme=thesis --set duration_s=1200 --run $r; done"],
          ["join scheme", "formed", "median formation (s)", "formation times (s)", "leaders elected per run"], rows)


def bit_errors(b):
    rows = []
    for n in (10, 50):
        d = run(b, ["experiments/failure-detection.json", f"--set=robots={n}", "--set=snr_db=25", "--set=trials=20",
                    "--set=duration_s=20000"])
        m = d["metrics"]
        rows.append([f"failure-detection, N = {n}", f3(m["detection_latency_s"]["mean"]) if m["detection_latency_s"].get("n") else "-",
                     m["false_removals"], f"{m['false_removals_per_robot_hour']:.2f}", m["false_leader_losses"],
                     m["phantom_removals"]])
    for snr in (20, 25):
        d = run(b, ["experiments/frame.json", "--set=robots=100", "--set=duration_s=1800", f"--set=snr_db={snr}"])
        m = d["metrics"]
        rows.append([f"frame, N = 100, {snr} dB, 1800 s", "-", m["false_removals"], f"{m['false_removals'] / 50:.2f}",
                     m["leader_losses"], "-"])
    block("bit errors: ring layout, 25 dB (and 20 dB) on the longest link",
          [f"for n in 10 50; do {G} run experiments/failure-detection.json --set robots=$n --set snr_db=25 --set trials=20 --set duration_s=20000; done",
           f"for snr in 20 25; do {G} run experiments/frame.json --set robots=100 --set duration_s=1800 --set snr_db=$snr; done"],
          ["run", "detection mean (s)", "false removals", "per robot-hour", "false leader losses (frame: leader losses)",
           "phantom removals"], rows,
          "The frame rows' robot-hours are 100 robots x 0.5 h = 50; their leader losses count every time a follower "
          "lost its leader.")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.environ.get("GREMLINS_BIN", "build/apps/gremlins"))
    ap.add_argument("--only", nargs="*")
    a = ap.parse_args()
    b = os.path.abspath(os.path.join(ROOT, a.bin)) if not os.path.isabs(a.bin) else a.bin
    want = set(a.only or [])
    on = lambda name: not want or name in want  # noqa: E731
    fd = None
    if on("frame-equal"):
        frame_equal(b)
    if on("frame-ring"):
        frame_ring(b)
    if on("frame-ring-speed"):
        frame_ring_speed(b)
    if on("fd-ring"):
        fd_ring(b)
    if on("fd-1000"):
        fd_1000(b)
    if on("fd-equal"):
        fd = fd_equal(b)
    if on("schedules"):
        schedules(b, fd)
    if on("election"):
        election(b)
    if on("election-window"):
        election_window(b)
    if on("bit-errors"):
        bit_errors(b)


if __name__ == "__main__":
    main()
