"""Optimisers compared over runs, end to end on a small preset: every optimiser's runs stored at one
budget, each run's winner and the intuitive weights scored on the same fresh trials (the engine's
missions), the run-level tests against their definitions, the equivalence test, a killed run
resumed to the same tables, and bad presets refused."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import pack
from rescuebots.experiment import stats
from rescuebots.experiment.optimizers.report import build_optimizers_report, front_summary, load_optimizers_data, optimizer_rows, run_outcomes
from rescuebots.experiment.optimizers.runner import (
    REFERENCE,
    front_part,
    is_finished,
    labels,
    last_front,
    optimizer_key,
    run_optimizers,
    winners,
)
from rescuebots.experiment.optimizers.spec import PRESETS, final_seed, front_seed, optimizer_settings, optimizers_settings
from rescuebots.optim.nsga2 import NSGA2, dominates
from rescuebots.runs.runners import LocalRunner
from rescuebots.model.weights import NAMED, as_vector
from rescuebots.scenarios.regimes import get_regime
from rescuebots.store import Store
from tests.helpers import check_killed_run_resumes, read_csv

TINY = dict(PRESETS["optimizers-quick"], optimizers=["ga", "random", "nsga2"], runs=2, preset="tiny")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("optimizers")
    st = Store(d / "s.db")
    key = run_optimizers(dict(TINY), st)
    path = build_optimizers_report(st, d / "report", key)
    return st, d, path, key


def test_every_optimiser_runs_at_one_budget_and_every_winner_is_scored_on_the_same_fresh_trials(tiny):
    st, _, _, key = tiny
    s = st.experiments("optimizers")[key]
    assert is_finished(st, key, s)
    budgets = set()
    for opt in s["optimizers"]:
        gs = optimizer_settings(s, opt)
        budgets.add((gs["population"], gs["max_generations"], gs["trials"], gs["validation_trials"], gs["rel_tol"], gs["reevaluate"]))
        runs = st.runs(optimizer_key(s, key, opt))
        assert [r["status"] for r in runs] == ["finished"] * TINY["runs"]
        assert all(r["generations"] == TINY["max_generations"] for r in runs)  # a fixed budget: no early stop
    assert len(budgets) == 1 and next(iter(budgets))[4] == 0.0
    # the final evaluations are the engine's missions of the winners on the final seed
    data = load_optimizers_data(st, key)
    _, train, test = optimizers_settings(dict(TINY))
    W = np.array([as_vector(NAMED[REFERENCE])] + winners(st, key, s, "ga"))
    ev = evaluate_packed(pack(get_regime(s["regime"]).apply_all(test)), W, conflicts=True, trials=s["test_trials"], seed=final_seed(s),
                         trial_offset=0)
    for i, label in enumerate([REFERENCE, "ga/0", "ga/1"]):
        assert np.array_equal(data.finals[label]["test"]["scores"], ev.scores[i]), label
    assert final_seed(s) not in {r["seed"] for opt in s["optimizers"] for r in st.runs(optimizer_key(s, key, opt))}


def test_every_nsga2_front_is_scored_again_on_fresh_common_trials(tiny):
    st, d, _, key = tiny
    s = st.experiments("optimizers")[key]
    data = load_optimizers_data(st, key)
    _, train, _ = optimizers_settings(dict(TINY))
    runner = LocalRunner(pack(get_regime(s["regime"]).apply_all(train)), True)
    seeds = {r["seed"] for opt in s["optimizers"] for r in st.runs(optimizer_key(s, key, opt))} | {final_seed(s)}
    assert front_seed(s) not in seeds
    for run in st.runs(optimizer_key(s, key, "nsga2")):
        state = st.last_generation(run["id"])["state"]
        # the front is the last survivors' first front, as pymoo's NSGA-II left them
        opt = NSGA2(population=s["population"], reevaluate=True)
        opt.load(state)
        W, F = opt.front()
        got_W, got_F = last_front(state)
        assert np.array_equal(W, got_W) and np.array_equal(F, got_F)
        assert not any(dominates(F[i], F[j]) for i in range(len(F)) for j in range(len(F)) if i != j)
        # each point scored again: the engine's missions on the fronts' own seed, the same trials for every run
        front = data.fronts[str(run["idx"])]
        again = runner.missions_and_messages(W, trials=s["front_trials"], seed=front_seed(s), trial_offset=0)
        assert np.array_equal(front["W"], W)
        assert np.array_equal(front["scores"], again[0]) and np.array_equal(front["messages"], again[4])
    ref = runner.missions_and_messages(as_vector(NAMED[REFERENCE])[None, :], trials=s["front_trials"], seed=front_seed(s), trial_offset=0)
    assert np.array_equal(data.fronts[REFERENCE]["scores"], ref[0])
    runner.close()
    # the summary: hypervolumes are pymoo's of the normalised fronts, and a one-point front trades nothing
    from pymoo.indicators.hv import HV

    fs = front_summary(data)
    span = np.where(fs["nadir"] > fs["ideal"], fs["nadir"] - fs["ideal"], 1.0)
    for r in fs["runs"]:
        assert r["hv"] == pytest.approx(HV(ref_point=np.array([1.1, 1.1]))((r["fresh"] - fs["ideal"]) / span))
        assert 0 <= r["hv"] <= 1.1**2 and (r["points"] > 1 or not r["trade"])
    assert fs["hv_loss"][0] == pytest.approx(np.mean([r["hv_train"] - r["hv"] for r in fs["runs"]]))
    rows = read_csv(d / "report" / "tables" / "fronts.csv")
    assert len(rows) == 1 + TINY["runs"] and "NSGA-II's fronts, scored again" in (d / "report" / "report.md").read_text()
    assert (d / "report" / "figures" / "fronts.png").stat().st_size > 0


def test_a_comparison_is_unfinished_until_every_front_is_scored(tiny, tmp_path):
    import sqlite3

    st, d, _, key = tiny
    copy = tmp_path / "c.db"
    with sqlite3.connect(copy) as dst:
        st.db.backup(dst)
    c = Store(copy)
    s = c.experiments("optimizers")[key]
    before = c.chunks(key, front_part("1"))
    c.db.execute("DELETE FROM chunks WHERE experiment=? AND part=? AND chunk=?", (key, front_part("1"), len(before) - 1))
    c.db.commit()
    assert not is_finished(c, key, s)
    with pytest.raises(Exception, match="front"):
        load_optimizers_data(c, key)
    run_optimizers(dict(TINY), c, resume=True)  # puts back only what is missing, identically
    assert is_finished(c, key, s)
    assert [x["scores"] for x in c.chunks(key, front_part("1"))] == [x["scores"] for x in before]
    c.close()


def test_the_run_level_tests_are_their_definitions(tiny):
    st, d, path, key = tiny
    data = load_optimizers_data(st, key)
    for suite in ("train", "test"):
        out = run_outcomes(data, suite)
        assert [o["label"] for o in out] == labels(data.settings)[1:]
        ref = data.finals[REFERENCE][suite]["scores"]
        for o in out:
            dd = data.finals[o["label"]][suite]["scores"] - ref
            assert o["mean_diff"] == pytest.approx(dd.sum(axis=1).mean())
            assert o["share"] == pytest.approx(o["mean_diff"] / ref.sum(axis=1).mean())
        assert np.allclose([o["p_holm"] for o in out], stats.holm([o["p"] for o in out]))
        rows = optimizer_rows(data, out, suite)
        ref_S = ref.sum(axis=1).mean()
        for r in rows:
            x = np.array([o["share"] for o in out if o["optimizer"] == r["optimizer"]])
            assert r["median"] == pytest.approx(np.median(x))
            assert r["S"][0] == pytest.approx(np.mean([o["mean_diff"] for o in out if o["optimizer"] == r["optimizer"]]))
            assert r["share"][0] == pytest.approx(r["S"][0] / ref_S)
            lo, hi = r["S"][1:]
            assert r["call"] == ("better" if hi < 0 else "worse" if lo > 0 else "no difference")
            assert not (r["equivalent"] and r["call"] != "no difference")
        assert np.allclose([r["p_holm"] for r in rows], stats.holm([stats.signed_rank(r["shares"])["p"] for r in rows]))
    header, *body = read_csv(d / "report" / "tables" / "runs.csv")
    assert len(body) == len(TINY["optimizers"]) * TINY["runs"]
    text = path.read_text()
    assert "Regime **extended**" in text and "The unit is the run" in text


def test_the_equivalence_test_holds_inside_the_margin_and_not_outside():
    rng = np.random.default_rng(4)
    near = rng.normal(0.001, 0.004, 20)
    assert stats.tost(near, 0.02)["equivalent"] == 1.0
    far = rng.normal(0.03, 0.004, 20)
    assert stats.tost(far, 0.02)["equivalent"] == 0.0
    wide = rng.normal(0.0, 0.05, 5)  # centred, but too noisy to show
    assert stats.tost(wide, 0.02)["equivalent"] == 0.0
    r = stats.tost(near, 0.02)
    assert r["low"] > -0.02 and r["high"] < 0.02 and r["p"] < 0.05


def test_the_optimisers_are_told_apart_when_their_runs_differ():
    a, b, c = np.arange(8.0), np.arange(8.0) + 20, np.arange(8.0) + 0.5
    got = stats.between_groups([a, b, c])
    assert got["kruskal_p"] < 0.01
    pairs = {(i, j): (p, adj, rb) for i, j, p, adj, rb in got["pairs"]}
    assert pairs[(0, 1)][1] < 0.05 and pairs[(0, 1)][2] == -1.0
    assert pairs[(0, 2)][1] > 0.05
    assert stats.between_groups([np.ones(3), np.ones(3)])["kruskal_p"] == 1.0


def test_bad_presets_are_refused_before_anything_is_written(tmp_path, capsys):
    assert main(["optimizers", "--preset", "huge", "--out", str(tmp_path / "r")]) == 2
    assert "unknown preset" in capsys.readouterr().err
    f = tmp_path / "p.yaml"
    for text, said in (("optimizers: [ga, hill]\n", "optimizers: must be a list of optimisers"),
                       ("optimizers: [ga, ga]\n", "optimizers: lists an optimiser twice"),
                       ("runs: 1\n", "runs: must be a whole number from 2"),
                       ("population: 5\n", "population: must be a whole number from 6"),
                       ("margin: 0\n", "margin: must be a share above 0"),
                       ("front_trials: -1\n", "front_trials: must be a whole number from 0"),
                       ("suite: test50b\n", "suite: test50b is a held-out suite"),
                       ("test_suites: [smoke]\n", "test_suites: smoke is the training suite itself"),
                       ("objective: q90\n", "objective: unknown key")):
        f.write_text(text)
        assert main(["optimizers", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
        err = capsys.readouterr().err
        assert said in err and "p.yaml" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert not list(tmp_path.glob("r*"))


def test_a_killed_comparison_of_optimisers_resumes_to_the_same_tables(tmp_path):
    preset = tmp_path / "mid.yaml"
    preset.write_text("base: optimizers-quick\nsuite: paper50\noptimizers: [ga, random]\nruns: 2\nmax_generations: 2\n")
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "optimizers", "--preset", str(preset)]
    check_killed_run_resumes(cmd, tmp_path, "generations", 3, 2 * 2 * 2, ["tables/runs.csv", "tables/optimizers-test.csv"])
