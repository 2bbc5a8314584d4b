"""CMA-ES (the ``cma`` package) behind ask/tell, bounded to [-1, 1]^7, for comparison.

Its state is the pickled ``cma.CMAEvolutionStrategy`` and the global numpy generator state
around its calls (base64 in the JSON state). Known limit: a resumed CMA-ES run continues from the
same distribution (mean, step size, covariance) but not from the same random draws, so unlike
the GA and random search its resumed result is not bit-identical to an uninterrupted run.
"""

from __future__ import annotations

import base64
import pickle
from typing import Any

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.optim.base import HIGH, LOW


class CMAES:
    """CMA-ES with ``population`` samples per generation, starting at 0 with sigma 0.5."""

    def __init__(self, seed: int = 0, population: int = 20, sigma0: float = 0.5) -> None:
        try:
            import cma
        except ImportError:  # pragma: no cover - depends on the install
            raise RescueError("CMA-ES needs the cma package: pip install 'rescuebots[cma]'", field="--optimizer") from None
        opts = {"popsize": population, "bounds": [LOW, HIGH], "seed": int(seed) % (2**31 - 1) + 1, "verbose": -9}
        outer = np.random.get_state()
        self.es = cma.CMAEvolutionStrategy(np.zeros(7), sigma0, opts)
        self.np_state = np.random.get_state()
        np.random.set_state(outer)
        self.pending: np.ndarray | None = None
        self.generation = 0
        self.best_w = np.zeros(7)
        self.best_s = np.inf

    def ask(self) -> np.ndarray:
        if self.pending is None:
            self.pending = np.array(self._own_rng(self.es.ask), dtype=np.float64)
        return self.pending.copy()

    def _own_rng(self, fn, *args):  # noqa: ANN001, ANN202
        outer = np.random.get_state()
        np.random.set_state(self.np_state)
        try:
            return fn(*args)
        finally:
            self.np_state = np.random.get_state()
            np.random.set_state(outer)

    def tell(self, scores: np.ndarray) -> None:
        if self.pending is None:
            raise RuntimeError("tell() before ask()")
        scores = np.asarray(scores, dtype=np.float64).reshape(-1)
        self._own_rng(self.es.tell, list(self.pending), list(scores))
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
                "es": base64.b64encode(pickle.dumps((self.es, self.np_state))).decode()}

    def load(self, state: dict[str, Any]) -> None:
        self.generation = int(state["generation"])
        self.pending = None if state["pending"] is None else np.array(state["pending"], dtype=np.float64)
        self.best_w = np.array(state["best_w"], dtype=np.float64)
        self.best_s = np.inf if state["best_s"] is None else float(state["best_s"])
        self.es, self.np_state = pickle.loads(base64.b64decode(state["es"]))  # noqa: S301 - our own store
