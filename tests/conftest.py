"""Shared fixtures (the scenarios and checks several test modules share live in tests/helpers.py)."""

from __future__ import annotations

import os
from typing import Any

import pytest
from hypothesis import settings

# CI runs Hypothesis derandomised, so a red CI always reproduces; local runs explore afresh.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

from rescuebots.model.io import scenario_from_data
from tests.helpers import base_data

#: Runs before every other test: on a fresh machine it compiles the engine into the shared cache.
FIRST = "tests/cli/test_first_run.py::test_the_first_run_says_it_compiles_and_a_later_run_does_not"


def pytest_collection_modifyitems(session, config, items):  # noqa: ANN001, ARG001
    """Put the first-run test first (it pays for the session's one compilation of the engine)."""
    items.sort(key=lambda item: item.nodeid != FIRST)


@pytest.fixture
def make():
    """Build a validated scenario from base data with overrides."""

    def _make(**over: Any):
        return scenario_from_data(base_data(**over), "test")

    return _make


@pytest.fixture
def tmpfs(tmp_path):
    """Mount a small tmpfs of a given size and name: ``tmpfs("400k", "disk", "what goes untested")``.

    Skips (printing why) where mounting is not allowed; unmounts afterwards.
    """
    import subprocess

    mounted = []

    def _mount(size: str, name: str, untested: str):
        d = tmp_path / name
        d.mkdir()
        if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(d)], capture_output=True).returncode != 0:
            pytest.skip(reason=f"cannot mount a tmpfs here (needs root): {untested} untested on this machine")
        mounted.append(d)
        return d

    yield _mount
    for d in mounted:
        subprocess.run(["umount", "-l", str(d)], capture_output=True)
