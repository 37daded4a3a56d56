#!/usr/bin/python3
"""A screenshot of a replay page at a given time, in headless Chromium.

    /usr/bin/python3 scripts/replay_shot.py PAGE.html OUT.png [--t SECONDS | --at FRACTION]

--at is a fraction of the page's time range (default 0.5). Exits 1 on any console error
of the page, 2 on bad input.
"""
import argparse
import base64
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cdp import Browser  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("page")
    ap.add_argument("out")
    ap.add_argument("--t", type=float)
    ap.add_argument("--at", type=float, default=0.5)
    a = ap.parse_args()
    exe = shutil.which("chromium")
    if not exe:
        print("replay_shot.py: chromium is not installed", file=sys.stderr)
        return 2
    if not os.path.exists(a.page):
        print(f"replay_shot.py: {a.page}: no such file", file=sys.stderr)
        return 2
    prof = tempfile.mkdtemp(prefix="gremlins-shot.")
    b = Browser(exe, prof)
    try:
        b.call("Page.navigate", {"url": "file://" + os.path.abspath(a.page)})
        b.wait_event("Page.loadEventFired")
        t0, t1 = b.eval("gremlinsReplay.range")
        t = a.t if a.t is not None else t0 + a.at * (t1 - t0)
        b.eval("gremlinsReplay.seek(%r); 0" % t)
        png = b.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(a.out, "wb") as f:
            f.write(base64.b64decode(png))
        errors = b.console_errors()
    finally:
        b.close()
        shutil.rmtree(prof, ignore_errors=True)
    for e in errors:
        print("replay_shot.py: page error:", e, file=sys.stderr)
    print(a.out)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
