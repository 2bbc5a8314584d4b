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


class Tracked:
    """What every optimiser here shares: the generation asked and not yet told, the generation
    count, and the best weight set seen with its score (and their part of the state)."""

    def __init__(self) -> None:
        self.pending: np.ndarray | None = None
        self.generation = 0
        self.best_w = np.zeros(7)
        self.best_s = np.inf

    def _told(self, scores: np.ndarray) -> np.ndarray:
        """Check the scores of the pending generation, note the best; returns them as float64."""
        if self.pending is None:
            raise RuntimeError("tell() before ask()")
        scores = np.asarray(scores, dtype=np.float64).reshape(-1)
        if scores.shape[0] != self.pending.shape[0]:
            raise ValueError("one score per asked weight set")
        i = int(np.argmin(scores))
        if scores[i] < self.best_s:
            self.best_s, self.best_w = float(scores[i]), self.pending[i].copy()
        return scores

    def _next_generation(self) -> None:
        self.pending = None
        self.generation += 1

    def best(self) -> tuple[np.ndarray, float]:
        """The best weight set scored so far and its score."""
        return self.best_w.copy(), self.best_s

    def _base_state(self) -> dict[str, Any]:
        return {"generation": self.generation, "pending": None if self.pending is None else self.pending.tolist(),
                "best_w": self.best_w.tolist(), "best_s": self.best_s if np.isfinite(self.best_s) else None}

    def _load_base(self, state: dict[str, Any]) -> None:
        self.generation = int(state["generation"])
        self.pending = None if state["pending"] is None else np.array(state["pending"], dtype=np.float64)
        self.best_w = np.array(state["best_w"], dtype=np.float64)
        self.best_s = np.inf if state["best_s"] is None else float(state["best_s"])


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
