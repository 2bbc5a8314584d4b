"""CMA-ES (the ``cma`` package) behind ask/tell, bounded to [-1, 1]^7, for comparison.

It samples from its own ``np.random.RandomState`` (passed as cma's ``randn`` option, so the
global generator is never touched); its state is the pickled ``cma.CMAEvolutionStrategy``, which
carries that generator, so a resumed run continues exactly.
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
        rs = np.random.RandomState(int(seed) % (2**32))
        opts = {"popsize": population, "bounds": [LOW, HIGH], "randn": rs.randn, "verbose": -9}
        self.es = cma.CMAEvolutionStrategy(np.zeros(7), sigma0, opts)

    def ask(self) -> np.ndarray:
        if self.pending is None:
            self.pending = np.array(self.es.ask(), dtype=np.float64)
        return self.pending.copy()

    def tell(self, scores: np.ndarray) -> None:
        """Their scores (lower is better)."""
        scores = self._told(scores)
        self.es.tell(list(self.pending), list(scores))
        self._next_generation()

    def state(self) -> dict[str, Any]:
        """The full state, JSON-serialisable."""
        return self._base_state() | {"es": base64.b64encode(pickle.dumps(self.es)).decode()}

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""
        self._load_base(state)
        self.es = pickle.loads(base64.b64decode(state["es"]))  # noqa: S301 - our own store
