#!/usr/bin/python3
"""The replay in a real browser: headless Chromium (Debian's `chromium`) driven through
the DevTools protocol over a pipe (--remote-debugging-pipe; no node, no download).

    /usr/bin/python3 tests/replay/browser_test.py GREMLINS SOURCE_DIR [--out DIR]

For each trace (a synthetic mission trace from make_trace.py, a real alliance-takeover
trace, a real climb trace and the default mission's trace, which must hold the climb's
records) it writes the page
with `gremlins replay`, opens it, moves the slider to given times and compares what the
page drew (window.gremlinsReplay.drawn()) with the trace as gremlins.trace (python/gremlins/trace.py) reads it:
robot count, positions and headings (arc formula), active sets, FSM states, LED masks,
battery voltages, chain links, and in the climb the side view's gait state, lifts, chain
and climb sample (four more times inside the climb). It plays for a second and checks that time advanced at no
more than 30 frames per second, fails on any console error or uncaught exception, and
saves a screenshot per trace in DIR (default: a temporary folder), which must not be
blank. In the mission's climb the chain's robots must stand on the stairs where the side
view puts them, and every chain robot must have a battery record per climb sample; the
mission page must open at the time in its address (#t=), also in a plain
`chromium --screenshot`. A 30-robot team-mission trace (15 min of docking) is packed
under the default budget and under 0.6 MB (poses thinned), and every robot's drawn pose
is compared with the trace's at 60 times (tolerances in check_poses).
Exits 77 (CTest SKIP) when chromium is not installed.
"""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
sys.path.insert(0, HERE)
from cdp import Browser  # noqa: E402
import pose_check  # noqa: E402


def screenshot_ok(png_path):
    try:
        from PIL import Image
    except ImportError:
        return True, "PIL absent: not checked"
    im = Image.open(png_path).convert("L").resize((140, 90))
    px = list(im.getdata())
    mean = sum(px) / len(px)
    var = sum((p - mean) ** 2 for p in px) / len(px)
    return var > 50 and len(set(px)) > 20, f"pixel variance {var:.0f}, {len(set(px))} grey levels"


def probe_times(events, t0, t1, n=9):
    """n times spread over [t0, t1], each moved to at least 5 ms from every event time
    (the page keeps times to the millisecond)."""
    stamps = sorted({e["t"] for e in events})
    import bisect
    out = []
    for k in range(n):
        t = t0 + (t1 - t0) * (k + 0.5) / n
        for _ in range(200):
            i = bisect.bisect_left(stamps, t)
            near = [abs(stamps[j] - t) for j in (i - 1, i) if 0 <= j < len(stamps)]
            if not near or min(near) >= 0.005:
                break
            t += 0.0037
        out.append(round(t, 4))
    return out


def expected(trace_mod, header, events, t):
    robots = sorted({e["robot"] for e in events if "robot" in e} | set(range(header.get("robots", 0))))
    poses = trace_mod.poses(events)
    out = {}
    for r in robots:
        p = trace_mod.pose_at(poses.get(r, []), t)
        out[r] = {
            "pose": p,
            "set": trace_mod.active_set_at(events, r, t),
            "fsm": trace_mod.last_value(events, "fsm", "state", r, t),
            "leds": trace_mod.last_value(events, "leds", "quadrants", r, t, 0),
            "battery_v": trace_mod.last_value(events, "battery", "v", r, t),
        }
    links = set()
    for e in events:
        if e["t"] > t:
            break
        if e["ev"] == "couple":
            links.add((e["follower"], e["leader"]))
        elif e["ev"] == "decouple":
            links = {k for k in links if e["robot"] not in k}
    return out, links


def check_stairs(header, st, climb, samples, label):
    """In the climb the top view puts chain robot i on the stairs' centre line at the chain
    front x_m - (i + 1/2) pitch (docs/trace.md "Replay"): the side view's position."""
    if not climb or climb[-1].get("chain") is None:
        return []
    arena, sc = header["arena"], header["staircase"]
    pitch = sc.get("pitch_m", header.get("footprint", {}).get("length_m", 0.17))  # the page's defaults
    x_m = samples[-1]["x_m"] if samples else climb[-1]["x_m"]
    out = []
    for r in st["robots"]:
        if r["id"] not in climb[-1]["chain"]:
            continue
        i = climb[-1]["chain"].index(r["id"])
        want = (arena["side_m"] - sc.get("first_face_m", 0) + x_m - (i + 0.5) * pitch,
                arena["stairs_y0_m"] + arena["stairs_width_m"] / 2)
        got = r.get("stair")
        if not got or abs(got["x"] - want[0]) > 0.002 or abs(got["y"] - want[1]) > 0.002:
            out.append(f"{label} t={st['t']}: chain robot {r['id']} drawn on the stairs at {got}, side view says {want}")
    return out


