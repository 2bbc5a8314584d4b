"""The optimisation driver: ask, score with an injected runner, tell, checkpoint; resumable.

``optimize`` runs ``runs`` independent optimiser runs of one experiment into a
:class:`~rescuebots.store.Store`. Run ``k`` has seed ``SeedSequence([seed, k])``; its
generation ``g`` is scored on trials ``g * trials .. (g + 1) * trials - 1`` under the engine seed
of the run, the same trials for every weight set of the generation (common random numbers), fresh
ones for the next. After each generation the optimiser's full state is committed, so a killed run
resumed from the store gives exactly the result of an uninterrupted one.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.store import Store
from rescuebots.optim.base import Termination

OPTIMIZERS = ("ga", "cma", "random")


def make_optimizer(settings: dict[str, Any], seed: int) -> Any:
    """The optimiser a settings mapping names, seeded."""
    kind = settings["optimizer"]
    if kind == "ga":
        from rescuebots.optim.ga import PaperGA

        return PaperGA(seed=seed, population=settings["population"], elitism=settings["elitism"],
                       mutation=settings["mutation"], mutation_rate=settings["mutation_rate"])
    if kind == "random":
        from rescuebots.optim.random_search import RandomSearch

        return RandomSearch(seed=seed, population=settings["population"])
    if kind == "cma":
        from rescuebots.optim.cmaes import CMAES

        return CMAES(seed=seed, population=settings["population"])
    raise RescueError(f"unknown optimizer; use one of {', '.join(OPTIMIZERS)}", field="--optimizer")


def settings_key(settings: dict[str, Any]) -> str:
    """A stable key of an experiment's settings."""
    return hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]


def run_seed(seed: int, k: int) -> int:
    """The seed of run ``k`` of an experiment with ``seed`` (fits the engine's uint64 and SQLite's int64)."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1, dtype=np.uint64)[0] >> np.uint64(1))


@dataclass
class RunResult:
    """One finished optimiser run."""

    run_id: int
    index: int
    seed: int
    best_weights: list[float]
    best_score: float
    generations: int
    reason: str


def open_experiment(store: Store, settings: dict[str, Any], resume: bool, kind: str = "optimize") -> str:
    """Register (or, with ``resume``, find) the experiment of ``settings`` in ``store``.

    Raises:
        RescueError: without ``resume`` when the store already holds this experiment; with
            ``resume`` when it holds one of this kind with other settings (naming them).
    """
    key = settings_key(settings)
    existing = store.experiments(kind)
    if key in existing and not resume:
        raise RescueError("already holds this experiment; add --resume to continue it, or give a new store", source=str(store.path))
    if resume and existing and key not in existing:
        other = next(iter(existing.values()))
        diff = sorted(k for k in set(other) | set(settings) if other.get(k) != settings.get(k))
        raise RescueError(f"holds an experiment with other settings ({', '.join(diff)}); resume with the same settings or use a new store",
                          source=str(store.path))
    store.add_experiment(key, kind, settings)
    return key


def optimize(
    settings: dict[str, Any],
    store: Store,
    runner: Callable[..., np.ndarray],
    *,
    resume: bool = False,
    on_generation: Callable[[int, int, float, Termination], None] | None = None,
    kind: str = "optimize",
) -> list[RunResult]:
    """Run (or resume) every run of an experiment.

    Args:
        settings: Must hold ``optimizer``, ``population``, ``trials``, ``max_generations``,
            ``rel_tol``, ``window``, ``runs``, ``seed`` (and the GA's ``elitism``, ``mutation``,
            ``mutation_rate``); anything else (the suite's identity, the switch) is recorded.
        store: Where everything goes.
        runner: Scores weight sets (see :mod:`rescuebots.optim.runners`).
        resume: Continue a stored experiment with the same settings.
        on_generation: Called as ``(run index, generation, best so far, termination)``.
        kind: The experiment's kind in the store (experiments of one kind are compared on resume).
    """
    key = open_experiment(store, settings, resume, kind)
    results = []
    for k in range(settings["runs"]):
        seed = run_seed(settings["seed"], k)
        run = store.run(key, k, seed)
        if run["status"] == "finished":
            results.append(RunResult(run["id"], k, seed, run["best_weights"], run["best_score"], run["generations"], run["reason"]))
            continue
        opt = make_optimizer(settings, seed)
        term = Termination(rel_tol=settings["rel_tol"], window=settings["window"], max_generations=settings["max_generations"])
        last = store.last_generation(run["id"])
        if last is not None:
            opt.load(last["state"])
            term.history = list(last["bests"])
        while not term.done:
            g = opt.generation
            t0 = time.perf_counter()
            W = opt.ask()
            S = runner(W, trials=settings["trials"], seed=seed, trial_offset=g * settings["trials"])
            fit = S.mean(axis=1)
            opt.tell(fit)
            term.update(float(fit.min()))
            store.commit_generation(run["id"], g, W, fit, S, opt.state(), term.history, time.perf_counter() - t0)
            if on_generation is not None:
                on_generation(k, g, opt.best()[1], term)
        w, s = opt.best()
        store.finish_run(run["id"], [float(v) for v in w], float(s), str(term.reason))
        results.append(RunResult(run["id"], k, seed, [float(v) for v in w], float(s), opt.generation, str(term.reason)))
    return results
