"""Running a comparison of optimisers (or resuming it) into the store: every optimiser's runs
(each optimiser's an experiment of its own, kind ``optimizers-NAME``, generation by generation),
then each run's winner and the intuitive weights on fresh trials of the training suite and of the
pooled held-out suites (a chunk each: part ``final/LABEL/SUITE``, LABEL ``intuitive`` or
``OPTIMIZER/RUN``), then, with NSGA-II, each of its runs' last front and the intuitive weights on
the fronts' fresh trials of the training suite (part ``front/RUN`` or ``front/intuitive``; the
missions of every point of the front, with their messages)."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.engine.pack import pack
from rescuebots.experiment.optimizers.spec import final_seed, front_seed, optimizer_settings, optimizers_settings
from rescuebots.runs.kinds import Progress, settings_key
from rescuebots.scenarios.regimes import get_regime
from rescuebots.store import Store

#: The samples of scenarios of the final evaluations.
SUITES = ("train", "test")

#: What a final evaluation keeps of each mission.
MISSION_ARRAYS = ("scores", "steps", "done", "failures")

#: What a front's evaluation keeps of each mission (its second objective: messages).
FRONT_ARRAYS = MISSION_ARRAYS + ("messages",)

REFERENCE = "intuitive"


def final_part(label: str, suite: str) -> str:
    """The store part of a final evaluation."""
    return f"final/{label}/{suite}"


def front_part(label: str) -> str:
    """The store part of a front's (or the reference's) evaluation on the fronts' trials."""
    return f"front/{label}"


def front_labels(settings: dict[str, Any]) -> list[str]:
    """The fronts scored again: the reference, then each NSGA-II run (none without NSGA-II or
    without ``front_trials``)."""
    if "nsga2" not in settings["optimizers"] or not settings.get("front_trials", 0):
        return []
    return [REFERENCE] + [str(k) for k in range(settings["runs"])]


