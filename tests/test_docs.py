"""The documentation site builds with no warning (broken links, unknown anchors and docstrings
that do not match their signatures fail it), from the repository's own mkdocs.yml."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_the_documentation_builds_strictly(tmp_path):
    if shutil.which("mkdocs") is None and subprocess.run([sys.executable, "-m", "mkdocs", "--version"],
                                                         capture_output=True).returncode != 0:
        pytest.skip("mkdocs is not installed (it comes with the test extra: pip install '.[test]')")
    if not (ROOT / "mkdocs.yml").exists():
        pytest.skip("not run from a checkout (no mkdocs.yml)")
    site = tmp_path / "site"
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)], cwd=ROOT,
                          capture_output=True, text=True, env=env, timeout=600)
    warnings = [ln for ln in done.stderr.splitlines() if "WARNING" in ln or "ERROR" in ln]
    assert done.returncode == 0, "\n".join(warnings) or done.stderr[-2000:]
    # the pages a reader needs are there, and the reference is generated from the docstrings
    for page in ("index.html", "model/index.html", "guide/reproduce/index.html", "howto/add-a-policy/index.html",
                 "reference/state/index.html", "paper-report/report/index.html"):
        assert (site / page).exists(), page
    assert "vprio" in (site / "reference/state/index.html").read_text()  # a field documented from the table


def test_the_readme_is_a_front_door():
    readme = (ROOT / "README.md").read_text()
    lines = readme.splitlines()
    assert len(lines) <= 150, len(lines)
    assert lines[2:6] == ["```bash",
                          "pip install . && rescuebots reproduce --preset quick --out report   # the main job: report/report.md",
                          "pip install '.[test]' && pytest                                    # the tests",
                          "```"]
    for target in [t.split(")")[0].split("#")[0] for t in readme.split("](")[1:]]:
        if target and not target.startswith("http"):
            assert (ROOT / target).exists(), target  # every link of the README reaches a file


def test_the_sites_home_page_is_the_readme():
    """docs/index.md is the README with its links made relative to docs/ (one text, two doors)."""
    readme = (ROOT / "README.md").read_text()
    home = (ROOT / "docs" / "index.md").read_text()
    expected = readme.replace("](docs/", "](").replace(
        "(`pip install '.[docs]' && mkdocs serve`, or read\nthe pages here)", "(`pip install '.[docs]' && mkdocs serve`)")
    assert home == expected, "docs/index.md has drifted from README.md: make it the README with links relative to docs/"
