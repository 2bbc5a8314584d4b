"""The optimisation driver: ask, score with an injected runner, tell, checkpoint; resumable.

``optimize`` runs ``runs`` independent optimiser runs of one experiment into a
:class:`~rescuebots.store.Store`. Run ``k`` has seed ``SeedSequence([seed, k])``; its
generation ``g`` is scored on trials ``g * trials .. (g + 1) * trials - 1`` under the engine seed
of the run, the same trials for every weight set of the generation (common random numbers), fresh
ones for the next. After each generation the optimiser's full state is committed, so a killed run
resumed from the store gives exactly the result of an uninterrupted one.

Robust settings (all optional; their defaults are the paper's GA):

* ``objective``: ``"mean"`` S over the generation's trials, or ``"q90"`` (see
  :mod:`rescuebots.optim.objectives`);
* ``reevaluate``: the GA's and NSGA-II's parents scored again each generation;
* ``validation_trials``: each generation's champion (its best weight set on its own trials) is
  scored on a validation batch of that many trials, the same batch for every generation and run of
  the experiment (engine seed :func:`validation_seed` of the setting ``validation_seed``, default
  ``seed``; never used for training, and shared by experiments with the same one), and the run's
  winner is the champion with the best validated score, not the best training score;
* ``objectives``: NSGA-II's objectives (default time and messages).

The setting ``regime`` (MODEL.md 17; :mod:`rescuebots.scenarios.regimes`) names the regime the
runner's scenarios were put in (the caller applies it when it packs them): part of the settings,
so two regimes are two experiments and an experiment is never resumed in another regime.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.store import Store
from rescuebots.optim.base import Termination
from rescuebots.optim.objectives import fitness, objective_matrix
from rescuebots.runs.kinds import open_experiment

OPTIMIZERS = ("ga", "cma", "random", "nsga2")
#: The run index whose seed is the validation batch's (beyond any run: ``runs`` is at most 1000).
VALIDATION_INDEX = 1_000_003


def make_optimizer(settings: dict[str, Any], seed: int) -> Any:
    """The optimiser a settings mapping names, seeded."""
    kind = settings["optimizer"]
    if kind == "ga":
        from rescuebots.optim.ga import PaperGA

        return PaperGA(seed=seed, population=settings["population"], elitism=settings["elitism"],
                       mutation=settings["mutation"], mutation_rate=settings["mutation_rate"],
                       reevaluate=bool(settings.get("reevaluate", False)))
    if kind == "random":
        from rescuebots.optim.random_search import RandomSearch

        return RandomSearch(seed=seed, population=settings["population"])
    if kind == "cma":
        from rescuebots.optim.cmaes import CMAES

        return CMAES(seed=seed, population=settings["population"])
    if kind == "nsga2":
        from rescuebots.optim.nsga2 import NSGA2

        return NSGA2(seed=seed, population=settings["population"], n_objectives=len(objectives_of(settings)),
                     reevaluate=bool(settings.get("reevaluate", False)))
    raise RescueError(f"unknown optimizer; use one of {', '.join(OPTIMIZERS)}", field="--optimizer")


def objectives_of(settings: dict[str, Any]) -> list[str]:
    """NSGA-II's objectives in ``settings`` (default mission time and messages)."""
    return list(settings.get("objectives", ["time", "messages"]))




def run_seed(seed: int, k: int) -> int:
    """The seed of run ``k`` of an experiment with ``seed`` (fits the engine's uint64 and SQLite's int64)."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1, dtype=np.uint64)[0] >> np.uint64(1))


def validation_seed(seed: int) -> int:
    """The engine seed of an experiment's validation batch (distinct from every run's)."""
    return run_seed(seed, VALIDATION_INDEX)


@dataclass
class RunResult:
    """One finished optimiser run: its winner and the winner's score (validated when the
    settings ask for validation, else its best training score)."""

    run_id: int
    index: int
    seed: int
    best_weights: list[float]
    best_score: float
    generations: int
    reason: str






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
            ``mutation_rate``); anything else (the suite's identity, the switch, the ``regime``
            the runner's scenarios are in) is recorded.
        store: Where everything goes.
        runner: Scores weight sets (see :mod:`rescuebots.runs.runners`).
        resume: Continue a stored experiment with the same settings.
        on_generation: Called as ``(run index, generation, best so far, termination)``.
        kind: The experiment's kind in the store (experiments of one kind are compared on resume).
    """
    from rescuebots.scenarios.library import held_out_hashes

    if settings.get("suite_hash") in held_out_hashes():
        raise RescueError(f"is a held-out suite ({held_out_hashes()[settings['suite_hash']]}), kept for testing: no optimiser trains on it; "
                          "optimise on paper50 or your own suite", field="--suite")
    key = open_experiment(store, settings, resume, kind)
    trials = settings["trials"]
    objective = settings.get("objective", "mean")
    n_val = int(settings.get("validation_trials", 0))
    results = []
    for k in range(settings["runs"]):
        seed = run_seed(settings["seed"], k)
        run = store.run(key, k, seed)
        if run["status"] == "finished":
            results.append(RunResult(run["id"], k, seed, run["best_weights"], run["best_score"], run["generations"], run["reason"]))
            continue
        opt = make_optimizer(settings, seed)
        multi = getattr(opt, "n_objectives", 1) > 1
        term = Termination(rel_tol=settings["rel_tol"], window=settings["window"], max_generations=settings["max_generations"])
        last = store.last_generation(run["id"])
        if last is not None:
            try:
                opt.load(last["state"])
            except ValueError as e:
                raise RescueError(str(e), source=str(store.path), field="--resume") from None
            term.history = list(last["bests"])
        while not term.done:
            g = opt.generation
            t0 = time.perf_counter()
            W = opt.ask()
            if multi:
                missions = runner.missions_and_messages(W, trials=trials, seed=seed, trial_offset=g * trials)
                S = missions[0].sum(axis=2)
                F = objective_matrix(missions, objectives_of(settings))
                fit = F[:, 0]
                opt.tell(F)
            else:
                S = runner(W, trials=trials, seed=seed, trial_offset=g * trials)
                fit = fitness(S, objective)
                opt.tell(fit)
            term.update(float(fit.min()))
            champion = validated = None
            if n_val:
                champion = W[int(np.argmin(fit))]
                vseed = validation_seed(settings.get("validation_seed", settings["seed"]))
                Sv = runner(champion[None, :], trials=n_val, seed=vseed, trial_offset=0)
                validated = (float(fitness(Sv, objective)[0]), [int(v) for v in Sv[0]])
            store.commit_generation(run["id"], g, W, fit, S, opt.state(), term.history, time.perf_counter() - t0,
                                    champion=champion, validated=validated)
            if on_generation is not None:
                on_generation(k, g, opt.best()[1], term)
        w, s = winner(store, run["id"]) if n_val else opt.best()
        store.finish_run(run["id"], [float(v) for v in w], float(s), str(term.reason))
        results.append(RunResult(run["id"], k, seed, [float(v) for v in w], float(s), opt.generation, str(term.reason)))
    return results


def winner(store: Store, run_id: int) -> tuple[np.ndarray, float]:
    """The validated winner of a run: the generation champion with the best validated score
    (the earliest of equals), and that score."""
    vals = store.validations(run_id)
    best = min(vals, key=lambda v: (v["score"], v["gen"]))
    return np.array(best["weights"]), float(best["score"])
