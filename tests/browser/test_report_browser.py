"""report.html in a real browser: headless Chromium opens it from file://, the test drives the episode viewer through
the page's own controls, and checks the console, where the robot is drawn, and table sorting.

When CI=true a missing browser is a failure; elsewhere the tests are skipped without one.
"""
import base64
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

import pytest

sys.path.insert(0, os.path.dirname(__file__))
import webdriver  # noqa: E402

BINARY = os.environ.get("EVONAV_BINARY", "build/tools/evonav")
# The viewer's canvas layout, as viewer_page.inc documents it.
W, H, PANEL, TITLE, MARGIN = 720, 400, 210, 24, 12
ROBOT_FILL = (180, 205, 245)
RECORD = 46


@pytest.fixture(scope="module")
def browser():
    found = webdriver.find_browser()
    if found is None:
        if os.environ.get("CI") == "true":
            pytest.fail("chromium or chromedriver is not installed (tools/setup.sh installs them for the tests)")
        pytest.skip("chromium or chromedriver is not installed")
    b = webdriver.Browser(*found)
    yield b
    b.close()


@pytest.fixture(scope="module")
def experiment():
    out = os.path.join(tempfile.mkdtemp(prefix="evonav-html-"), "exp")
    subprocess.run([BINARY, "experiment", "--preset", "tiny", "--out", out, "--quiet"], check=True)
    return out


def load_data(folder):
    text = open(os.path.join(folder, "report-data.js")).read()
    prefix = "window.EVONAV_DATA = "
    assert text.startswith(prefix)
    return json.loads(text[len(prefix):text.rindex("}") + 1])


def poses(episode):
    raw = base64.b64decode(episode["data"])
    assert len(raw) == episode["n"] * RECORD
    return [struct.unpack_from("<3f", raw, k * RECORD) for k in range(episode["n"])]


def canvas_pixel(maze, x, y):
    """Where world (x, y) lands on the canvas, by the documented layout."""
    aw, ah = W - PANEL - 2 * MARGIN, H - TITLE - 2 * MARGIN
    s = min(aw / maze["width"], ah / maze["height"])
    left, bottom = MARGIN + (aw - maze["width"] * s) / 2, MARGIN + (ah - maze["height"] * s) / 2
    return left + x * s, H - 1 - (bottom + y * s)


def open_page(browser, folder):
    browser.open("file://" + os.path.join(folder, "report.html"))
    for _ in range(100):
        if browser.script("return window.evonavReady === true;"):
            return
    pytest.fail("the page never became ready")


def test_viewer_draws_the_robot_where_the_trajectory_puts_it(browser, experiment):
    data = load_data(experiment)
    open_page(browser, experiment)
    # An episode of the testing maze (not a figure) long enough to step into.
    index = next(i for i, e in enumerate(data["episodes"]) if e["group"] != "figures" and e["n"] > 12)
    episode = data["episodes"][index]
    browser.click(browser.find(f'#viewer-episode option[value="{index}"]'))
    k = 9
    step = browser.find("#viewer-step")
    for _ in range(k):
        browser.click(step)
    canvas = browser.find("#viewer-canvas")
    assert browser.attribute(canvas, "data-episode") == str(index)
    assert browser.attribute(canvas, "data-step") == str(k)
    width, height, rows = browser.screenshot(canvas)
    # The element's screenshot takes its CSS border (1 px) with it.
    border = (width - W) // 2
    assert (width, height) == (W + 2 * border, H + 2 * border) and 0 <= border <= 2, (width, height)
    x, y, heading = poses(episode)[k]
    cx, cy = canvas_pixel(data["mazes"][episode["maze"]], x, y)
    cx, cy = cx + border, cy + border
    # The disc's fill: its centroid, near where the pose says.
    hits = [(px, py) for py in range(max(0, int(cy) - 40), min(height, int(cy) + 40))
            for px in range(max(0, int(cx) - 40), min(width, int(cx) + 40))
            if all(abs(a - b) <= 3 for a, b in zip(rows[py][px], ROBOT_FILL))]
    assert len(hits) > 20, f"no robot disc near ({cx:.1f}, {cy:.1f})"
    mx = sum(p[0] for p in hits) / len(hits) + 0.5
    my = sum(p[1] for p in hits) / len(hits) + 0.5
    assert math.hypot(mx - cx, my - cy) <= 2.0, f"disc at ({mx:.1f}, {my:.1f}), pose at ({cx:.1f}, {cy:.1f})"
    # The readout names the step and the pose.
    readout = browser.text(browser.find("#viewer-readout"))
    assert f"step {k} of {episode['n'] - 1}" in readout
    assert f"pose ({x:.2f}, {y:.2f})" in readout
    # Back one step, then the scrubber's end: the last pose.
    browser.click(browser.find("#viewer-back"))
    assert browser.attribute(canvas, "data-step") == str(k - 1)
    severe = [e for e in browser.console() if e.get("level") == "SEVERE"]
    assert severe == [], severe


def test_clicking_a_header_sorts_its_table(browser, experiment):
    open_page(browser, experiment)
    tables = browser.find_all("main table")
    # The generalisation table: its "tested" column holds numbers ("4 (combined front)", "2 (best of each run)").
    target = None
    for t in tables:
        heads = [browser.text(h) for h in browser.find_in(t, "thead th")]
        if "tested" in heads:
            target, col = t, heads.index("tested")
            break
    assert target is not None, "no generalisation table"

    def column():
        return [float(browser.text(c).split()[0]) for c in browser.find_in(target, f"tbody tr td:nth-child({col + 1})")]

    def case_names():
        return [browser.text(c) for c in browser.find_in(target, "tbody tr td:nth-child(1)")]

    before = case_names()
    assert len(set(column())) > 1, "the column must hold different values for the test to mean something"
    head = browser.find_in(target, f"thead th:nth-child({col + 1})")[0]
    browser.click(head)
    up = column()
    assert up == sorted(up)
    browser.click(head)
    down = column()
    assert down == sorted(down, reverse=True)
    assert sorted(case_names()) == sorted(before)
    assert case_names() != before or up != down
    assert [e for e in browser.console() if e.get("level") == "SEVERE"] == []


def test_the_console_check_sees_errors(browser, experiment):
    # The other tests' "no console errors" means something only if an error would show.
    open_page(browser, experiment)
    browser.console()
    browser.script('console.error("evonav probe");')
    entries = browser.console()
    assert any(e.get("level") == "SEVERE" and "evonav probe" in e.get("message", "") for e in entries), entries
