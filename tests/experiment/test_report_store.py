"""A report is always of its own experiment and is built from the store alone."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys

import pytest

from rescuebots.cli.main import main
from rescuebots.experiment.reproduce.report import load_report_data
from rescuebots.store import Store
from tests.helpers import kill_after_generations

TINY = ("base: quick\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 1\npopulation: 4\nmax_generations: 2\n"
        "final_trials: 6\nchunk_trials: 3\n")


def files(folder):
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def two(tmp_path_factory):
    """One store, two experiments: the same preset with two seeds."""
    d = tmp_path_factory.mktemp("two")
    for seed in (7, 8):
        (d / f"p{seed}.yaml").write_text(TINY + f"seed: {seed}\n")
        assert main(["reproduce", "--preset", str(d / f"p{seed}.yaml"), "--store", str(d / "s.db"), "--out", str(d / f"r{seed}")]) == 0
    return d


def seed_in(report):
    return next(line for line in (report / "tables" / "settings.csv").read_text().splitlines() if line.startswith("seed,"))


def test_each_experiment_gets_its_own_report(two, capsys):
    assert seed_in(two / "r7") == "seed,7" and seed_in(two / "r8") == "seed,8"
    with Store(two / "s.db", readonly=True) as st:
        keys = list(st.experiments("reproduce"))
        assert len(keys) == 2
        assert {load_report_data(st, k).settings["seed"] for k in keys} == {7, 8}
    # re-running the first (finished) preset writes its own report, not the newest experiment's
    assert main(["reproduce", "--preset", str(two / "p7.yaml"), "--store", str(two / "s.db"), "--out", str(two / "again7")]) == 0
    assert seed_in(two / "again7") == "seed,7"
    assert files(two / "again7") == files(two / "r7")


def test_report_asks_which_experiment_when_there_are_several(two, capsys):
    capsys.readouterr()
    assert main(["report", "--store", str(two / "s.db"), "--out", str(two / "which")]) == 2
    err = capsys.readouterr().err
    assert "holds 2 reproductions" in err and "--experiment" in err and err.count("\n") == 1
    assert not (two / "which").exists()
    assert main(["runs", "list", "--store", str(two / "s.db")]) == 0
    out = capsys.readouterr().out
    with Store(two / "s.db", readonly=True) as st:
        keys = list(st.experiments("reproduce"))
    assert all(f"experiment {k}" in out for k in keys)
    k8 = next(k for k in keys if Store(two / "s.db", readonly=True).experiments("reproduce")[k]["seed"] == 8)
    assert main(["report", "--store", str(two / "s.db"), "--experiment", k8[:6], "--out", str(two / "chosen")]) == 0
    assert files(two / "chosen") == files(two / "r8")


def test_a_report_rebuilt_after_the_suite_files_are_gone_is_identical(tmp_path, capsys):
    suite = tmp_path / "mysuite"
    assert main(["scenarios", "export", "smoke", "--out", str(suite)]) == 0
    (tmp_path / "p.yaml").write_text(TINY + f"suite: {suite}\n")
    assert main(["reproduce", "--preset", str(tmp_path / "p.yaml"), "--store", str(tmp_path / "s.db"), "--out", str(tmp_path / "r1")]) == 0
    shutil.rmtree(suite)
    moved = tmp_path / "elsewhere"
    moved.mkdir()
    shutil.move(str(tmp_path / "s.db"), moved / "s.db")  # "another machine": only the store file travels
    assert main(["report", "--store", str(moved / "s.db"), "--out", str(tmp_path / "r2")]) == 0
    assert files(tmp_path / "r1") == files(tmp_path / "r2")
    with Store(moved / "s.db", readonly=True) as st:
        data = load_report_data(st)
    assert data.scenarios == {"train": ["smoke-00", "smoke-01", "smoke-02", "smoke-03"]}


def test_wall_time_survives_a_resume_and_the_report_says_so(tmp_path):
    preset = tmp_path / "mid.yaml"
    preset.write_text("base: quick\nsuite: paper50\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 2\npopulation: 6\n"
                      "max_generations: 6\nfinal_trials: 30\nchunk_trials: 10\n")
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "reproduce", "--preset", str(preset)]
    db = tmp_path / "k.db"
    proc = subprocess.Popen([*cmd, "--out", str(tmp_path / "r"), "--store", str(db)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill_after_generations(proc, db, 4)
    with Store(db, readonly=True) as st:
        key = next(iter(st.experiments("reproduce")))
        first = st.sessions(key)
    assert len(first) == 1 and first[0]["elapsed"] > 0, "the killed session's time was lost"
    again = subprocess.run([*cmd, "--out", str(tmp_path / "r"), "--store", str(db), "--resume"], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    with Store(db, readonly=True) as st:
        sessions = st.sessions(key)
        data = load_report_data(st)
    assert len(sessions) == 2 and sessions[0]["elapsed"] == pytest.approx(first[0]["elapsed"])
    assert data.wall_s == pytest.approx(sum(s["elapsed"] for s in sessions))
    text = (tmp_path / "r" / "report.md").read_text()
    assert "summed over 2 sessions (resumed 1 time)" in text
