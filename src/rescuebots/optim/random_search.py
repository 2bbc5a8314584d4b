"""Random search: each generation, ``population`` weight sets uniform in [-1, 1]^7. A baseline
for the GA at an equal budget of evaluations."""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.optim.base import HIGH, LOW


class RandomSearch:
    """Uniform random weight sets, best kept."""

    def __init__(self, seed: int = 0, population: int = 20) -> None:
        self.population = population
        self.rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
        self.pending: np.ndarray | None = None
        self.generation = 0
        self.best_w = np.zeros(7)
        self.best_s = np.inf

    def ask(self) -> np.ndarray:
        if self.pending is None:
            self.pending = self.rng.uniform(LOW, HIGH, size=(self.population, 7))
        return self.pending.copy()

    def tell(self, scores: np.ndarray) -> None:
        if self.pending is None:
            raise RuntimeError("tell() before ask()")
        scores = np.asarray(scores, dtype=np.float64).reshape(-1)
        i = int(np.argmin(scores))
        if scores[i] < self.best_s:
            self.best_s, self.best_w = float(scores[i]), self.pending[i].copy()
        self.pending = None
        self.generation += 1

    def best(self) -> tuple[np.ndarray, float]:
        return self.best_w.copy(), self.best_s

    def state(self) -> dict[str, Any]:
        return {"generation": self.generation, "pending": None if self.pending is None else self.pending.tolist(),
                "best_w": self.best_w.tolist(), "best_s": self.best_s if np.isfinite(self.best_s) else None,
                "rng": self.rng.bit_generator.state}

    def load(self, state: dict[str, Any]) -> None:
        self.generation = int(state["generation"])
        self.pending = None if state["pending"] is None else np.array(state["pending"], dtype=np.float64)
        self.best_w = np.array(state["best_w"], dtype=np.float64)
        self.best_s = np.inf if state["best_s"] is None else float(state["best_s"])
        self.rng.bit_generator.state = state["rng"]
