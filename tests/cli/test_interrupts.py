"""Ctrl-C (SIGINT) and SIGTERM, sent for real to a real process: one line on stderr, exit 130 or
143, the store closed cleanly, and for a command writing a store, the command that resumes it,
which, run as printed, finishes the experiment with the results of an uninterrupted run."""

from __future__ import annotations

import json
import shlex
import shutil
import signal
import sqlite3
import subprocess
import sys

import pytest

from rescuebots.cli.main import main
from tests.helpers import kill_after_generations

#: The installed command (as a user runs it), else the module.
LAUNCH = [shutil.which("rescuebots")] if shutil.which("rescuebots") else [sys.executable, "-m", "rescuebots.cli.main"]
#: The reviewer's run: 50 generations of 4 weight sets on smoke, about 5 s of work after start-up.
OPTIMIZE = ["optimize", "--suite", "smoke", "--runs", "1", "--population", "4", "--max-generations", "50", "--trials", "1", "--json"]


def _stderr_lines(text: str) -> list[str]:
    """stderr without the first-run compilation notice (printed only on a cold engine cache)."""
    return [ln for ln in text.splitlines() if not ln.startswith(("compiling the mission engine", "compiled in"))]


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    """The result of the run, whole (in this process: no start-up to pay)."""
    import contextlib
    import io

    db = tmp_path_factory.mktemp("whole") / "whole.db"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main([*OPTIMIZE, "--store", str(db)]) == 0
    return json.loads(out.getvalue())


@pytest.mark.parametrize("sig, code, says", [(signal.SIGINT, 130, "interrupted;"), (signal.SIGTERM, 143, "interrupted (SIGTERM);")])
def test_an_interrupted_optimize_names_its_store_and_the_command_that_resumes_it(tmp_path, uninterrupted, sig, code, says):
    db = tmp_path / "S.db"
    proc = subprocess.Popen([*LAUNCH, *OPTIMIZE, "--store", str(db)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    kill_after_generations(proc, db, 1, timeout=120.0, sig=sig)
    err = _stderr_lines(proc.stderr.read())
    assert proc.returncode == code, err
    assert proc.stdout.read() == ""  # no result: the run did not finish
    assert len(err) == 1 and "Traceback" not in err[0], err
    line = err[0]
    assert line.startswith(f"rescuebots: {says}") and f"the store {db} keeps" in line
    resume = line.split("resume with: ", 1)[1]
    assert shlex.split(resume) == ["rescuebots", *OPTIMIZE, "--store", str(db), "--resume"]
    # closed cleanly: the write-ahead log folded back in, the file whole, the committed generations kept
    assert not db.with_name(db.name + "-wal").exists()
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    kept = con.execute("SELECT COUNT(*) FROM generations").fetchone()[0]
    con.close()
    assert 1 <= kept < 50
    again = subprocess.run([*LAUNCH, *shlex.split(resume)[1:]], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["runs"] == uninterrupted["runs"]  # the same generations, the same winner


@pytest.mark.parametrize("sig, code, says", [(signal.SIGINT, 130, "rescuebots: interrupted"), (signal.SIGTERM, 143, "rescuebots: interrupted (SIGTERM)")])
def test_a_command_writing_no_store_says_only_that_it_was_interrupted(sig, code, says):
    proc = subprocess.Popen([*LAUNCH, "evaluate", "--suite", "paper50", "--trials", "1000000"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    first = proc.stdout.readline()  # the first progress line: the work has begun (and stdout is a pipe)
    assert first.startswith("evaluating missions: 0/50,000,000"), first
    proc.send_signal(sig)
    proc.wait(timeout=60)
    assert proc.returncode == code
    assert _stderr_lines(proc.stderr.read()) == [says]


def test_an_interrupt_inside_a_store_write_is_still_an_interrupt(tmp_path, capsys, monkeypatch):
    """A signal landing just as the store commits turns into a store error on its way out (the
    rollback finds the transaction committed, and fails): it is still reported as the interrupt."""
    import rescuebots.cli.main as m
    from rescuebots.errors import RescueError
    from rescuebots.store import Store

    def commit_then_signal(self, *a, **k):  # noqa: ANN001, ANN002, ANN003
        m._received = signal.SIGTERM  # what the handler records, before it raises inside the commit
        raise RescueError("cannot be written (cannot rollback - no transaction is active)", source=str(self.path))

    monkeypatch.setattr(Store, "commit_generation", commit_then_signal)
    db = tmp_path / "S.db"
    assert main([*OPTIMIZE, "--store", str(db)]) == 143
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "interrupted (SIGTERM)" in err and f"--store {db} --resume" in err