def check_page(browser, page, trace_path, trace_mod, shot, label):
    header, events = trace_mod.read_trace(trace_path)
    failures = []
    browser.events.clear()
    browser.call("Page.navigate", {"url": "file://" + os.path.abspath(page)})
    browser.wait_event("Page.loadEventFired")
    info = browser.eval("({range: gremlinsReplay.range, robots: gremlinsReplay.robots})")
    t0, t1 = info["range"]
    times = probe_times(events, t0, t1)
    climbs = [e["t"] for e in events if e["ev"] in ("climb", "climb_end")]
    if climbs:  # a few more inside the climb, for the side view
        times += probe_times(events, min(climbs), max(climbs), 4)
    checked = 0
    for t in times:
        st = browser.eval(
            "(function(){const s=document.getElementById('slider'); s.value=%r;"
            "s.dispatchEvent(new Event('input')); return gremlinsReplay.drawn();})()" % t)
        exp, exp_links = expected(trace_mod, header, events, st["t"])
        if abs(st["t"] - t) > 1e-6:
            failures.append(f"{label}: slider at {t} drew t = {st['t']}")
        if len(st["robots"]) != len(exp):
            failures.append(f"{label} t={t}: {len(st['robots'])} robots drawn, trace has {len(exp)}")
        for r in st["robots"]:
            e = exp.get(r["id"])
            if e is None:
                failures.append(f"{label} t={t}: robot {r['id']} drawn, not in the trace")
                continue
            if e["pose"] is None:
                if r["x"] is not None:
                    failures.append(f"{label} t={t}: robot {r['id']} has a pose, the trace has none")
            else:
                dx, dy = r["x"] - e["pose"][0], r["y"] - e["pose"][1]
                import math
                dth = math.remainder(r["theta"] - e["pose"][2], 2 * math.pi)
                if math.hypot(dx, dy) > 0.003 or abs(dth) > 0.005:
                    failures.append(f"{label} t={t}: robot {r['id']} drawn at ({r['x']:.4f}, {r['y']:.4f}, "
                                    f"{r['theta']:.4f}), trace says {tuple(round(v, 4) for v in e['pose'])}")
            if r["set"] != e["set"]:
                failures.append(f"{label} t={t}: robot {r['id']} active set {r['set']}, trace says {e['set']}")
            if r["fsm"] != e["fsm"]:
                failures.append(f"{label} t={t}: robot {r['id']} fsm {r['fsm']}, trace says {e['fsm']}")
            if r["leds"] != e["leds"]:
                failures.append(f"{label} t={t}: robot {r['id']} leds {r['leds']}, trace says {e['leds']}")
            bv, ev_ = r["battery_v"], e["battery_v"]
            if (bv is None) != (ev_ is None) or (bv is not None and abs(bv - ev_) > 0.0011):
                failures.append(f"{label} t={t}: robot {r['id']} battery {bv}, trace says {ev_}")
            checked += 1
        climb = [e for e in events if e["ev"] == "climb" and e["t"] <= st["t"]]
        got = st.get("climb")
        if climb and (not got or got["state"] != climb[-1]["state"] or got["lifts"] != climb[-1]["lifts"]):
            failures.append(f"{label} t={t}: climb drawn {got}, trace says state {climb[-1]['state']} lifts {climb[-1]['lifts']}")
        if not climb and got:
            failures.append(f"{label} t={t}: climb {got} drawn before the first climb record")
        if climb and climb[-1].get("chain") is not None and got and got.get("chain") != climb[-1]["chain"]:
            failures.append(f"{label} t={t}: climb chain {got.get('chain')}, trace says {climb[-1]['chain']}")
        samples = [e for e in events if e["ev"] == "climb_sample" and e["t"] <= st["t"]]
        smp = st.get("climb_sample")
        if samples:
            want = samples[-1]
            if not smp or abs(smp["x_m"] - want["x_m"]) > 0.0011 or len(smp["base_z_m"]) != len(want["base_z_m"]) \
                    or max(abs(a - b) for a, b in zip(smp["base_z_m"], want["base_z_m"])) > 0.0011:
                failures.append(f"{label} t={t}: climb sample drawn {smp}, trace says x_m {want['x_m']} "
                                f"base_z_m {want['base_z_m']}")
        failures += check_stairs(header, st, climb, samples, label)
        if {tuple(k) for k in st["links"]} != exp_links:
            failures.append(f"{label} t={t}: links {st['links']}, trace says {sorted(exp_links)}")
    # play for a second at speed 4: time advances, at most 30 drawings per second
    browser.eval("document.getElementById('slider').value=%r;"
                 "document.getElementById('slider').dispatchEvent(new Event('input'));"
                 "document.getElementById('speed').value='4'; gremlinsReplay.play(); 0" % t0)
    time.sleep(1.5)
    played = browser.eval("({t: gremlinsReplay.time(), fps: gremlinsReplay.fps()})")
    browser.eval("gremlinsReplay.pause(); 0")
    if t1 - t0 > 1 and not played["t"] > t0 + 1:
        failures.append(f"{label}: playing 1.5 s at speed 4 moved time from {t0} to {played['t']}")
    if played["fps"] > 31:
        failures.append(f"{label}: {played['fps']} drawings in a second, more than 30")
    # "#t=SECONDS" in the URL: a change of it seeks, and a page loaded with it opens there
    at = round(t0 + (t1 - t0) / 3, 3)
    browser.eval("location.hash = '#t=%r'; 0" % at)
    time.sleep(0.2)
    got = browser.eval("gremlinsReplay.time()")
    if abs(got - at) > 1e-6:
        failures.append(f"{label}: after location.hash = '#t={at}' the page is at t = {got}")
    browser.events.clear()
    browser.call("Page.reload", {})
    browser.wait_event("Page.loadEventFired")
    got = browser.eval("gremlinsReplay.time()")
    if abs(got - at) > 1e-6:
        failures.append(f"{label}: loaded with '#t={at}', the page opened at t = {got}")
    # a frame in the middle for the screenshot
    browser.eval("gremlinsReplay.seek(%r); 0" % ((t0 + t1) / 2))
    png = browser.call("Page.captureScreenshot", {"format": "png"})["data"]
    with open(shot, "wb") as f:
        f.write(base64.b64decode(png))
    ok, why = screenshot_ok(shot)
    if not ok:
        failures.append(f"{label}: the screenshot {shot} is blank ({why})")
    failures += [f"{label}: {m}" for m in browser.console_errors()]
    print(f"{label}: {len(times)} times, {checked} robot states checked, played to t={played['t']:.2f} "
          f"at {played['fps']} fps; screenshot {shot} ({why})")
    return failures


