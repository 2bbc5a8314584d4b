"""The optimisation driver end to end: improvement on smoke, the store, resume after SIGKILL,
a real local Dask cluster, and bad input."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from tests.helpers import kill_after_generations
from rescuebots.engine.api import evaluate, evaluate_packed
from rescuebots.engine.pack import pack
from rescuebots.store import Store
from rescuebots.optim.loop import optimize
from rescuebots.runs.runners import DaskRunner, LocalRunner
from rescuebots.scenarios.library import load_suite

SETTINGS = {"suite": "smoke", "conflicts": True, "optimizer": "ga", "runs": 2, "population": 8, "max_generations": 8,
            "trials": 2, "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1, "rel_tol": 0.01, "window": 3, "seed": 3}


def test_a_ga_run_improves_on_its_first_generation(tmp_path):
    """The GA's winner beats the median weight set of its first (random) generation on fresh trials.

    On ``cart``, whose task graph and heavy parts make the weights matter: on ``smoke`` the first
    generation's fresh scores spread by 3% and two noisy trials a weight set could not tell them
    apart (the winner and generation 0's luckiest set then differ by noise alone)."""
    suite = load_suite("cart")
    p = pack(list(suite.scenarios))
    st = Store(tmp_path / "s.db")
    res = optimize(dict(SETTINGS, suite="cart", runs=1, max_generations=12, population=12, trials=8), st, LocalRunner(p, True))
    run = st.runs()[0]
    rows = st.db.execute("SELECT weights FROM individuals WHERE run_id=? AND gen=0", (run["id"],)).fetchall()
    st.close()
    assert len(rows) == 12
    # compare on the same fresh trials
    W = np.array([json.loads(r[0]) for r in rows] + [res[0].best_weights])
    S = evaluate(p, W, trials=30, seed=12345).suite_scores.mean(axis=1)
    assert S[-1] < np.median(S[:-1]), S


def test_store_holds_settings_seeds_versions_generations_and_every_weight_set(tmp_path):
    p = pack(list(load_suite("smoke").scenarios))
    st = Store(tmp_path / "s.db")
    res = optimize(SETTINGS, st, LocalRunner(p, True))
    assert len(res) == 2 and res[0].seed != res[1].seed
    for r in st.runs():
        assert r["status"] == "finished" and r["versions"]["rescuebots"] and r["settings"]["population"] == 8
        gens = st.generations(r["id"])
        assert len(gens) == r["generations"] >= 3
        n = st.db.execute("SELECT COUNT(*) FROM individuals WHERE run_id=?", (r["id"],)).fetchone()[0]
        assert n == 8 * len(gens)
        # the stored score of a weight set is what the engine gives it on its generation's trials
        w, s, ts, g = st.db.execute("SELECT weights, score, trial_scores, gen FROM individuals WHERE run_id=? ORDER BY gen DESC LIMIT 1",
                                    (r["id"],)).fetchone()
        again = evaluate_packed(p, json.loads(w), trials=2, seed=r["seed"], conflicts=True, trial_offset=g * 2).suite_scores[0]
        assert again.tolist() == json.loads(ts) and again.mean() == s
    assert st.integrity() == "ok"
    # rerunning without --resume is refused; with it, nothing is recomputed
    with pytest.raises(Exception, match="already holds this experiment"):
        optimize(SETTINGS, st, LocalRunner(p, True))
    again = optimize(SETTINGS, st, LocalRunner(p, True), resume=True)
    assert [r.best_score for r in again] == [r.best_score for r in res]
    with pytest.raises(Exception, match="other settings \\(population\\)"):
        optimize(dict(SETTINGS, population=9), st, LocalRunner(p, True), resume=True)
    st.close()


def _cli(args, **kw):
    return subprocess.run([sys.executable, "-m", "rescuebots.cli.main", *args], capture_output=True, text=True, **kw)


def test_sigkill_mid_run_then_resume_gives_the_uninterrupted_result(tmp_path):
    args = ["optimize", "--suite", "paper50", "--population", "6", "--max-generations", "9", "--seed", "5", "--json"]
    whole = _cli([*args, "--store", str(tmp_path / "whole.db")])
    assert whole.returncode == 0, whole.stderr
    expect = json.loads(whole.stdout)
    db = tmp_path / "killed.db"
    proc = subprocess.Popen([sys.executable, "-m", "rescuebots.cli.main", *args, "--store", str(db)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill_after_generations(proc, db, 2)
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    kept = con.execute("SELECT COUNT(*) FROM generations").fetchone()[0]
    con.close()
    assert kept >= 2
    resumed = _cli([*args, "--store", str(db), "--resume"])
    assert resumed.returncode == 0, resumed.stderr
    got = json.loads(resumed.stdout)
    assert got["best_weights"] == expect["best_weights"] and got["best_score"] == expect["best_score"]
    assert [r["generations"] for r in got["runs"]] == [r["generations"] for r in expect["runs"]]


def test_a_real_local_dask_cluster_gives_results_identical_to_the_local_run(tmp_path):
    p = pack(list(load_suite("smoke").scenarios))
    local = optimize(dict(SETTINGS, runs=1), Store(tmp_path / "local.db"), LocalRunner(p, True))
    runner = DaskRunner(p, True, "local", chunk=3, n_workers=2)
    try:
        assert len(runner.client.scheduler_info()["workers"]) == 2
        remote = optimize(dict(SETTINGS, runs=1), Store(tmp_path / "dask.db"), runner)
    finally:
        runner.close()
    assert remote[0].best_weights == local[0].best_weights and remote[0].best_score == local[0].best_score
    a, b = Store(tmp_path / "local.db"), Store(tmp_path / "dask.db")
    q = "SELECT gen, idx, weights, score, trial_scores FROM individuals ORDER BY gen, idx"
    assert a.db.execute(q).fetchall() == b.db.execute(q).fetchall()


@pytest.mark.parametrize(
    "extra, expect",
    [
        (["--suite", "nope"], "nope: unknown suite"),
        (["--suite", "smoke", "--population", "1"], "--population"),
        (["--suite", "smoke", "--optimizer", "sgd"], "--optimizer: unknown optimizer"),
        (["--suite", "smoke", "--max-generations", "0"], "--max-generations"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_leaves_the_store_unharmed(tmp_path, capsys, extra, expect):
    db = tmp_path / "s.db"
    assert main(["optimize", "--suite", "smoke", "--population", "4", "--max-generations", "3", "--store", str(db), "--json"]) == 0
    capsys.readouterr()
    before = db.read_bytes()
    code = main(["optimize", *extra, "--store", str(db)])
    err = capsys.readouterr().err
    assert code == 2 and expect in err and err.count("\n") == 1
    assert db.read_bytes() == before
    assert Store(db).integrity() == "ok"


def test_a_file_that_is_not_a_store_is_refused_and_left_alone(tmp_path, capsys):
    f = tmp_path / "notes.txt"
    f.write_text("my notes")
    assert main(["optimize", "--suite", "smoke", "--store", str(f)]) == 2
    assert "is not a rescuebots store" in capsys.readouterr().err
    assert f.read_text() == "my notes"
    assert main(["runs", "list", "--store", str(tmp_path / "missing.db")]) == 2


def test_runs_commands(tmp_path, capsys):
    db = tmp_path / "s.db"
    assert main(["optimize", "--suite", "smoke", "--population", "4", "--max-generations", "3", "--optimizer", "random", "--store", str(db)]) == 0
    assert main(["runs", "list", "--store", str(db)]) == 0
    assert "random" in capsys.readouterr().out
    assert main(["runs", "show", "1", "--store", str(db), "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert shown["settings"]["optimizer"] == "random" and len(shown["generations_detail"]) == 3
    assert main(["runs", "export", "--store", str(db), "--out", str(tmp_path / "csv")]) == 0
    assert {p.name for p in (tmp_path / "csv").iterdir()} == {"experiments.csv", "suites.csv", "runs.csv", "generations.csv", "individuals.csv", "validations.csv",
                                                            "chunks.csv", "sessions.csv", ".rescuebots-output"}
    assert main(["runs", "show", "99", "--store", str(db)]) == 2
