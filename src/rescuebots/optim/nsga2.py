"""NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002) behind ask/tell, for two or more objectives.

Our own short implementation (no extra dependency), bounded to [-1, 1]^7, all objectives
minimised:

* generation 0: ``population`` weight sets uniform in the box;
* parents are chosen by binary tournament on (non-domination rank, then larger crowding distance);
* simulated binary crossover (``eta_c`` 15, probability 0.9, each weight swapped with probability
  1/2) and polynomial mutation (``eta_m`` 20, each weight with probability 1/7);
* survivors: the best ``population`` of parents and children by rank, then crowding distance.

With ``reevaluate=True`` (the robust setting, as for the GA) the parents keep no objective values
from an earlier generation: each generation is the ``population // 2`` survivors, scored again,
and as many children, and survivors are chosen from that generation alone.

:meth:`tell` takes objective values of shape (n, m). :meth:`front` is the current survivors'
first front. ``best()`` is the best first objective seen (mission time, for the loop).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.optim.base import HIGH, LOW, Tracked


def non_dominated_sort(F: np.ndarray) -> np.ndarray:
    """The non-domination rank of each row of ``F`` (n, m), minimising: 0 for the first front."""
    n = F.shape[0]
    le = (F[:, None, :] <= F[None, :, :]).all(axis=2)
    lt = (F[:, None, :] < F[None, :, :]).any(axis=2)
    dom = le & lt  # dom[i, j]: i dominates j
    count = dom.sum(axis=0)
    rank = np.full(n, -1, dtype=np.int64)
    r = 0
    current = np.flatnonzero(count == 0)
    while current.size:
        rank[current] = r
        count = count - dom[current].sum(axis=0)
        count[rank >= 0] = -1
        current = np.flatnonzero(count == 0)
        r += 1
    return rank


def crowding_distance(F: np.ndarray) -> np.ndarray:
    """Crowding distance of each row of ``F`` (n, m) within its set (boundary points infinite)."""
    n, m = F.shape
    d = np.zeros(n)
    if n <= 2:
        return np.full(n, np.inf)
    for k in range(m):
        order = np.argsort(F[:, k], kind="stable")
        span = F[order[-1], k] - F[order[0], k]
        d[order[0]] = d[order[-1]] = np.inf
        if span > 0:
            d[order[1:-1]] += (F[order[2:], k] - F[order[:-2], k]) / span
    return d


def dominates(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether objective vector ``a`` dominates ``b`` (no worse in all, better in one)."""
    return bool(np.all(a <= b) and np.any(a < b))