def check_poses(browser, page, trace_path, label, n=60):
    """Every robot's drawn (x, y) against the trace's pose records (the arc from the last
    record) at n times. Tolerance: 3 mm unthinned (1 mm pose tolerance, 1 mm and 1 ms
    quanta of the kept record), plus the page's pose_thin_tolerance_m when the poses were
    thinned: world::thin_poses bounds the blended reconstruction by it, and the heading by
    it / 0.1 m, at most 0.35 rad."""
    poses = pose_check.read_poses(trace_path)
    header = json.loads(open(trace_path).readline())
    browser.events.clear()
    browser.call("Page.navigate", {"url": "file://" + os.path.abspath(page)})
    browser.wait_event("Page.loadEventFired")
    info = browser.eval("({range: gremlinsReplay.range, pack: gremlinsReplay.pack})")
    t0, t1 = info["range"]
    thin = info["pack"].get("pose_thin_tolerance_m", 0)
    tol = 0.003 + thin
    failures, worst, checked = [], (0, None, None), 0
    for k in range(n):
        t = t0 + (t1 - t0) * (k + 0.5) / n
        robots = browser.eval(pose_check.PAGE_POSES % t)
        if len(robots) != header.get("robots", len(robots)):
            failures.append(f"{label} t={t:.2f}: {len(robots)} robots drawn, the trace has {header['robots']}")
        for d, dth, r, got, want in pose_check.offsets(poses, t, robots):
            checked += 1
            if d > worst[0]:
                worst = (d, r, t)
            if d > tol or dth > min(0.35, tol / 0.1) + 0.003:
                failures.append(f"{label} t={t:.2f}: robot {r} drawn at {got}, trace says {want} "
                                f"({d:.4f} m off, heading {dth:.4f} rad; tolerance {tol} m)")
    failures += [f"{label}: {m}" for m in browser.console_errors()]
    print(f"{label}: {n} times, {checked} robot poses checked (thinned to {thin} m, tolerance {tol:.3f} m), "
          f"worst {worst[0]:.4f} m (robot {worst[1]} at t={worst[2]})")
    return failures[:10] + ([f"{label}: ... {len(failures) - 10} more"] if len(failures) > 10 else [])


