"""Robust optimisation: re-evaluated parents, the validated winner, the objectives, and NSGA-II."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rescuebots.engine.pack import pack
from rescuebots.optim.ga import PaperGA
from rescuebots.optim.loop import optimize, run_seed, validation_seed
from rescuebots.optim.nsga2 import NSGA2, crowding_distance, dominates, non_dominated_sort
from rescuebots.optim.objectives import fitness, objective_matrix
from rescuebots.runs.runners import LocalRunner
from rescuebots.scenarios.library import load_suite
from rescuebots.store import Store

BASE = {"suite": "synthetic", "conflicts": True, "optimizer": "ga", "runs": 1, "population": 10, "max_generations": 6,
        "trials": 3, "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1, "rel_tol": 0.0, "window": 3, "seed": 11}


def _noisy(W: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    return 100.0 + 10.0 * W.sum(axis=1) + rng.normal(0.0, 30.0, W.shape[0])


def _score_runs(ga: PaperGA, generations: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    told = []
    for _ in range(generations):
        W = ga.ask()
        s = _noisy(W, rng)
        ga.tell(s)
        told.append((W, s))
    return told


def test_reevaluated_parents_never_carry_a_score_from_an_earlier_generation():
    ga = PaperGA(seed=1, population=10, reevaluate=True)
    rng = np.random.default_rng(2)
    for g in range(12):
        W = ga.ask()
        if g:
            assert W.shape == (10, 7)
            # the parents are asked again, first, then five children
            assert np.array_equal(W[:5], ga.parents)
        s = _noisy(W, rng)
        ga.tell(s)
        # every parent's score is the score it drew in this generation, for this very weight set
        for w, ps in zip(ga.parents, ga.parent_scores):
            rows = np.flatnonzero((W == w).all(axis=1))
            assert rows.size and ps in s[rows]
    # the paper's GA, by contrast, keeps old lucky scores: the same check fails for it
    paper = PaperGA(seed=1, population=10)
    told = _score_runs(paper, 12, 2)
    W, s = told[-1]
    carried = [ps for ps in paper.parent_scores if ps not in s]
    assert carried, "the paper's GA kept no earlier score: this test could not tell the two apart"


class _SeedRunner:
    """Scores built so that training and validation disagree: the validation batch ranks weight sets
    in the reverse order of the training trials. It records every call."""

    def __init__(self, validation: int) -> None:
        self.validation, self.calls = validation, []

    def __call__(self, W, *, trials, seed, trial_offset):  # noqa: ANN001, ANN204
        self.calls.append((W.shape[0], trials, seed, trial_offset))
        train = 1000.0 + 100.0 * W.sum(axis=1)
        base = 3000.0 - train if seed == self.validation else train
        return np.repeat(base[:, None], trials, axis=1).astype(np.int64) + np.arange(trials)[None, :]


def test_the_validation_winner_differs_from_the_training_winner_on_a_case_built_for_it(tmp_path):
    settings = dict(BASE, reevaluate=True, validation_trials=4)
    runner = _SeedRunner(validation_seed(settings["seed"]))
    st = Store(tmp_path / "v.db")
    res = optimize(settings, st, runner)[0]
    run = st.runs()[0]
    vals = st.validations(run["id"])
    assert [v["gen"] for v in vals] == list(range(run["generations"]))
    # the training winner: the best training score of the run (what the paper's GA reports)
    w_train = json.loads(st.db.execute("SELECT weights FROM individuals WHERE run_id=? ORDER BY score, gen LIMIT 1",
                                       (run["id"],)).fetchone()[0])
    best_val = min(vals, key=lambda v: (v["score"], v["gen"]))
    assert res.best_weights == best_val["weights"] and res.best_score == best_val["score"]
    # the GA improved on its training trials, so the first champion is the worst there: the
    # reversed validation batch picks it
    assert vals[-1]["weights"] == w_train and vals[0]["weights"] != w_train
    assert res.best_weights == vals[0]["weights"] and res.best_weights != w_train
    # every validation is the same batch (common random numbers), never a training seed or trial
    val_calls = [c for c in runner.calls if c[2] == validation_seed(settings["seed"])]
    assert len(val_calls) == run["generations"] and {c[:2] for c in val_calls} == {(1, 4)} and {c[3] for c in val_calls} == {0}
    assert validation_seed(settings["seed"]) not in {run_seed(settings["seed"], k) for k in range(1000)}
    st.close()


def test_without_validation_the_winner_is_the_best_training_score(tmp_path):
    runner = _SeedRunner(validation_seed(BASE["seed"]))
    st = Store(tmp_path / "t.db")
    res = optimize(dict(BASE), st, runner)[0]
    best = st.db.execute("SELECT MIN(score) FROM individuals").fetchone()[0]
    assert res.best_score == best and st.validations(st.runs()[0]["id"]) == []
    assert all(c[2] != validation_seed(BASE["seed"]) for c in runner.calls)
    st.close()


def test_the_q90_and_robust_objectives_are_what_they_say(tmp_path):
    S = np.array([[10, 20, 30, 40, 1000], [50, 50, 50, 50, 50]])
    assert fitness(S, "mean").tolist() == [220.0, 50.0]
    assert fitness(S, "q90").tolist() == pytest.approx([np.quantile(S[0], 0.9), 50.0])
    assert fitness(S, "q90")[0] > fitness(S, "q90")[1]  # the heavy tail is what q90 fears
    # the robust ones: the median and the trimmed mean (a fifth of the trials off each end) ignore the tail
    assert fitness(S, "median").tolist() == [30.0, 50.0]
    assert fitness(S, "trimmed").tolist() == [30.0, 50.0]  # 20, 30, 40 of the five: 1000 and 10 left out
    assert fitness(np.arange(10.0)[None, :], "trimmed").tolist() == [4.5]  # 2..7 of 0..9
    with pytest.raises(ValueError):
        fitness(S, "mode")
    p = pack(list(load_suite("smoke").scenarios))
    st = Store(tmp_path / "q.db")
    optimize(dict(BASE, suite="smoke", objective="q90", max_generations=2, trials=5, population=4), st, LocalRunner(p, True))
    for score, ts in st.db.execute("SELECT score, trial_scores FROM individuals"):
        assert score == pytest.approx(np.quantile(json.loads(ts), 0.9))
    st.close()


def test_non_dominated_sort_and_crowding_match_brute_force():
    rng = np.random.default_rng(5)
    F = rng.integers(0, 6, size=(60, 2)).astype(float)
    rank = non_dominated_sort(F)
    for i in range(60):
        # a point's rank is one more than the highest rank of the points that dominate it
        doms = [rank[j] for j in range(60) if dominates(F[j], F[i])]
        assert rank[i] == (max(doms) + 1 if doms else 0)
    d = crowding_distance(np.array([[0.0, 4.0], [1.0, 2.0], [2.0, 1.0], [4.0, 0.0]]))
    # Deb's sum over the objectives of the neighbours' normalised gap, divided by the objectives
    # (pymoo's convention; the order, which is all that selection uses, is the same)
    assert np.isinf(d[0]) and np.isinf(d[3]) and d[1] == pytest.approx((2 / 4 + 3 / 4) / 2) and d[2] == pytest.approx((3 / 4 + 2 / 4) / 2)


def _zdt1(W: np.ndarray) -> np.ndarray:
    x = (W + 1) / 2
    g = 1 + 9 * x[:, 1:].mean(axis=1)
    return np.stack([x[:, 0], g * (1 - np.sqrt(x[:, 0] / g))], axis=1)


@pytest.mark.parametrize("reevaluate", [False, True])
def test_nsga2_front_is_non_dominated_and_approaches_the_true_front(reevaluate):
    opt = NSGA2(seed=3, population=40, reevaluate=reevaluate)
    for _ in range(60):
        opt.tell(_zdt1(opt.ask()))
    W, F = opt.front()
    assert len(W) >= 5
    assert not any(dominates(F[i], F[j]) for i in range(len(F)) for j in range(len(F)) if i != j)
    assert np.array_equal(F, _zdt1(W))
    # ZDT1's true front has g = 1; sixty generations come close, which random weight sets do not
    g = 1 + 9 * ((W[:, 1:] + 1) / 2).mean(axis=1)
    rand = np.random.default_rng(0).uniform(-1, 1, (2400, 7))
    assert g.mean() < 2.0 < (1 + 9 * ((rand[:, 1:] + 1) / 2).mean(axis=1)).min()


def test_nsga2_on_the_engine_reports_a_non_dominated_front_of_time_and_messages(tmp_path):
    p = pack(list(load_suite("smoke").scenarios))
    runner = LocalRunner(p, True)
    st = Store(tmp_path / "n.db")
    settings = dict(BASE, suite="smoke", optimizer="nsga2", population=8, max_generations=3, trials=2, reevaluate=True)
    optimize(settings, st, runner)
    run = st.runs()[0]
    state = st.last_generation(run["id"])["state"]
    opt = NSGA2(population=8, reevaluate=True)
    opt.load(state)
    W, F = opt.front()
    assert len(W) >= 1 and not any(dominates(F[i], F[j]) for i in range(len(F)) for j in range(len(F)) if i != j)
    # the objectives are what the engine gives: mean S and messages per mission on the last trials
    again = objective_matrix(runner.missions_and_messages(W, trials=2, seed=run["seed"], trial_offset=2 * (run["generations"] - 1)),
                             ["time", "messages"])
    survivors_last = [tuple(w) for w in json.loads(json.dumps(W.tolist()))]
    last_gen = [tuple(json.loads(w)) for (w,) in st.db.execute("SELECT weights FROM individuals WHERE run_id=? AND gen=?",
                                                                 (run["id"], run["generations"] - 1))]
    assert set(survivors_last) <= set(last_gen)  # re-evaluated: every survivor was scored in the last generation
    assert np.allclose(again, F)
    st.close()


@pytest.mark.parametrize("reevaluate", [False, True])
def test_nsga2_checkpointed_as_json_continues_exactly(reevaluate):
    """pymoo's NSGA-II, stopped after any generation and rebuilt from its JSON state, asks and
    keeps what the uninterrupted one does."""
    whole = NSGA2(seed=9, population=12, reevaluate=reevaluate)
    for _ in range(8):
        whole.tell(_zdt1(whole.ask()))
    part = NSGA2(seed=9, population=12, reevaluate=reevaluate)
    for g in range(8):
        if g in (3, 5):
            state = json.loads(json.dumps(part.state()))  # what the store keeps: plain JSON, never a pickle
            part = NSGA2(seed=0, population=12, reevaluate=reevaluate)
            part.load(state)
        part.tell(_zdt1(part.ask()))
    assert np.array_equal(part.parents, whole.parents) and np.array_equal(part.parent_F, whole.parent_F)
    assert np.array_equal(part.ask(), whole.ask())


def test_a_run_of_the_earlier_nsga2_is_refused_on_resume_in_one_line(tmp_path):
    from rescuebots.errors import RescueError
    from rescuebots.runs.kinds import open_experiment

    st = Store(tmp_path / "old.db")
    settings = dict(BASE, optimizer="nsga2", population=6, max_generations=3, trials=1)
    runner = lambda W, **k: np.zeros((W.shape[0], 1))  # noqa: E731 - never called: the run is refused first
    k = open_experiment(st, settings, False, "optimize")
    run = st.run(k, 0, run_seed(settings["seed"], 0))
    old_state = {"generation": 1, "pending": None, "best_w": [0.0] * 7, "best_s": 1.0, "parents": [[0.0] * 7] * 6,
                 "parent_F": [[1.0, 1.0]] * 6, "rng": np.random.default_rng(0).bit_generator.state}  # the in-house one's shape
    st.commit_generation(run["id"], 0, np.zeros((6, 7)), np.ones(6), np.ones((6, 1)), old_state, [1.0], 0.1)
    with pytest.raises(RescueError, match="in-house") as e:
        optimize(settings, st, runner, resume=True)
    assert len(str(e.value).splitlines()) == 1
    st.close()
