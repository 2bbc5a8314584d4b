"""The optimiser interface and the paper's termination rule."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

#: Weights are searched in this box (the paper draws them in [-1, 1]).
LOW, HIGH = -1.0, 1.0


class Optimizer(Protocol):
    """Ask for weight sets, be told their scores (lower is better)."""

    def ask(self) -> np.ndarray:
        """The weight sets to score next: float64 (n, 7)."""

    def tell(self, scores: np.ndarray) -> None:
        """Their scores, shape (n,), in the order asked."""

    def best(self) -> tuple[np.ndarray, float]:
        """The best weight set so far and its score."""

    def state(self) -> dict[str, Any]:
        """Everything needed to continue exactly (JSON-serialisable)."""

    def load(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state`."""


@dataclass
class Termination:
    """Stop when the best score of ``window`` successive generations differs by less than
    ``rel_tol`` (the paper: 3 generations, 1%), or after ``max_generations``.

    ``update`` is called with each generation's best score; ``done`` says whether to stop and
    ``reason`` why; ``progress`` reports the spread of the last window.
    """

    rel_tol: float = 0.01
    window: int = 3
    max_generations: int = 30
    history: list[float] = field(default_factory=list)

    def update(self, best_of_generation: float) -> None:
        """Record one generation's best score."""
        self.history.append(float(best_of_generation))

    @property
    def spread(self) -> float | None:
        """Relative spread (max - min) / min of the last ``window`` bests, or None if too few."""
        if len(self.history) < self.window:
            return None
        last = self.history[-self.window :]
        lo = min(last)
        return (max(last) - lo) / lo if lo > 0 else 0.0

    @property
    def done(self) -> bool:
        """Whether to stop."""
        return self.reason is not None

    @property
    def reason(self) -> str | None:
        """``"converged"``, ``"max_generations"`` or None."""
        sp = self.spread
        if sp is not None and sp < self.rel_tol:
            return "converged"
        if len(self.history) >= self.max_generations:
            return "max_generations"
        return None

    def progress(self) -> str:
        """A short human-readable status."""
        sp = self.spread
        return f"generation {len(self.history)}/{self.max_generations}" + ("" if sp is None else f", spread {100 * sp:.2f}%")