def check_hash(browser, exe, page, t, work, label):
    """PAGE.html#t=T opens at T: in the page, and in a plain `chromium --screenshot`, whose
    picture must differ from the one at the start."""
    failures = []
    url = "file://" + os.path.abspath(page)
    browser.call("Page.navigate", {"url": "about:blank"})  # (a new hash alone loads nothing)
    browser.wait_event("Page.loadEventFired")
    browser.call("Page.navigate", {"url": url + "#t=%r" % t})
    browser.wait_event("Page.loadEventFired")
    got = browser.eval("({t: gremlinsReplay.time(), drawn: gremlinsReplay.drawn().t,"
                       " slider: parseFloat(document.getElementById('slider').value)})")
    if any(abs(v - t) > 1e-6 for v in got.values()):
        failures.append(f"{label}: {url}#t={t} opened at {got}")
    browser.eval("window.location.hash = 't=%r'; 0" % (t / 2))
    time.sleep(0.2)
    if abs(browser.eval("gremlinsReplay.time()") - t / 2) > 1e-6:
        failures.append(f"{label}: changing the address to #t={t / 2} did not move the page")
    # one plain screenshot at #t=T: nearer to this browser's picture at T than at the start
    pics = {}
    for when in (t, browser.eval("gremlinsReplay.range")[0]):
        browser.eval("gremlinsReplay.seek(%r); 0" % when)
        pics[when] = base64.b64decode(browser.call("Page.captureScreenshot", {"format": "png"})["data"])
    png = os.path.join(work, "hash.png")
    subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    "--window-size=1400,900", "--virtual-time-budget=3000", f"--user-data-dir={work}/plain",
                    f"--screenshot={png}", url + "#t=%r" % t], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   timeout=120)
    if not os.path.exists(png):
        return failures + [f"{label}: chromium --screenshot {url}#t={t} made no picture"]
    try:
        import io
        from PIL import Image, ImageChops
    except ImportError:
        return failures
    plain = Image.open(png).convert("L")
    diff = {}
    for when, data in pics.items():
        im = Image.open(io.BytesIO(data)).convert("L").resize(plain.size)
        h = ImageChops.difference(plain, im).histogram()
        diff[when] = sum(i * n for i, n in enumerate(h)) / (plain.size[0] * plain.size[1])
    far = [w for w in diff if w != t]
    if far and not diff[t] < diff[far[0]]:
        failures.append(f"{label}: chromium --screenshot of {url}#t={t} looks no more like t={t} than the start "
                        f"(mean grey difference {diff[t]:.2f} against {diff[far[0]]:.2f})")
    print(f"{label}: #t={t} opens at {got['t']}; a plain chromium --screenshot shows it (mean grey "
          f"difference {diff[t]:.2f} to the page at t={t}, {diff[far[0]]:.2f} to the start)")
    return failures


