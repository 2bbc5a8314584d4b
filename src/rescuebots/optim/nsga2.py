"""NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002) behind ask/tell, for two or more objectives:
pymoo's, bounded to [-1, 1]^7, all objectives minimised.

The field's library does the algorithm; this module only drives it generation by generation
(ask, score with the injected runner, tell, checkpoint), which pymoo's own loop cannot do across a
killed process with a store that must stay plain data. From pymoo (:mod:`pymoo.algorithms.moo.nsga2`,
its defaults):

* generation 0: ``population`` weight sets uniform in the box (``FloatRandomSampling``);
* mating: binary tournaments by domination, then larger crowding distance; simulated binary
  crossover (``SBX``, eta 15, probability 0.9) and polynomial mutation (``PM``, eta 20); children
  that duplicate a parent or each other are drawn again;
* survivors: the best by non-domination rank, then crowding distance (``RankAndCrowding``);
* one ``np.random.Generator`` (pymoo's ``random_state``, seeded with the run's seed) for all of it.

The loop, ours: without ``reevaluate`` (pymoo's own scheme) the ``population`` survivors keep their
objective values, ``population`` children are scored, and survivors are chosen from both. With
``reevaluate=True`` (the robust setting, as for the GA) the parents keep no objective values from an
earlier generation: each generation is the ``population // 2`` survivors, scored again, and as many
children, and survivors are chosen from that generation alone.

The state (:meth:`state`) is the survivors' weights, objective values, ranks and crowding distances
and the generator's state, as JSON: a store never holds a pickle. A run checkpointed by the earlier,
in-house NSGA-II (its state has no ``"pymoo"``) is refused on resume, not continued by another
algorithm.

:meth:`tell` takes objective values of shape (n, m). :meth:`front` is the current survivors'
first front. ``best()`` is the best first objective seen (mission time, for the loop).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rescuebots.optim.base import HIGH, LOW, Tracked


def non_dominated_sort(F: np.ndarray) -> np.ndarray:
    """The non-domination rank of each row of ``F`` (n, m), minimising: 0 for the first front (pymoo's sort)."""
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    F = np.asarray(F, dtype=np.float64)
    rank = np.full(F.shape[0], -1, dtype=np.int64)
    for k, front in enumerate(NonDominatedSorting().do(F)):
        rank[front] = k
    return rank


def crowding_distance(F: np.ndarray) -> np.ndarray:
    """Crowding distance of each row of ``F`` (n, m) within its set (boundary points infinite; pymoo's)."""
    from pymoo.operators.survival.rank_and_crowding.metrics import calc_crowding_distance

    F = np.asarray(F, dtype=np.float64)
    if F.shape[0] <= 2:
        return np.full(F.shape[0], np.inf)
    return np.asarray(calc_crowding_distance(F), dtype=np.float64)


def first_front(W: np.ndarray, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first front of weight sets ``W`` (n, 7) with objective values ``F`` (n, m): their rows,
    copied, in the order of the first objective."""
    if W.shape[0] == 0:
        return W.copy(), F.copy()
    first = np.flatnonzero(non_dominated_sort(F) == 0)
    first = first[np.argsort(F[first, 0], kind="stable")]
    return W[first].copy(), F[first].copy()


def survivors(state: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """The survivors' weights (n, 7) and objective values (n, m) in a stored :meth:`NSGA2.state`
    (the in-house NSGA-II's states have the same two fields)."""
    W = np.array(state["parents"], dtype=np.float64).reshape(-1, 7)
    return W, np.array(state["parent_F"], dtype=np.float64).reshape(W.shape[0], -1)


def dominates(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether objective vector ``a`` dominates ``b`` (no worse in all, better in one)."""
    return bool(np.all(a <= b) and np.any(a < b))


class NSGA2(Tracked):
    """pymoo's NSGA-II with ``population`` weight sets per generation. See the module docstring."""

    def __init__(self, seed: int = 0, population: int = 20, n_objectives: int = 2, reevaluate: bool = False) -> None:
        from pymoo.algorithms.moo.nsga2 import NSGA2 as Algorithm
        from pymoo.core.problem import Problem
        from pymoo.core.termination import NoTermination

        if population < 4:
            raise ValueError("NSGA-II needs population >= 4")
        super().__init__()
        self.population, self.n_objectives, self.reevaluate = population, n_objectives, reevaluate
        self.mu = population // 2 if reevaluate else population
        self.problem = Problem(n_var=7, n_obj=n_objectives, xl=LOW, xu=HIGH)
        self.algorithm = Algorithm(pop_size=self.mu, eliminate_duplicates=True)
        self.algorithm.setup(self.problem, termination=NoTermination(), seed=int(seed) % 2**63, verbose=False)
        self.parents = np.zeros((0, 7))
        self.parent_F = np.zeros((0, n_objectives))
        self._rank = np.zeros(0, dtype=np.int64)
        self._crowd = np.zeros(0)

    @property
    def rng(self) -> np.random.Generator:
        """pymoo's generator, which every operator draws from."""
        return self.algorithm.random_state

    def _population(self, X: np.ndarray, F: np.ndarray, rank: np.ndarray | None = None, crowd: np.ndarray | None = None) -> Any:
        """A pymoo population of evaluated, feasible individuals."""
        from pymoo.core.population import Population

        pop = Population.new(X=np.asarray(X, dtype=np.float64), F=np.asarray(F, dtype=np.float64))  # no constraints: CV 0, feasible
        if rank is not None:
            pop.set("rank", np.asarray(rank), "crowding", np.asarray(crowd))
        return pop

    def _children(self, n: int) -> np.ndarray:
        parents = self._population(self.parents, self.parent_F, self._rank, self._crowd)
        off = self.algorithm.mating.do(self.problem, parents, n, algorithm=self.algorithm, random_state=self.rng)
        X = np.asarray(off.get("X"), dtype=np.float64)
        if X.shape[0] < n:  # pymoo could not draw enough distinct children: the rest uniform in the box
            X = np.concatenate([X, self.rng.uniform(LOW, HIGH, size=(n - X.shape[0], 7))])
        return np.clip(X[:n], LOW, HIGH)

    # ---- ask / tell ---------------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """The next generation's weight sets, shape (population, 7)."""
        if self.pending is None:
            if self.generation == 0:
                pop = self.algorithm.initialization.do(self.problem, self.population, algorithm=self.algorithm, random_state=self.rng)
                self.pending = np.asarray(pop.get("X"), dtype=np.float64)
            elif self.reevaluate:
                self.pending = np.concatenate([self.parents, self._children(self.population - self.parents.shape[0])])
            else:
                self.pending = self._children(self.population)
        return self.pending.copy()

    def tell(self, F: np.ndarray) -> None:
        """Objective values of the asked generation, shape (population, n_objectives), all minimised."""
        F = np.asarray(F, dtype=np.float64)
        if F.ndim != 2 or F.shape[1] != self.n_objectives:
            raise ValueError(f"NSGA-II is told {self.n_objectives} objective values per weight set")
        self._told(F[:, 0])
        assert self.pending is not None
        if self.reevaluate or self.generation == 0:
            pool_w, pool_F = self.pending, F
        else:
            pool_w, pool_F = np.concatenate([self.parents, self.pending]), np.concatenate([self.parent_F, F])
        pool = self._population(pool_w, pool_F)
        keep = self.algorithm.survival.do(self.problem, pool, n_survive=min(self.mu, len(pool)), algorithm=self.algorithm,
                                          random_state=self.rng)
        self.parents = np.asarray(keep.get("X"), dtype=np.float64)
        self.parent_F = np.asarray(keep.get("F"), dtype=np.float64)
        self._rank = np.asarray(keep.get("rank"), dtype=np.int64)
        self._crowd = np.asarray(keep.get("crowding"), dtype=np.float64)
        self._next_generation()

    def front(self) -> tuple[np.ndarray, np.ndarray]:
        """The survivors' first front: weights (k, 7) and objective values (k, m), by first objective."""
        return first_front(self.parents, self.parent_F)

    def state(self) -> dict[str, Any]:
        """The full state, JSON-serialisable (crowding distances of boundary points as null)."""
        crowd = [None if not math.isfinite(c) else float(c) for c in self._crowd]
        return self._base_state() | {"pymoo": True, "parents": self.parents.tolist(), "parent_F": self.parent_F.tolist(),
                                     "rank": self._rank.tolist(), "crowding": crowd, "rng": self.rng.bit_generator.state}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`.

        Raises:
            ValueError: for a state of the earlier, in-house NSGA-II.
        """
        if not state.get("pymoo"):
            raise ValueError("this NSGA-II run was checkpointed by the earlier, in-house NSGA-II; pymoo's cannot continue it: "
                             "run it again into a new store")
        self._load_base(state)
        self.parents = np.array(state["parents"], dtype=np.float64).reshape(-1, 7)
        self.parent_F = np.array(state["parent_F"], dtype=np.float64).reshape(-1, self.n_objectives)
        self._rank = np.array(state["rank"], dtype=np.int64)
        self._crowd = np.array([np.inf if c is None else c for c in state["crowding"]], dtype=np.float64)
        self.rng.bit_generator.state = state["rng"]
