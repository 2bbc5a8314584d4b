"""Replays, the timeline and the HTML viewer (in a real headless Chromium)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from rescuebots.cli.main import main

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def test_a_gif_of_cart_has_the_sampled_frames_of_the_mission(tmp_path, capsys):
    out = tmp_path / "cart.gif"
    assert main(["replay", "cart", "--out", str(out), "--seed", "1"]) == 0
    steps = int(capsys.readouterr().out.split(": ")[1].split(" steps")[0])
    im = Image.open(out)
    assert im.n_frames == min(240, steps + 1)
    assert im.size[0] >= 400 and im.size[1] >= 400
    frames = []
    for k in (0, im.n_frames // 2, im.n_frames - 1):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB"), dtype=np.int16))
    assert np.abs(frames[0] - frames[1]).sum() > 0 and np.abs(frames[1] - frames[2]).sum() > 0
    assert not list(tmp_path.glob("*.part*"))


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed (.ci/run installs it)")
def test_an_mp4_is_written_with_ffmpeg(tmp_path):
    out = tmp_path / "smoke.mp4"
    assert main(["replay", "smoke-00", "--out", str(out)]) == 0
    assert out.read_bytes()[4:8] == b"ftyp"


def test_without_ffmpeg_mp4_is_refused_clearly(tmp_path):
    env = dict(os.environ, PATH=str(Path(sys.executable).parent))  # python only: no ffmpeg on this PATH
    p = subprocess.run([sys.executable, "-m", "rescuebots.cli.main", "replay", "cart", "--out", str(tmp_path / "x.mp4")],
                       capture_output=True, text=True, env=env)
    if shutil.which("ffmpeg", path=env["PATH"]):
        pytest.skip(reason="ffmpeg sits beside python here; cannot hide it")
    assert p.returncode == 2 and "needs ffmpeg" in p.stderr and p.stderr.count("\n") == 1
    assert not (tmp_path / "x.mp4").exists()


def test_the_timeline_figure(tmp_path):
    out = tmp_path / "t.png"
    assert main(["run", "cart", "--timeline", str(out)]) == 0
    im = Image.open(out)
    assert im.size[0] > 800 and im.size[1] > 400
    assert main(["run", "cart", "--timeline", str(tmp_path / "t.jpg")]) == 2


def test_importing_and_running_a_mission_does_not_import_matplotlib():
    code = ("import sys, rescuebots; from rescuebots.engine import run_mission, evaluate; from rescuebots.model import load_weights;"
            "from rescuebots.scenarios import load_named_scenario, load_suite;"
            "r = run_mission(load_named_scenario('cart'), load_weights('intuitive'), trace=True);"
            "evaluate(load_suite('smoke'), load_weights('intuitive'), trials=2);"
            "import rescuebots.optim.loop, rescuebots.store;"
            "bad = [m for m in sys.modules if m.startswith(('matplotlib', 'rescuebots.viz'))]; print(bad); sys.exit(1 if bad else 0)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (.ci/run installs it)")
def test_the_html_viewer_in_headless_chromium(tmp_path):
    from playwright.sync_api import sync_playwright

    page_file = tmp_path / "cart.html"
    assert main(["replay", "cart", "--out", str(page_file)]) == 0
    requests: list[str] = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=[
            "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync"])
        page = browser.new_page(viewport={"width": 1100, "height": 800})
        page.on("request", lambda r: requests.append(r.url))
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(page_file.as_uri())
        assert page.text_content("#stepnum") == "step 0"
        page.click("#play")
        page.wait_for_function("document.getElementById('stepnum').textContent !== 'step 0'", timeout=10000)
        page.click("#play")  # pause
        shown = page.text_content("#stepnum")
        assert int(shown.split()[1]) > 0
        page.click("#stepbtn")
        assert page.evaluate("window.viewer.frame()") >= 1
        x, y = page.evaluate("window.viewer.screenPos('robot', 0)")
        page.mouse.click(x, y)
        details = page.text_content("#details")
        assert details.startswith("robot pusher-1") and "state:" in details and "capacity: 3" in details and "last event:" in details
        px, py = page.evaluate("window.viewer.screenPos('part', 6)")
        page.mouse.click(px, py)
        assert page.text_content("#details").startswith("part bed") and "priority:" in page.text_content("#details")
        shot = tmp_path / "shot.png"
        page.screenshot(path=str(shot))
        browser.close()
    img = np.asarray(Image.open(shot).convert("L"), dtype=np.float64)
    assert img.std() > 10, "the screenshot is blank"
    assert not errors, errors
    assert requests == [page_file.as_uri()], requests  # the page itself, and nothing else
