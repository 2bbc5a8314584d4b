"""The determinism checker (``rescuebots check``), in the spirit of Gymnasium's env checker.

For each scenario it runs one traced mission and compares a digest of its result and its whole
trace across: a repeat; the mission stepped 37 steps at a time; the mission with every spatial
grid one cell (a look at everything where the grids look near); the same mission inside a larger
batch; one against two threads; a worker process started with ``fork`` and one with ``spawn``;
interpreters with other ``PYTHONHASHSEED`` values; the same code run as plain Python
(``NUMBA_DISABLE_JIT=1``); and, optionally, a local Dask cluster. Every check must give the
identical digest. A scenario is named (a file, or a shipped name) and run in a named regime
(MODEL.md 17), so that every process loads the same mission.
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing as mp
import os
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from rescuebots.engine.api import ConflictsLike, Evaluation, MissionResult


@dataclass
class CheckResult:
    """One check of one scenario."""

    scenario: str
    check: str
    passed: bool
    detail: str


def result_digest(r: MissionResult) -> str:
    """SHA-256 of a traced mission's result and every array of its trace (the unit of identity).

    The default allocation policy (immune) is left out of the result's data, so digests taken before
    policies were selectable still hold."""
    d = r.to_dict()
    if d.get("allocator") == "immune":
        del d["allocator"]
    h = hashlib.sha256(json.dumps(d, sort_keys=True).encode())
    for a in (r.trace.robots, r.trace.parts, r.trace.dynamic, r.trace.events):
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def evaluation_digest(ev: Evaluation) -> str:
    """SHA-256 of a batch evaluation: every mission's score, steps, completion and counters."""
    h = hashlib.sha256()
    for a in (ev.scores, ev.steps, ev.completed, ev.counters):
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def _scenario(name: str, regime: str):
    """The scenario ``name`` (a file or a shipped name) under the regime ``regime``."""
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.scenarios.regimes import get_regime

    return get_regime(regime).apply(load_named_scenario(name))


def digest(name: str, weights: Sequence[float], seed: int, trial: int, conflicts: ConflictsLike, allocator: str = "immune",
           regime: str = "extended") -> str:
    """:func:`result_digest` of one traced mission of the scenario ``name`` under the policy ``allocator``, in ``regime``."""
    import warnings

    from rescuebots.engine.api import run_mission

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # plain-Python uint64 arithmetic wraps, with a warning
        r = run_mission(_scenario(name, regime), np.asarray(weights, dtype=np.float64), conflicts=conflicts, seed=seed,
                        trial=trial, trace=True, allocator=allocator)
    return result_digest(r)


def stepped_digest(name: str, weights: Sequence[float], seed: int, trial: int, conflicts: ConflictsLike, allocator: str = "immune",
                   regime: str = "extended", k: int = 37, grids: bool = True) -> str:
    """:func:`digest` of the same mission run as a :class:`~rescuebots.engine.stepping.SteppedMission`,
    ``k`` steps at a time, with or without the spatial grids."""
    from rescuebots.engine.stepping import SteppedMission

    m = SteppedMission(_scenario(name, regime), np.asarray(weights, dtype=np.float64), conflicts=conflicts, seed=seed,
                       trial=trial, trace=True, grids=grids, allocator=allocator)
    while not m.done:
        m.step(k)
    return result_digest(m.result())


def _digest_in_child(args: tuple) -> str:  # pragma: no cover - runs in a worker process
    return digest(*args)


def _score_digest(name: str, weights: Sequence[float], seed: int, trial: int, conflicts: ConflictsLike, allocator: str,
                  regime: str = "extended", *, batch: bool, threads: int) -> str:
    """SHA-256 of the score, steps and counters of a mission computed by the batch call (alone, or among others)."""
    import numba

    from rescuebots.engine.api import evaluate
    from rescuebots.scenarios.library import load_suite

    scen = [_scenario(name, regime)] + (list(load_suite("smoke").scenarios) if batch else [])
    before = numba.get_num_threads()
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    try:
        ev = evaluate(scen, np.asarray(weights, dtype=np.float64), conflicts=conflicts, trials=trial + 1 + (2 if batch else 0), seed=seed,
                      allocator=allocator)
    finally:
        numba.set_num_threads(before)
    seen = [int(ev.scores[0, trial, 0]), int(ev.steps[0, trial, 0]), [int(v) for v in ev.counters[0, trial, 0]]]
    return hashlib.sha256(json.dumps(seen).encode()).hexdigest()


def _subprocess_digest(args: tuple, env: dict[str, str]) -> str:
    code = "import sys, json; from rescuebots.engine.check import digest; print(digest(*json.loads(sys.argv[1])))"
    p = subprocess.run([sys.executable, "-c", code, json.dumps(list(args))], capture_output=True, text=True, env={**os.environ, **env}, timeout=600)
    if p.returncode != 0:
        return "error: " + (p.stderr.strip().splitlines() or ["?"])[-1]
    return p.stdout.strip()


def check(names: Sequence[str], weights: Sequence[float], seed: int = 0, trial: int = 0, conflicts: ConflictsLike = True,
          python: bool = True, dask: bool = False, allocator: str = "immune", regime: str = "extended") -> list[CheckResult]:
    """Run every check on every scenario, under the allocation policy ``allocator``, in ``regime``; see the module docstring."""
    out: list[CheckResult] = []
    w = [float(v) for v in weights]
    for name in names:
        args = (name, w, seed, trial, conflicts, allocator, regime)
        ref = digest(*args)

        def add(check_name: str, got: str, expect: str = ref) -> None:
            out.append(CheckResult(name, check_name, got == expect, got[:16] if got == expect else f"{got[:60]} != {expect[:16]}"))
            # a digest shows as its first 16 hex digits; an error (a failed worker) as its first 60 characters

        add("repeat", digest(*args))
        add("stepped, 37 steps at a time", stepped_digest(*args))
        add("every spatial grid one cell", stepped_digest(*args, k=1_000_000, grids=False))
        alone = _score_digest(*args, batch=False, threads=1)
        add("batch composition", _score_digest(*args, batch=True, threads=1), alone)
        add("one vs two threads", _score_digest(*args, batch=True, threads=2), alone)
        for method in ("fork", "spawn"):
            if method in mp.get_all_start_methods():
                with mp.get_context(method).Pool(1) as pool:
                    add(f"worker process ({method})", pool.apply(_digest_in_child, (args,)))
        for hs in ("0", "12345"):
            add(f"PYTHONHASHSEED={hs}", _subprocess_digest(args, {"PYTHONHASHSEED": hs}))
        if python:
            add("plain Python (NUMBA_DISABLE_JIT=1)", _subprocess_digest(args, {"NUMBA_DISABLE_JIT": "1"}))
        if dask:
            from dask.distributed import Client, LocalCluster

            with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None) as cl, Client(cl) as c:
                add("local Dask cluster", c.submit(digest, *args, pure=False).result())
    return out
