"""Take the README's screenshot of the HTML viewer (docs/viewer/paper50-03.png) in headless Chromium.

    python docs/viewer/screenshot.py [OUT.png]

It writes the viewer of paper50-03 (seed 0, trial 0, the default settings) with ``rescuebots
replay``, opens it in Debian's chromium (through Playwright), shows step 75 (just after a conflict
decision: robot allround-8 drops p2 for p0, with the call, bids and claims before it still fading),
selects allround-8 (its target p0 drawn as a diamond where it believes p0 lies, p2 kept in mind,
its beliefs in the detail pane) and saves the page.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

#: Where the screenshot goes by default (beside this script).
OUT = Path(__file__).with_name("paper50-03.png")
#: The step shown, and the robot selected.
STEP, ROBOT = 75, "allround-8"


def main(out: Path = OUT) -> Path:
    """Write the viewer, open it, take the screenshot; returns its path."""
    from playwright.sync_api import sync_playwright

    from rescuebots.cli.main import main as cli

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        raise SystemExit("needs Debian's chromium (apt-get install chromium)")
    with tempfile.TemporaryDirectory() as d:
        page_file = Path(d) / "paper50-03.html"
        if cli(["replay", "paper50-03", "--out", str(page_file)]) != 0:
            raise SystemExit("rescuebots replay failed")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium, headless=True, args=["--no-sandbox", "--disable-gpu"])
            page = browser.new_page(viewport={"width": 1240, "height": 980}, device_scale_factor=1)
            page.goto(page_file.as_uri())
            page.evaluate(f"window.viewer.show(window.viewer.steps().indexOf({STEP}))")
            index = _robot_index(ROBOT)
            page.evaluate(f"window.viewer.select('robot', {index})")
            page.screenshot(path=str(out), full_page=True)
            browser.close()
    return out


def _robot_index(robot_id: str) -> int:
    """The index of robot ``robot_id`` in paper50-03."""
    from rescuebots.scenarios.library import load_named_scenario

    return [r.id for r in load_named_scenario("paper50-03").robots].index(robot_id)


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
