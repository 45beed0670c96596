#!/usr/bin/env python3
"""How large an HTML report is and how soon it is ready in headless Chromium.

Usage: /usr/bin/python3 tools/bench/html-report-load.py FOLDER [--repeat N]

FOLDER holds report.html (and report-data.js). Prints the page's and its data's sizes, and the median over N loads of
the time from the start of navigation until the viewer has decoded and drawn its first episode (window.evonavReadyAt,
which the page sets), plus the browser's own load-event time.
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "browser"))
import webdriver  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    page = os.path.abspath(os.path.join(a.folder, "report.html"))
    data = os.path.join(a.folder, "report-data.js")
    sizes = {"report.html": os.path.getsize(page), "report-data.js": os.path.getsize(data) if os.path.exists(data) else 0}
    found = webdriver.find_browser()
    if not found:
        sys.exit("chromium and chromedriver are needed (apt-get install chromium chromium-driver)")
    b = webdriver.Browser(*found)
    ready, load = [], []
    try:
        for _ in range(a.repeat):
            b.open("about:blank")
            b.open("file://" + page)
            t0 = time.time()
            while not b.script("return window.evonavReady === true;"):
                if time.time() - t0 > 60:
                    sys.exit("the page was not ready within 60 s")
                time.sleep(0.02)
            ready.append(b.script("return window.evonavReadyAt;"))
            load.append(b.script("const t = performance.getEntriesByType('navigation')[0]; return t.loadEventEnd;"))
        episodes = b.script("return window.EVONAV_DATA ? window.EVONAV_DATA.episodes.length : 0;")
    finally:
        b.close()
    total = sum(sizes.values())
    print(f"page {sizes['report.html'] / 1e6:.2f} MB + data {sizes['report-data.js'] / 1e6:.2f} MB = {total / 1e6:.2f} MB; "
          f"{episodes} episodes")
    print(f"ready (first episode drawn): median {statistics.median(ready):.0f} ms over {a.repeat} loads "
          f"(min {min(ready):.0f}, max {max(ready):.0f}); load event: median {statistics.median(load):.0f} ms")


if __name__ == "__main__":
    main()
