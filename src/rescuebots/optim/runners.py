"""Where evaluation runs: this machine's cores, or a Dask cluster. Same inputs, same scores.

A runner is called as ``runner(weights, trials=..., seed=..., trial_offset=...)`` with weights of
shape (n, 7) and returns the suite scores ``S``, int64 (n, trials). Each mission's result depends
on (seed, scenario, trial) and its weights alone, so splitting the work changes nothing.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import PackedSuite
from rescuebots.errors import RescueError


class LocalRunner:
    """The engine's batch call on this machine's cores."""

    def __init__(self, packed: PackedSuite, conflicts: bool) -> None:
        self.packed, self.conflicts = packed, conflicts

    def __call__(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> np.ndarray:
        ev = evaluate_packed(self.packed, weights, conflicts=self.conflicts, trials=trials, seed=seed, trial_offset=trial_offset)
        return ev.suite_scores

    def close(self) -> None:
        """Nothing to release."""


def _score_chunk(packed: PackedSuite, weights: np.ndarray, conflicts: bool, trials: int, seed: int, trial_offset: int) -> np.ndarray:
    import numba

    numba.set_num_threads(1)  # one task per worker thread
    return evaluate_packed(packed, weights, conflicts=conflicts, trials=trials, seed=seed, trial_offset=trial_offset).suite_scores


class DaskRunner:
    """Evaluation in chunks of weight sets on a Dask cluster.

    Args:
        packed: The suite.
        conflicts: The conflict switch.
        address: A scheduler address (``tcp://host:8786``) or ``"local"`` to start a local cluster
            of worker processes on this machine (loopback only).
        chunk: Weight sets per task.
    """

    def __init__(self, packed: PackedSuite, conflicts: bool, address: str, chunk: int = 2, n_workers: int | None = None) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:  # pragma: no cover - depends on the install
            raise RescueError("Dask is not installed: pip install 'rescuebots[dask]'", field="--dask") from None
        self.cluster: Any = None
        try:
            if address == "local":
                import os

                self.cluster = LocalCluster(n_workers=n_workers or (os.cpu_count() or 1), threads_per_worker=1, processes=True,
                                            host="127.0.0.1", dashboard_address=None)
                self.client = Client(self.cluster)
            else:
                self.client = Client(address, timeout=10)
        except (OSError, TimeoutError) as e:
            raise RescueError(f"cannot reach the Dask scheduler ({e})", source=address, field="--dask") from None
        self.conflicts, self.chunk = conflicts, max(1, chunk)
        self.packed = self.client.scatter(packed, broadcast=True)

    def __call__(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> np.ndarray:
        futures = [
            self.client.submit(_score_chunk, self.packed, weights[a : a + self.chunk], self.conflicts, trials, seed, trial_offset, pure=False)
            for a in range(0, weights.shape[0], self.chunk)
        ]
        return np.concatenate(self.client.gather(futures), axis=0)

    def close(self) -> None:
        """Close the client (and the local cluster, if we started it)."""
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()
