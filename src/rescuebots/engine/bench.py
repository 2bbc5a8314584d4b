"""Measuring the engine's speed on this machine (``rescuebots bench`` and ``benchmarks/``)."""

from __future__ import annotations

import time

import numba

from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import pack
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite


def measure(trials: int = 20, suite: str = "paper50", weights: str = "intuitive", seed: int = 0,
            regime: str = "extended") -> dict[str, float]:
    """Time ``evaluate`` of ``suite`` in ``regime`` (after one warm-up call that compiles or loads the cache).

    Returns:
        robot_steps_per_s, missions_per_s, first_call_s, wall_s, trials, missions, threads (and the suite, weights, regime).
    """
    from rescuebots.scenarios.regimes import get_regime

    s = load_suite(suite)
    p = pack(list(get_regime(regime).apply_all(s.scenarios)))
    w = load_weights(weights)
    t0 = time.perf_counter()
    evaluate_packed(p, w, trials=1, seed=seed)
    first = time.perf_counter() - t0
    t0 = time.perf_counter()
    ev = evaluate_packed(p, w, trials=trials, seed=seed + 1)
    wall = time.perf_counter() - t0
    return {
        "suite": suite, "weights": weights, "regime": regime, "trials": trials, "missions": trials * len(s), "threads": numba.get_num_threads(),
        "robot_steps_per_s": ev.robot_steps / wall, "missions_per_s": trials * len(s) / wall,
        "first_call_s": first, "wall_s": wall, "robot_steps": ev.robot_steps,
    }