def climb_battery(events, rate_hz):
    """Every chain robot has battery records through the climb, one per sample period."""
    climbs = [e for e in events if e["ev"] == "climb"]
    ends = [e["t"] for e in events if e["ev"] == "climb_end"]
    if not climbs or not ends or climbs[0].get("chain") is None:
        return []
    a, b, out = climbs[0]["t"], ends[0], []
    for r in climbs[0]["chain"]:
        ts = [e["t"] for e in events if e["ev"] == "battery" and e["robot"] == r and a <= e["t"] <= b]
        gaps = [y - x for x, y in zip([a] + ts, ts + [b])]
        if max(gaps) > 1 / rate_hz + 1e-6:
            out.append(f"mission: robot {r} has no battery record for {max(gaps):.2f} s of the climb "
                       f"({a:.2f} to {b:.2f} s)")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gremlins")
    ap.add_argument("source")
    ap.add_argument("--out")
    a = ap.parse_args()
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("SKIP: chromium is not installed (apt-get install chromium; scripts/install-deps.sh does)")
        return 77
    sys.path.insert(0, os.path.join(a.source, "python"))
    from gremlins import trace as trace_mod

    work = tempfile.mkdtemp(prefix="gremlins-replay-test.")
    out = a.out or work
    os.makedirs(out, exist_ok=True)
    cases = []
    syn = os.path.join(work, "synthetic.trace")
    subprocess.run([sys.executable, os.path.join(HERE, "make_trace.py"), syn, "--robots", "4", "--duration", "240"], check=True)
    cases.append(("synthetic mission", syn))
    at = os.path.join(work, "takeover.trace")
    subprocess.run([a.gremlins, "run", os.path.join(a.source, "experiments", "alliance-takeover.json"),
                    "--set", "observers=2", "--trace", at], check=True, stdout=subprocess.DEVNULL)
    cases.append(("alliance-takeover", at))
    cl = os.path.join(work, "climb.trace")
    subprocess.run([a.gremlins, "run", os.path.join(a.source, "experiments", "climb.json"), "--trace", cl],
                   check=True, stdout=subprocess.DEVNULL)
    cases.append(("climb", cl))
    climb_failures = []
    mission = [os.path.join(a.source, "experiments", f) for f in sorted(os.listdir(os.path.join(a.source, "experiments")))
               if f.endswith(".json") and '"mission"' in open(os.path.join(a.source, "experiments", f)).read()[:4000]]
    for m in mission[:1]:
        try:
            kind = json.load(open(m)).get("kind")
        except ValueError:
            kind = None
        if kind == "mission":
            mt = os.path.join(work, "mission.trace")
            subprocess.run([a.gremlins, "run", m, "--trace", mt], check=True, stdout=subprocess.DEVNULL)
            cases.append(("mission", mt))
            # the mission's climb is in its trace: gait states and samples for the side view
            evs = trace_mod.read_trace(mt)[1]
            if json.load(open(m)).get("climb", True) and not (
                    any(e["ev"] == "climb" for e in evs) and any(e["ev"] == "climb_sample" for e in evs)):
                print("FAIL mission: the trace of", m, "has no climb / climb_sample records")
                return 1
            hdr = trace_mod.read_trace(mt)[0]
            climb_failures = climb_battery(evs, hdr.get("pose_rate_hz", 2))
    # a real team of 30 (15 min of docking): every robot's pose, packed whole and thinned
    big = os.path.join(work, "team30.trace")
    subprocess.run([a.gremlins, "run", os.path.join(a.source, "experiments", "team-mission.json"),
                    "--set", "robots=30", "--set", "duration_s=900", "--set", "duration_per_robot_s=0",
                    "--trace", big],
                   check=True, stdout=subprocess.DEVNULL)
    failures = list(climb_failures)
    browser = Browser(exe, os.path.join(work, "profile"))
    try:
        for label, tr in cases:
            page = os.path.join(work, label.replace(" ", "-") + ".html")
            subprocess.run([a.gremlins, "replay", tr, "-o", page], check=True, stderr=subprocess.DEVNULL)
            t_case = time.monotonic()
            failures += check_page(browser, page, tr, trace_mod, os.path.join(out, label.replace(" ", "-") + ".png"), label)
            if label == "mission":
                t_hash = time.monotonic()
                failures += check_hash(browser, exe, page, 150.25, work, label)
                print(f"   (#t= check {time.monotonic() - t_hash:.1f} s)")
            print(f"   ({label}: {time.monotonic() - t_case:.1f} s)")
        # the 30-robot page under the default budget, then under a budget of 0.6 MB that
        # thins its poses
        for budget in (None, "0.6"):
            page = os.path.join(work, "team30-%s.html" % (budget or "full"))
            subprocess.run([a.gremlins, "replay", big, "-o", page] + (["--budget-mb", budget] if budget else []),
                           check=True, stderr=subprocess.DEVNULL)
            label = "team of 30" + (f", {budget} MB budget" if budget else "")
            t_case = time.monotonic()
            failures += check_poses(browser, page, big, label)
            print(f"   ({label}: {time.monotonic() - t_case:.1f} s)")
            if budget and not browser.eval("gremlinsReplay.pack.pose_thin_tolerance_m > 0"):
                failures.append(f"{label}: the poses were not thinned, the test checks nothing new")
    finally:
        browser.close()
    for f in failures:
        print("FAIL", f)
    if a.out:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
