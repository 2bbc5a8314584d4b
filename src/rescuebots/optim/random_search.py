"""Random search: each generation, ``population`` weight sets uniform in [-1, 1]^7. A baseline
for the GA at an equal budget of evaluations."""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.optim.base import HIGH, LOW, Tracked


class RandomSearch(Tracked):
    """Uniform random weight sets, best kept."""

    def __init__(self, seed: int = 0, population: int = 20) -> None:
        super().__init__()
        self.population = population
        self.rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))

    def ask(self) -> np.ndarray:
        """``population`` fresh weight sets, shape (population, 7)."""
        if self.pending is None:
            self.pending = self.rng.uniform(LOW, HIGH, size=(self.population, 7))
        return self.pending.copy()

    def tell(self, scores: np.ndarray) -> None:
        """Their scores (lower is better)."""
        self._told(scores)
        self._next_generation()

    def state(self) -> dict[str, Any]:
        """The full state, JSON-serialisable."""
        return self._base_state() | {"rng": self.rng.bit_generator.state}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""
        self._load_base(state)
        self.rng.bit_generator.state = state["rng"]