def last_front(state: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """The first front of an NSGA-II run's last survivors, read from the stored state alone: their
    weights (k, 7) and the objective values they were chosen on (k, m), by the first objective."""
    from rescuebots.optim.nsga2 import first_front, survivors

    return first_front(*survivors(state))


def labels(settings: dict[str, Any]) -> list[str]:
    """Every finally evaluated weight set: the reference, then each optimiser's runs in order."""
    return [REFERENCE] + [f"{o}/{k}" for o in settings["optimizers"] for k in range(settings["runs"])]


def optimizer_key(settings: dict[str, Any], key: str, optimizer: str) -> str:
    """The stored experiment of one optimiser's runs."""
    return settings_key(optimizer_settings(settings, optimizer) | {"parent": key})


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every final evaluation of the comparison ``key`` is stored."""
    from collections import Counter

    chunks = store.chunks(key, arrays=False)
    count = Counter(c["part"] for c in chunks)
    points = {c["part"]: c["points"] for c in chunks if c["part"].startswith("front/")}  # a front's size, in each of its chunks
    return (all(count[final_part(label, s)] for label in labels(settings) for s in SUITES)
            and all(count[front_part(label)] == points.get(front_part(label), -1) for label in front_labels(settings)))


def winners(store: Store, key: str, settings: dict[str, Any], optimizer: str) -> list[list[float]]:
    """Each finished run's winner of ``optimizer``, in run order."""
    runs = sorted(store.runs(optimizer_key(settings, key, optimizer)), key=lambda r: r["idx"])
    return [list(r["best_weights"]) for r in runs if r["status"] == "finished"]


def run_optimizers(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                   progress: Progress | None = None, command: str = "optimizers") -> str:
    """Run (or resume) the comparison into ``store``; returns its key. No optimiser is given a runner
    on the held-out scenarios: they are scored only in the final evaluations."""
    from rescuebots.model.weights import NAMED, as_vector
    from rescuebots.optim.loop import optimize
    from rescuebots.runs.kinds import open_experiment
    from rescuebots.runs.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, train, test = optimizers_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("optimizers") and is_finished(store, key, settings):
        return key  # already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="optimizers")
    store.add_suite(settings["suite_hash"], train)
    store.add_suite(settings["test_hash"], test)
    regime = get_regime(settings["regime"])
    packed = {"train": pack(regime.apply_all(train)), "test": pack(regime.apply_all(test))}
    store.begin_session(key, command)
    runners: dict[str, Any] = {}

    def runner(suite: str) -> Any:
        if suite not in runners:
            runners[suite] = DaskRunner(packed[suite], True, dask) if dask else LocalRunner(packed[suite], True)
        return runners[suite]

    try:
        best: dict[str, list[list[float]]] = {}
        for opt in settings["optimizers"]:
            gs = optimizer_settings(settings, opt) | {"parent": key}
            kind = f"optimizers-{opt}"
            label = f"{opt}: runs"
            cap = gs["max_generations"]
            progress.step(label, gs["runs"] * cap)

            def on_gen(k: int, g: int, b: float, term: Any, _label: str = label, _cap: int = cap) -> None:
                progress.advance(_label, 1 if not term.done else _cap - g)

            results = optimize(gs, store, runner("train"), resume=settings_key(gs) in store.experiments(kind), on_generation=on_gen,
                               kind=kind)
            best[opt] = [r.best_weights for r in results]
        done = {c["part"] for c in store.chunks(key, arrays=False)}
        groups = [(REFERENCE, [REFERENCE], [list(as_vector(NAMED[REFERENCE]))])]
        groups += [(opt, [f"{opt}/{k}" for k in range(len(ws))], ws) for opt, ws in best.items()]
        seed = final_seed(settings)
        for suite, trials in (("train", settings["final_trials"]), ("test", settings["test_trials"])):
            progress.step(f"final ({suite})", len(labels(settings)))
            for name, names, ws in groups:
                todo = [i for i, n in enumerate(names) if final_part(n, suite) not in done]
                progress.advance(f"final ({suite})", len(names) - len(todo))
                if not todo:
                    continue
                t0 = time.perf_counter()
                W = np.array([ws[i] for i in todo], dtype=np.float64)
                out = runner(suite).missions(W, trials=trials, seed=seed, trial_offset=0)
                wall = (time.perf_counter() - t0) / len(todo)
                for a, i in enumerate(todo):
                    store.add_chunk(key, final_part(names[i], suite), 0,
                                    run={"label": names[i], "optimizer": name, "suite": suite, "weights": [float(v) for v in ws[i]],
                                         "conflicts": True},
                                    seed=seed, trial_offset=0, missions={k: v[a] for k, v in zip(MISSION_ARRAYS, out)}, wall_s=wall)
                progress.advance(f"final ({suite})", len(todo))
        fronts = front_labels(settings)
        if fronts:
            progress.step("fronts", len(fronts))
            runs = sorted(store.runs(optimizer_key(settings, key, "nsga2")), key=lambda r: r["idx"])
            for label in fronts:
                W = (as_vector(NAMED[REFERENCE])[None, :] if label == REFERENCE
                     else last_front(store.last_generation(runs[int(label)]["id"])["state"])[0])
                have = len(store.chunks(key, front_part(label), arrays=False))
                if have < len(W):
                    t0 = time.perf_counter()
                    out = runner("train").missions_and_messages(W[have:], trials=settings["front_trials"], seed=front_seed(settings),
                                                                trial_offset=0)
                    wall = (time.perf_counter() - t0) / (len(W) - have)
                    for a, i in enumerate(range(have, len(W))):
                        store.add_chunk(key, front_part(label), i,
                                        run={"label": label, "point": i, "points": len(W), "weights": [float(v) for v in W[i]],
                                             "conflicts": True},
                                        seed=front_seed(settings), trial_offset=0, missions={k: v[a] for k, v in zip(FRONT_ARRAYS, out)},
                                        wall_s=wall)
                progress.advance("fronts", 1)
    finally:
        for r in runners.values():
            r.close()
        store.end_session()
    return key
