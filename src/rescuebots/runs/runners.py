"""Where evaluation runs: this machine's cores, or a Dask cluster. Same inputs, same scores.

A runner is called as ``runner(weights, trials=..., seed=..., trial_offset=...)`` with weights of
shape (n, 7) and returns the suite scores ``S``, int64 (n, trials); ``runner.missions(...)`` gives
every mission's score, steps, completion and failure cause (-1 completed, else an index of
:data:`rescuebots.engine.api.FAILURE_CAUSES`), each of shape (n, trials, scenarios), and
``runner.missions_and_messages(...)`` those and each mission's messages and bytes broadcast. Each
mission's result depends on (seed, scenario, trial) and its weights alone, so splitting the work
changes nothing. A runner runs one allocation policy (``allocator``, default the immune protocol)
under one conflict switch (``conflicts``: True, False or the names of the decisions on, checked and
kept as results record it: :func:`rescuebots.engine.api.conflict_label`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.engine.api import (
    ConflictsLike,
    conflict_label,
    conflict_mask,
    evaluate_packed,
)
from rescuebots.engine.pack import PackedSuite
from rescuebots.errors import RescueError


class _Runner:
    """What every runner offers, given its :meth:`missions`."""

    def __call__(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> np.ndarray:
        return self.scores(weights, trials=trials, seed=seed, trial_offset=trial_offset)[0]

    def scores(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, np.ndarray]:
        """Suite scores and missions completed, both int64 (n, trials)."""
        sc, _, done, _ = self.missions(weights, trials=trials, seed=seed, trial_offset=trial_offset)
        return sc.sum(axis=-1), done.sum(axis=-1)

    def missions(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Each mission's score (int64), steps (int64), completion (bool) and failure (int64), all (n, trials, scenarios)."""
        return self.missions_and_messages(weights, trials=trials, seed=seed, trial_offset=trial_offset)[:4]  # type: ignore[return-value]

    def missions_and_messages(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, ...]:
        """As :meth:`missions`, then each mission's messages broadcast and their bytes (int64, same shape)."""
        sc, st, done, fail, counters = self.missions_and_counters(weights, trials=trials, seed=seed, trial_offset=trial_offset)
        from rescuebots.engine.kernel import COUNTER_NAMES, MESSAGE_COUNTERS

        msgs = sum(counters[..., COUNTER_NAMES.index(k)] for k in MESSAGE_COUNTERS)
        return sc, st, done, fail, msgs, counters[..., COUNTER_NAMES.index("bytes_sent")]

    def missions_and_counters(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, ...]:
        """As :meth:`missions`, then each mission's engine counters, int64 (n, trials, scenarios,
        counters; :data:`rescuebots.engine.kernel.COUNTER_NAMES`)."""
        raise NotImplementedError


class LocalRunner(_Runner):
    """The engine's batch call on this machine's cores."""

    def __init__(self, packed: PackedSuite, conflicts: ConflictsLike, allocator: str = "immune") -> None:
        self.packed, self.conflicts, self.allocator = packed, conflict_label(conflict_mask(conflicts)), allocator

    def missions_and_counters(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, ...]:
        """As :meth:`missions`, then each mission's engine counters."""
        return _score_chunk(self.packed, weights, self.conflicts, trials, seed, trial_offset, None, self.allocator)

    def close(self) -> None:
        """Nothing to release."""


def _score_chunk(packed: PackedSuite, weights: np.ndarray, conflicts: ConflictsLike, trials: int, seed: int, trial_offset: int,
                 threads: int | None = 1, allocator: str = "immune") -> tuple[np.ndarray, ...]:
    if threads is not None:
        import numba

        numba.set_num_threads(threads)  # on a worker: one task per worker thread
    ev = evaluate_packed(packed, weights, conflicts=conflicts, trials=trials, seed=seed, trial_offset=trial_offset, allocator=allocator)
    return ev.scores, ev.steps, ev.completed, ev.failures, ev.counters


class DaskRunner(_Runner):
    """Evaluation in chunks of weight sets on a Dask cluster.

    Args:
        packed: The suite.
        conflicts: The conflict switch (True, False or decision names).
        address: A scheduler address (``tcp://host:8786``) or ``"local"`` to start a local cluster
            of worker processes on this machine (loopback only).
        chunk: Weight sets per task.
    """

    def __init__(self, packed: PackedSuite, conflicts: ConflictsLike, address: str, chunk: int = 2, n_workers: int | None = None,
                 allocator: str = "immune") -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:  # pragma: no cover - depends on the install
            raise RescueError("Dask is not installed: pip install 'rescuebots[dask]'", field="--dask") from None
        self.cluster: Any = None
        try:
            if address == "local":
                import os

                n = n_workers or (os.cpu_count() or 1)
                self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)
                self.client = Client(self.cluster)
                self.client.wait_for_workers(n, timeout=120)
            else:
                self.client = Client(address, timeout=10)
        except (OSError, TimeoutError) as e:
            raise RescueError(f"cannot reach the Dask scheduler ({e})", source=address, field="--dask") from None
        self.conflicts, self.chunk, self.allocator = conflict_label(conflict_mask(conflicts)), max(1, chunk), allocator
        # The suite travels with each task (it is small) rather than scattered: a scattered copy
        # is lost with a worker that dies, and the tasks that need it are then cancelled.
        self.packed = packed

    def missions_and_counters(self, weights: np.ndarray, *, trials: int, seed: int, trial_offset: int) -> tuple[np.ndarray, ...]:
        """Each mission's score, steps, completion and failure, all (n, trials, scenarios), and its
        counters; tasks split weight sets in chunks and, for a single weight set, its trials."""
        if weights.shape[0] == 1 and trials > 1:
            step = max(1, trials // (4 * max(1, len(self.client.scheduler_info()["workers"]))))
            parts = [(weights, min(step, trials - a), trial_offset + a) for a in range(0, trials, step)]
            axis = 1
        else:
            parts = [(weights[a : a + self.chunk], trials, trial_offset) for a in range(0, weights.shape[0], self.chunk)]
            axis = 0
        futures = [self.client.submit(_score_chunk, self.packed, w, self.conflicts, n, seed, off, 1, self.allocator, pure=False)
                   for w, n, off in parts]
        got = self.client.gather(futures)
        return tuple(np.concatenate([g[i] for g in got], axis=axis) for i in range(5))

    def close(self) -> None:
        """Close the client (and the local cluster, if we started it)."""
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()
