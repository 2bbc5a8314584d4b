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
from rescuebots.optim.base import HIGH, LOW, Tracked


class CMAES(Tracked):
    """CMA-ES with ``population`` samples per generation, starting at 0 with sigma 0.5."""

    def __init__(self, seed: int = 0, population: int = 20, sigma0: float = 0.5) -> None:
        super().__init__()
        try:
            import cma
        except ImportError:  # pragma: no cover - depends on the install
            raise RescueError("CMA-ES needs the cma package: pip install 'rescuebots[cma]'", field="--optimizer") from None
        opts = {"popsize": population, "bounds": [LOW, HIGH], "seed": int(seed) % (2**31 - 1) + 1, "verbose": -9}
        outer = np.random.get_state()
        self.es = cma.CMAEvolutionStrategy(np.zeros(7), sigma0, opts)
        self.np_state = np.random.get_state()
        np.random.set_state(outer)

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
        """Their scores (lower is better)."""
        scores = self._told(scores)
        self._own_rng(self.es.tell, list(self.pending), list(scores))
        self._next_generation()

    def state(self) -> dict[str, Any]:
        """The state, JSON-serialisable (see the module docstring for its limit)."""
        return self._base_state() | {"es": base64.b64encode(pickle.dumps((self.es, self.np_state))).decode()}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""
        self._load_base(state)
        self.es, self.np_state = pickle.loads(base64.b64decode(state["es"]))  # noqa: S301 - our own store
