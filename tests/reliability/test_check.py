"""The shipped determinism checker: every check passes on a small mission."""

from __future__ import annotations

import re

import pytest

from rescuebots.cli.main import main
from rescuebots.engine.check import check
from rescuebots.model.weights import load_weights


def test_every_determinism_check_passes_on_smoke():
    res = check(["smoke-01"], load_weights("paper-ga"), seed=9, dask=True)
    names = {r.check for r in res}
    assert {"repeat", "stepped, 37 steps at a time", "every spatial grid one cell", "batch composition", "one vs two threads", "worker process (fork)", "worker process (spawn)",
            "PYTHONHASHSEED=0", "PYTHONHASHSEED=12345", "plain Python (NUMBA_DISABLE_JIT=1)", "local Dask cluster"} <= names
    failed = [r for r in res if not r.passed]
    assert not failed, failed


def test_check_command(capsys):
    assert main(["check", "smoke-00", "--no-python"]) == 0
    out = capsys.readouterr().out
    assert "0 failed" in out and "FAIL" not in out
    rows = [ln for ln in out.splitlines() if ln.startswith("pass")]
    assert rows and all(re.fullmatch(r"[0-9a-f]{16}", ln.split()[-1]) for ln in rows), rows  # a digest in every row
    assert main(["check", "nope"]) == 2


@pytest.mark.parametrize("alloc", ["auction", "cbba", "oracle"])
def test_every_determinism_check_passes_for_each_baseline_policy(alloc):
    res = check(["smoke-00"], load_weights("intuitive"), seed=4, allocator=alloc)
    assert "plain Python (NUMBA_DISABLE_JIT=1)" in {r.check for r in res}
    failed = [r for r in res if not r.passed]
    assert not failed, failed
