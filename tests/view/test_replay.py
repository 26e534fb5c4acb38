"""swarmhh-view on a short run: the page is self-contained and carries the run;
in headless Chromium it logs no script error, and between t = 5 s and t = 110 s
its robots move and its dirt map changes (pixel comparisons, tolerances below).
Skipped, saying why, only where Chromium is missing or cannot start."""
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SIM = os.environ.get("SWARMHH_SIM", str(ROOT / "build/release/sim_host/swarmhh-sim"))
VIEW = ROOT / "tools/swarmhh-view"
# The map canvas in a 1320 x 1080 window: 640 x 640 px from (9, 38) (the page's layout).
MAP_BOX = (12, 40, 646, 674)
CHANGED = 40           # a pixel changed when one of its channels moved by more than this (of 255)
ROBOTS_MOVED = 300     # robots layer: at least this many pixels changed (a robot disc is ~200 px)
DIRT_CHANGED = 500     # dirt layer: at least this many pixels changed (cleaned tracks over 105 s)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("view") / "run"
    subprocess.run([SIM, "--scenario", "obstacles", "--robots", "4", "--controller", "mab", "--seconds", "120",
                    "--seed", "2", "--quiet", "--replay-trace", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([str(VIEW), str(out)], check=True, stdout=subprocess.DEVNULL)
    return out


def test_the_page_is_self_contained_and_carries_the_run(run):
    html = (run / "replay.html").read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)  # no network, no CDN
    assert "<link" not in html and "@import" not in html
    data = json.loads(re.search(r'<script id="replay-data" type="application/json">(.*?)</script>', html, re.S)
                      .group(1).replace("<\\/", "</"))
    assert data["robots"] == 4 and len(data["poses"]) == 4 and all(len(p) >= 120 for p in data["poses"])
    assert data["trace"]["dirt"] and data["trace"]["obstacles"][0]["centres"]
    assert data["team"][-1][1] > 0
    assert len(data["heuristics"]) >= 2


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def browse(page, what, *extra):
    exe = chromium()
    if exe is None:
        pytest.skip("Chromium is not installed (Debian's chromium: tools/install_deps.sh installs it)")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1320,1080",
           "--user-data-dir=" + str(page.parent / "chromium-profile"), *extra, page.as_uri() + what]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        pytest.skip(f"Chromium could not start here (exit {p.returncode}): {p.stderr.strip()[-300:]}")
    return p


def shot(run, what, name):
    png = run / name
    browse(run / "replay.html", what, f"--screenshot={png}")
    from PIL import Image
    return Image.open(png).convert("RGB").crop(MAP_BOX)


def changed_pixels(a, b):
    pa, pb = a.load(), b.load()
    n = 0
    for y in range(a.size[1]):
        for x in range(a.size[0]):
            if max(abs(u - v) for u, v in zip(pa[x, y], pb[x, y])) > CHANGED:
                n += 1
    return n


def test_in_chromium_no_script_error_and_the_time_is_set(run):
    dom = browse(run / "replay.html", "#t=110&robot=2", "--dump-dom").stdout
    assert 'data-replay-errors="0"' in dom, re.search(r'data-replay-error-text="([^"]*)"', dom)
    assert 'data-replay-time="110.000"' in dom
    assert "robot 2</b> at 110.0 s" in dom


def test_in_chromium_robots_move_and_the_dirt_map_changes(run):
    r0, r1 = shot(run, "#t=5&only=robots", "robots_5.png"), shot(run, "#t=110&only=robots", "robots_110.png")
    d0, d1 = shot(run, "#t=5&only=dirt", "dirt_5.png"), shot(run, "#t=110&only=dirt", "dirt_110.png")
    assert changed_pixels(r0, r1) >= ROBOTS_MOVED
    assert changed_pixels(d0, d1) >= DIRT_CHANGED
    assert changed_pixels(d0, shot(run, "#t=5&only=dirt", "dirt_5_again.png")) == 0  # the same time draws the same
