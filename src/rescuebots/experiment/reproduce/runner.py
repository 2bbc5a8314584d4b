"""Running a reproduction (or resuming it) into the store: each regime's trials study, its GA runs
(and the other optimisers), then its evaluations, chunk by chunk."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.engine.pack import pack
from rescuebots.experiment.reproduce.spec import (
    GA_KINDS,
    evaluation_plan,
    ga_settings,
    option,
    reproduce_settings,
    suite_tags,
    trials_of,
)
from rescuebots.model.weights import load_weights
from rescuebots.optim.loop import optimize
from rescuebots.runs.kinds import Progress, open_experiment, settings_key
from rescuebots.scenarios.regimes import get_regime
from rescuebots.store import Store
from rescuebots.experiment.reproduce.spec import OPTIMIZER_ARMS, arm_settings


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every evaluation of the reproduction ``key`` is stored in full."""
    return all(sum(c["trials"] for c in store.chunks(key, label, arrays=False)) == trials_of(settings, tag)
               for label, _, _, tag, _ in evaluation_plan(settings))


def run_reproduce(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                  progress: Progress | None = None, command: str = "reproduce") -> str:
    """Run (or resume) the experiment into ``store``; returns its key.

    The suites' scenarios are kept in the store (as their files give them; each regime is applied
    on top, and recorded in the settings), every mission's result too, and the time of this
    process is added to the experiment's sessions as it goes (a killed run keeps the time up to
    its last commit). Each regime runs whole before the next: its trials study, its GA runs (and
    other optimisers), then its evaluations. No optimiser is ever given a runner on a held-out
    suite: those are scored only in the final evaluations.
    """
    from rescuebots.experiment.reproduce.robust import trials_study
    from rescuebots.runs.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, suite, tests = reproduce_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("reproduce") and is_finished(store, key, settings):
        return key  # the same experiment, already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="reproduce")
    suites = {"train": suite} | {tag: t for tag, t in zip(suite_tags(settings)[1:], tests)}
    store.add_suite(settings["suite_hash"], suite.scenarios)
    for h, t in zip(settings["test_suite_hashes"], tests):
        store.add_suite(h, t.scenarios)
    packed: dict[tuple[str, str], Any] = {}
    store.begin_session(key, command)
    best: dict[str, list[float]] = {}
    runners: dict[tuple[str, str, Any], Any] = {}

    def runner(regime: str, conflicts: Any, which: str = "train") -> Any:
        ck = tuple(conflicts) if isinstance(conflicts, list) else conflicts
        if (regime, which, ck) not in runners:
            if (regime, which) not in packed:
                packed[regime, which] = pack(list(get_regime(regime).apply_all(suites[which].scenarios)))
            p = packed[regime, which]
            runners[regime, which, ck] = DaskRunner(p, conflicts, dask) if dask else LocalRunner(p, conflicts)
        return runners[regime, which, ck]

    def optimise(gs: dict[str, Any], label: str, kind: str) -> list[Any]:
        progress.step(label, gs["runs"] * gs["max_generations"])

        def on_gen(k: int, g: int, b: float, term: Any, _cap: int = gs["max_generations"]) -> None:
            progress.advance(label, 1 if not term.done else _cap - g)

        return optimize(gs, store, runner(gs["regime"], gs["conflicts"]), resume=settings_key(gs) in store.experiments(kind),
                        on_generation=on_gen, kind=kind)

    try:
        plan = evaluation_plan(settings)
        for regime in settings["regime"]:
            trials = settings["ga_trials"]
            if trials == 0:
                progress.step(f"{regime}: trials study", 1)
                trials = trials_study(store, key, runner(regime, True), settings["seed"], label=f"{regime}/trials-study",
                                      design=option(settings, "study_design"), objective=option(settings, "objective"))["chosen"]
                progress.advance(f"{regime}: trials study", 1)
            for label, conflicts in GA_KINDS.items():
                results = optimise(ga_settings(settings, conflicts, trials, regime) | {"parent": key}, f"{regime}: {label}",
                                   f"reproduce-{label}")
                best[f"{regime}/{label}"] = min(results, key=lambda r: r.best_score).best_weights
            if option(settings, "optimizer_runs"):
                for arm in OPTIMIZER_ARMS:
                    results = optimise(arm_settings(settings, arm, trials, regime) | {"parent": key}, f"{regime}: opt {arm}",
                                       f"reproduce-opt-{arm}")
                    best[f"{regime}/opt-{arm}"] = min(results, key=lambda r: r.best_score).best_weights
            for label, source, conflicts, which, reg in plan:
                if reg != regime:
                    continue
                w = best[source] if source in best else [float(v) for v in load_weights(source)]
                chunks = store.chunks(key, label, arrays=False)
                total = trials_of(settings, which)
                step = settings["chunk_trials"]
                progress.step(f"eval {label}", total)
                progress.advance(f"eval {label}", sum(c["trials"] for c in chunks))
                for c in range(len(chunks), (total + step - 1) // step):
                    off = c * step
                    n = min(step, total - off)
                    t0 = time.perf_counter()
                    sc, steps, done, fail = runner(regime, conflicts, which).missions(np.array([w]), trials=n, seed=settings["seed"],
                                                                                      trial_offset=off)
                    store.add_chunk(key, label, c, run={"weights": w, "conflicts": conflicts}, seed=settings["seed"], trial_offset=off,
                                    missions={"scores": sc[0], "steps": steps[0], "done": done[0], "failures": fail[0]},
                                    wall_s=time.perf_counter() - t0)
                    progress.advance(f"eval {label}", n)
    finally:
        for r in runners.values():
            r.close()
        store.end_session()
    return key
