#!/usr/bin/python3
"""How big a replay page is and how fast headless Chromium draws it.

    /usr/bin/python3 scripts/replay_perf.py PAGE.html [--speed X] [--seconds S]

Opens the page (Debian's chromium over the DevTools protocol, scripts/cdp.py), times the
load (navigation to the load event), plays for S seconds (default 3) at speed X (default
64) and prints one line: page size in MB, load time, the drawings per second while
playing (gremlinsReplay.fps(), the page caps it at 30) and the mean cost of one drawing
(gremlinsReplay.drawMs()). Exits 1 on any console error of the page, 2 on bad input.
Headless Chromium draws without a GPU: a desktop browser is not slower.
"""
import argparse
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cdp import Browser  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("page")
    ap.add_argument("--speed", default="64")
    ap.add_argument("--seconds", type=float, default=3.0)
    a = ap.parse_args()
    exe = shutil.which("chromium")
    if not exe:
        print("replay_perf.py: chromium is not installed", file=sys.stderr)
        return 2
    if not os.path.exists(a.page):
        print(f"replay_perf.py: {a.page}: no such file", file=sys.stderr)
        return 2
    prof = tempfile.mkdtemp(prefix="gremlins-perf.")
    b = Browser(exe, prof)
    try:
        t0 = time.monotonic()
        b.call("Page.navigate", {"url": "file://" + os.path.abspath(a.page)}, timeout=600)
        b.wait_event("Page.loadEventFired", timeout=600)
        load_s = time.monotonic() - t0
        r0, r1 = b.eval("gremlinsReplay.range")
        b.eval("gremlinsReplay.seek(%r); document.getElementById('speed').value=%r; gremlinsReplay.play(); 0"
               % (r0, a.speed))
        time.sleep(a.seconds)
        got = b.eval("({t: gremlinsReplay.time(), fps: gremlinsReplay.fps(), ms: gremlinsReplay.drawMs()})")
        b.eval("gremlinsReplay.pause(); 0")
        errors = b.console_errors()
    finally:
        b.close()
        shutil.rmtree(prof, ignore_errors=True)
    for e in errors:
        print("replay_perf.py: page error:", e, file=sys.stderr)
    mb = os.path.getsize(a.page) / 1e6
    print(f"{a.page}: {mb:.1f} MB, loaded in {load_s:.1f} s, played {r0:.0f} -> {got['t']:.0f} s "
          f"at speed {a.speed}: {got['fps']} drawings/s, {got['ms']:.1f} ms per drawing")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
