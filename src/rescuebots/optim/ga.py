"""The paper's genetic algorithm (section 4.1; MODEL.md section 12) as ask/tell.

* Generation 0: ``population`` weight sets drawn uniformly in [-1, 1]^7.
* After each generation, the ``n_parents`` (5) best of the pool (the previous parents and the
  generation just scored) are kept as candidate parents.
* Each child takes two distinct parents, each drawn with a linear probability by rank (the best
  of five with weight 5, the worst with 1: probabilities 5/15, 4/15, ... 1/15).
* Uniform crossover: each weight from either parent with probability 1/2.
* With probability ``mutation_rate`` (10%) one weight, chosen uniformly, mutates:
  ``"uniform"`` redraws it in [-1, 1] (the default), ``"gaussian"`` adds N(0, ``mutation_sd``)
  and clips to [-1, 1].
* ``elitism`` best parents (default 1) enter the next generation unchanged and are scored again.

Ours (the paper is silent): population 20, elitism 1, the uniform mutation, a cap of 30
generations (:class:`~rescuebots.optim.base.Termination`). One ``np.random.Generator`` built from
``SeedSequence(seed)`` drives it all.

Robust variant (not the paper's; ``reevaluate=True``): the parents are not kept with the scores
they once drew. Each generation after the first is the ``n_parents`` parents, scored again on the
generation's trials, and ``population - n_parents`` children; the next parents are the best of
that generation alone. So no score survives from an earlier generation, the budget per generation
stays ``population`` weight sets, and elitism is implied (a parent is replaced only by a weight
set that scores better on the same trials).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.optim.base import HIGH, LOW, Tracked


class PaperGA(Tracked):
    """The paper's GA. See the module docstring for the operators."""

    def __init__(
        self,
        seed: int = 0,
        population: int = 20,
        n_parents: int = 5,
        mutation_rate: float = 0.1,
        mutation: str = "uniform",
        mutation_sd: float = 0.2,
        elitism: int = 1,
        reevaluate: bool = False,
    ) -> None:
        if population < 2 or n_parents < 2 or not 0 <= elitism <= min(n_parents, population):
            raise ValueError("need population >= 2, n_parents >= 2 and 0 <= elitism <= n_parents")
        if mutation not in ("uniform", "gaussian"):
            raise ValueError("mutation is 'uniform' or 'gaussian'")
        if reevaluate and population <= n_parents:
            raise ValueError("re-evaluating parents needs population > n_parents (room for children)")
        super().__init__()
        self.population, self.n_parents, self.elitism, self.reevaluate = population, n_parents, elitism, reevaluate
        self.mutation_rate, self.mutation, self.mutation_sd = mutation_rate, mutation, mutation_sd
        self.rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
        self.parents = np.zeros((0, 7))
        self.parent_scores = np.zeros(0)

    # ---- operators ----------------------------------------------------------------------------
    def selection_probabilities(self, n: int) -> np.ndarray:
        """Linear probabilities by rank for ``n`` ranked parents (best first)."""
        w = np.arange(n, 0, -1, dtype=np.float64)
        return w / w.sum()

    def pick_parents(self) -> tuple[int, int]:
        """Two distinct parent indices, drawn with :meth:`selection_probabilities`."""
        n = self.parents.shape[0]
        a, b = self.rng.choice(n, size=2, replace=False, p=self.selection_probabilities(n))
        return int(a), int(b)

    def crossover(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Uniform crossover: each weight from ``a`` or ``b`` with probability 1/2."""
        mask = self.rng.random(7) < 0.5
        return np.where(mask, a, b)

    def mutate(self, child: np.ndarray) -> np.ndarray:
        """With probability ``mutation_rate``, one weight mutates."""
        child = child.copy()
        if self.rng.random() < self.mutation_rate:
            k = int(self.rng.integers(7))
            if self.mutation == "uniform":
                child[k] = self.rng.uniform(LOW, HIGH)
            else:
                child[k] = float(np.clip(child[k] + self.rng.normal(0.0, self.mutation_sd), LOW, HIGH))
        return child

    # ---- ask / tell ---------------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """The next generation's weight sets, shape (population, 7)."""
        if self.pending is None:
            if self.generation == 0:
                self.pending = self.rng.uniform(LOW, HIGH, size=(self.population, 7))
            else:
                kids = [p.copy() for p in self.parents] if self.reevaluate else [self.parents[i].copy() for i in range(self.elitism)]
                while len(kids) < self.population:
                    a, b = self.pick_parents()
                    kids.append(self.mutate(self.crossover(self.parents[a], self.parents[b])))
                self.pending = np.array(kids)
        return self.pending.copy()

    def tell(self, scores: np.ndarray) -> None:
        """Scores of the asked generation (lower is better)."""
        scores = self._told(scores)
        assert self.pending is not None
        if self.reevaluate:  # the parents are in the generation, scored afresh: nothing older counts
            pool_w, pool_s = self.pending, scores
        else:
            pool_w = np.concatenate([self.parents, self.pending])
            pool_s = np.concatenate([self.parent_scores, scores])
        order = np.argsort(pool_s, kind="stable")[: self.n_parents]
        self.parents, self.parent_scores = pool_w[order], pool_s[order]
        self._next_generation()

    def state(self) -> dict[str, Any]:
        """The full state, JSON-serialisable."""
        return self._base_state() | {"parents": self.parents.tolist(), "parent_scores": self.parent_scores.tolist(),
                                     "rng": self.rng.bit_generator.state}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""
        self._load_base(state)
        self.parents = np.array(state["parents"], dtype=np.float64).reshape(-1, 7)
        self.parent_scores = np.array(state["parent_scores"], dtype=np.float64)
        self.rng.bit_generator.state = state["rng"]
