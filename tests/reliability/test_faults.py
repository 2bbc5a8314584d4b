"""Faults in long runs: a Dask worker killed mid-evaluation, a full disk, a read-only folder,
SIGKILL at a random moment, and memory over many missions."""

from __future__ import annotations

import json
import os
import random
import resource
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate
from rescuebots.engine.pack import pack
from rescuebots.model.weights import load_weights
from rescuebots.runs.runners import DaskRunner
from rescuebots.scenarios.library import load_suite


def test_a_dask_worker_killed_mid_evaluation_changes_nothing():
    p = pack(list(load_suite("paper50").scenarios))
    w = np.stack([load_weights("intuitive"), load_weights("paper-ga"), load_weights("paper-ga-nocr")])
    expect = evaluate(p, w, trials=30, seed=4).suite_scores
    runner = DaskRunner(p, True, "local", chunk=1, n_workers=2)
    try:
        pids = runner.client.run(os.getpid)
        victim = sorted(pids.values())[0]
        killer = threading.Timer(1.0, lambda: os.kill(victim, signal.SIGKILL))
        killer.start()
        got = np.concatenate([runner(w, trials=10, seed=4, trial_offset=o) for o in (0, 10, 20)], axis=1)
        killer.join()
        assert victim not in runner.client.run(os.getpid).values(), "the worker was not killed"
    finally:
        runner.close()
    assert np.array_equal(got, expect)


@pytest.fixture
def small_disk(tmpfs):
    return tmpfs("400k", "disk", "the full-disk and read-only cases are")


def test_a_full_disk_gives_a_clear_error_and_an_intact_store(small_disk):
    db = small_disk / "s.db"
    p = subprocess.run([sys.executable, "-m", "rescuebots.cli.main", "optimize", "--suite", "paper50", "--population", "30",
                        "--max-generations", "200", "--store", str(db)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 2, p.stderr[-500:]
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1
    assert "cannot be written" in p.stderr and "full" in p.stderr
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    gens = con.execute("SELECT COUNT(*) FROM generations").fetchone()[0]
    assert gens >= 1  # what was committed before the disk filled is kept
    con.close()


def test_a_read_only_output_folder_gives_a_clear_error_and_leaves_the_store_unharmed(small_disk, tmp_path, capsys):
    db = tmp_path / "s.db"
    preset = tmp_path / "tiny.yaml"
    preset.write_text("base: quick\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 1\npopulation: 4\nmax_generations: 2\n"
                      "final_trials: 4\nchunk_trials: 4\n")
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    code = main(["reproduce", "--preset", str(preset), "--out", str(small_disk / "report"), "--store", str(db)])
    err = capsys.readouterr().err
    assert code == 2 and "Read-only file system" in err and err.count("\n") == 1
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    con.close()
    # the experiment was stored whole: the report can be written elsewhere without simulating again
    assert main(["report", "--store", str(db), "--out", str(tmp_path / "report")]) == 0
    assert main(["replay", "cart", "--out", str(small_disk / "x.gif")]) == 2
    assert main(["run", "cart", "--trace", str(small_disk / "x.jsonl")]) == 2
    assert not list(small_disk.iterdir())


@pytest.mark.parametrize("seed", [1])
def test_sigkill_at_a_random_moment_then_resume(tmp_path, seed):
    rng = random.Random(seed)
    args = [sys.executable, "-m", "rescuebots.cli.main", "optimize", "--suite", "paper50", "--population", "6",
            "--max-generations", "6", "--runs", "2", "--seed", "2", "--json"]
    whole = subprocess.run([*args, "--store", str(tmp_path / "whole.db")], capture_output=True, text=True)
    expect = json.loads(whole.stdout)
    db = tmp_path / "k.db"
    proc = subprocess.Popen([*args, "--store", str(db)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.3, 4.0))
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if db.exists():
        con = sqlite3.connect(db)
        assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        con.close()
    again = subprocess.run([*args, "--store", str(db), "--resume"], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    got = json.loads(again.stdout)
    for key in ("best_score", "best_weights", "generations", "seed"):
        assert [r[key] for r in got["runs"]] == [r[key] for r in expect["runs"]], key


def rss_kib() -> int:
    return int(Path("/proc/self/statm").read_text().split()[1]) * (resource.getpagesize() // 1024)


def test_memory_stays_flat_over_many_missions():
    p = pack(list(load_suite("paper50").scenarios))
    w = load_weights("intuitive")
    evaluate(p, w, trials=40, seed=0)  # warm up
    base = rss_kib()
    for k in range(10):
        evaluate(p, w, trials=40, seed=k + 1)  # 20,000 missions in all
    assert rss_kib() < base * 1.10, (base, rss_kib())
