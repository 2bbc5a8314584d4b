"""The paper's GA operator by operator, the stopping rule, and the other optimisers."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.optim.base import Termination
from rescuebots.optim.cmaes import CMAES
from rescuebots.optim.ga import PaperGA
from rescuebots.optim.random_search import RandomSearch


def test_initial_population_is_uniform_in_the_box():
    ga = PaperGA(seed=1, population=4000)
    pop = ga.ask()
    assert pop.shape == (4000, 7) and pop.min() >= -1 and pop.max() <= 1
    assert abs(pop.mean()) < 0.02 and abs(pop.var() - 1 / 3) < 0.02


def test_selection_probabilities_are_linear_by_rank():
    ga = PaperGA(seed=2)
    assert ga.selection_probabilities(5).tolist() == pytest.approx([5 / 15, 4 / 15, 3 / 15, 2 / 15, 1 / 15])
    ga.parents = np.arange(35, dtype=float).reshape(5, 7)
    counts = np.zeros(5)
    n = 30000
    for _ in range(n):
        a, b = ga.pick_parents()
        assert a != b
        counts[a] += 1
    # the first parent of each pair follows the linear law
    assert counts / n == pytest.approx([5 / 15, 4 / 15, 3 / 15, 2 / 15, 1 / 15], abs=0.01)


def test_crossover_takes_each_weight_from_either_parent_with_probability_half():
    ga = PaperGA(seed=3)
    a, b = np.zeros(7), np.ones(7)
    kids = np.array([ga.crossover(a, b) for _ in range(20000)])
    assert set(np.unique(kids)) == {0.0, 1.0}
    assert kids.mean(axis=0) == pytest.approx(np.full(7, 0.5), abs=0.015)


def test_mutation_changes_one_weight_with_probability_ten_percent():
    ga = PaperGA(seed=4)
    parent = np.full(7, 0.5)
    changed = np.array([(ga.mutate(parent) != parent).sum() for _ in range(20000)])
    assert set(np.unique(changed)) <= {0, 1}
    assert changed.mean() == pytest.approx(0.10, abs=0.007)
    g = PaperGA(seed=4, mutation="gaussian")
    kids = np.array([g.mutate(np.full(7, 0.99)) for _ in range(5000)])
    assert kids.max() <= 1.0 and kids.min() >= -1.0


def test_five_best_of_the_pool_are_kept_and_the_elite_survives():
    ga = PaperGA(seed=5, population=8, elitism=1)
    pop = ga.ask()
    scores = np.arange(8, 0, -1, dtype=float)  # the last is best
    ga.tell(scores)
    assert ga.parents.shape == (5, 7)
    assert np.array_equal(ga.parents[0], pop[7]) and ga.parent_scores.tolist() == [1, 2, 3, 4, 5]
    nxt = ga.ask()
    assert np.array_equal(nxt[0], pop[7])
    # the children are made of parents' genes (crossover), save at most one mutated gene each
    genes = ga.parents
    for kid in nxt[1:]:
        foreign = sum(not np.any(genes[:, k] == kid[k]) for k in range(7))
        assert foreign <= 1


def test_state_round_trip_continues_exactly():
    a = PaperGA(seed=6, population=6)
    b = PaperGA(seed=6, population=6)
    rng = np.random.default_rng(0)
    for g in range(4):
        a.ask()
        a.tell(rng.random(6))
    state = a.state()
    c = PaperGA(seed=99, population=6)
    c.load(state)
    assert np.array_equal(a.ask(), c.ask())
    # a fresh GA with the same seed, told the same scores, retraces the same path
    rng = np.random.default_rng(0)
    for g in range(4):
        b.ask()
        b.tell(rng.random(6))
    assert np.array_equal(b.ask(), a.ask())


def test_termination_by_the_paper_rule_and_by_the_cap():
    t = Termination(rel_tol=0.01, window=3, max_generations=50)
    for s in (1000.0, 900.0, 800.0):
        t.update(s)
        assert not t.done
    t.update(795.0)
    t.update(799.0)
    assert t.done and t.reason == "converged"  # 800, 795, 799: spread < 1%
    t2 = Termination(max_generations=2)
    t2.update(5.0)
    t2.update(1.0)
    assert t2.reason == "max_generations"
    assert "generation 2/2" in t2.progress()


@pytest.mark.parametrize("cls", [RandomSearch, CMAES])
def test_other_optimisers_speak_ask_tell_in_the_box(cls):
    opt = cls(seed=1, population=10)
    f = lambda W: ((W - 0.3) ** 2).sum(axis=1)  # noqa: E731
    told = []
    for _ in range(15):
        W = opt.ask()
        assert W.shape == (10, 7) and W.min() >= -1 and W.max() <= 1
        s = f(W)
        told.append(s)
        opt.tell(s)
    w, best = opt.best()
    # best() is the best point told, with its score
    assert best == min(t.min() for t in told) and np.isclose(f(np.asarray(w)[None, :])[0], best)
    # and later generations found better points than the first did (CMA-ES: by far, as it converges)
    assert best < told[0].min() * (0.25 if cls is CMAES else 1.0)
    st = opt.state()
    again = cls(seed=2, population=10)
    again.load(st)
    assert np.array_equal(again.ask(), opt.ask())
    # and the two continue alike
    again.tell(f(again.ask()))
    opt.tell(f(opt.ask()))
    assert np.array_equal(again.ask(), opt.ask())