class NSGA2(Tracked):
    """NSGA-II with ``population`` weight sets per generation. See the module docstring."""

    def __init__(self, seed: int = 0, population: int = 20, n_objectives: int = 2, reevaluate: bool = False,
                 eta_c: float = 15.0, eta_m: float = 20.0, p_cross: float = 0.9) -> None:
        if population < 4:
            raise ValueError("NSGA-II needs population >= 4")
        super().__init__()
        self.population, self.n_objectives, self.reevaluate = population, n_objectives, reevaluate
        self.mu = population // 2 if reevaluate else population
        self.eta_c, self.eta_m, self.p_cross = eta_c, eta_m, p_cross
        self.rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
        self.parents = np.zeros((0, 7))
        self.parent_F = np.zeros((0, n_objectives))

    # ---- operators ----------------------------------------------------------------------------
    def _ranked(self) -> tuple[np.ndarray, np.ndarray]:
        rank = non_dominated_sort(self.parent_F)
        crowd = np.zeros(rank.size)
        for r in np.unique(rank):
            idx = np.flatnonzero(rank == r)
            crowd[idx] = crowding_distance(self.parent_F[idx])
        return rank, crowd

    def _tournament(self, rank: np.ndarray, crowd: np.ndarray) -> int:
        a, b = self.rng.integers(self.parents.shape[0], size=2)
        if rank[a] != rank[b]:
            return int(a if rank[a] < rank[b] else b)
        return int(a if crowd[a] >= crowd[b] else b)

    def _sbx(self, p1: np.ndarray, p2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c1, c2 = p1.copy(), p2.copy()
        if self.rng.random() < self.p_cross:
            u = self.rng.random(7)
            beta = np.where(u <= 0.5, (2 * u) ** (1 / (self.eta_c + 1)), (1 / (2 * (1 - u))) ** (1 / (self.eta_c + 1)))
            swap = self.rng.random(7) < 0.5
            a = 0.5 * ((1 + beta) * p1 + (1 - beta) * p2)
            b = 0.5 * ((1 - beta) * p1 + (1 + beta) * p2)
            c1, c2 = np.where(swap, b, a), np.where(swap, a, b)
        return np.clip(c1, LOW, HIGH), np.clip(c2, LOW, HIGH)

    def _mutate(self, x: np.ndarray) -> np.ndarray:
        x = x.copy()
        for k in np.flatnonzero(self.rng.random(7) < 1 / 7):
            u = self.rng.random()
            d1, d2 = (x[k] - LOW) / (HIGH - LOW), (HIGH - x[k]) / (HIGH - LOW)
            if u < 0.5:
                dq = (2 * u + (1 - 2 * u) * (1 - d1) ** (self.eta_m + 1)) ** (1 / (self.eta_m + 1)) - 1
            else:
                dq = 1 - (2 * (1 - u) + 2 * (u - 0.5) * (1 - d2) ** (self.eta_m + 1)) ** (1 / (self.eta_m + 1))
            x[k] = float(np.clip(x[k] + dq * (HIGH - LOW), LOW, HIGH))
        return x

    def _children(self, n: int) -> np.ndarray:
        rank, crowd = self._ranked()
        kids: list[np.ndarray] = []
        while len(kids) < n:
            c1, c2 = self._sbx(self.parents[self._tournament(rank, crowd)], self.parents[self._tournament(rank, crowd)])
            kids += [self._mutate(c1), self._mutate(c2)]
        return np.array(kids[:n])

    # ---- ask / tell ---------------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """The next generation's weight sets, shape (population, 7)."""
        if self.pending is None:
            if self.generation == 0:
                self.pending = self.rng.uniform(LOW, HIGH, size=(self.population, 7))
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
        if self.reevaluate:
            pool_w, pool_F = self.pending, F
        else:
            pool_w, pool_F = np.concatenate([self.parents, self.pending]), np.concatenate([self.parent_F, F])
        rank = non_dominated_sort(pool_F)
        keep: list[int] = []
        for r in range(int(rank.max()) + 1):
            idx = np.flatnonzero(rank == r)
            if len(keep) + idx.size <= self.mu:
                keep += idx.tolist()
                continue
            crowd = crowding_distance(pool_F[idx])
            order = np.argsort(-crowd, kind="stable")
            keep += idx[order[: self.mu - len(keep)]].tolist()
            break
        self.parents, self.parent_F = pool_w[keep], pool_F[keep]
        self._next_generation()

    def front(self) -> tuple[np.ndarray, np.ndarray]:
        """The survivors' first front: weights (k, 7) and objective values (k, m), by first objective."""
        if self.parents.shape[0] == 0:
            return np.zeros((0, 7)), np.zeros((0, self.n_objectives))
        first = np.flatnonzero(non_dominated_sort(self.parent_F) == 0)
        first = first[np.argsort(self.parent_F[first, 0], kind="stable")]
        return self.parents[first].copy(), self.parent_F[first].copy()

    def state(self) -> dict[str, Any]:
        """The full state, JSON-serialisable."""
        return self._base_state() | {"parents": self.parents.tolist(), "parent_F": self.parent_F.tolist(),
                                     "rng": self.rng.bit_generator.state}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""
        self._load_base(state)
        self.parents = np.array(state["parents"], dtype=np.float64).reshape(-1, 7)
        self.parent_F = np.array(state["parent_F"], dtype=np.float64).reshape(-1, self.n_objectives)
        self.rng.bit_generator.state = state["rng"]
