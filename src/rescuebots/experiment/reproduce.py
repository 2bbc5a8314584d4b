"""The paper's experiment (section 4.2; MODEL.md section 13), stored step by step.

1. The GA with conflict resolution, ``ga_runs`` times (the paper: fifteen).
2. The best weight set of those runs, ``final_trials`` trials of the suite, with conflict resolution.
3. The GA without conflict resolution, ``ga_runs`` times.
4. Its best weight set, ``final_trials`` trials, without conflict resolution.
5. The intuitive weights (Table 1), ``final_trials`` trials, without conflict resolution.
6. The intuitive weights, ``final_trials`` trials, with conflict resolution.

The robust edition (preset ``robust``; issue "weights that hold on fresh missions") adds, through
optional settings whose defaults are the paper's (:data:`ROBUST_DEFAULTS`): the GA's trials per
generation chosen by a measured study (``ga_trials: 0``), parents re-evaluated, the winner of each
run chosen on a validation batch, a fixed budget of generations (``converge: 0``), the other
optimisers at the same budget (``optimizer_runs``), and every reported weight set scored also on a
held-out suite (``test_suite``) that no optimiser sees. See :mod:`rescuebots.experiment.robust`.

Every generation of every GA run and every chunk of ``chunk_trials`` trials is committed to the
store before the next begins, so a killed run resumes where it stopped and finishes with the same
numbers. Steps 2, 4, 5 and 6 use one evaluation seed and trials 0 .. final_trials - 1, so the
pairs the paper compares are scored on the same missions. The report is built from the store
alone (:mod:`rescuebots.experiment.report`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from rescuebots.engine.pack import pack, suite_hash
from rescuebots.store import Store
from rescuebots.model.weights import load_weights
from rescuebots.optim.loop import open_experiment, optimize, settings_key
from rescuebots.scenarios.library import Suite, load_suite

PRESETS: dict[str, dict[str, Any]] = {
    "paper": {"suite": "paper50", "test_suite": "test50", "ga_runs": 15, "population": 20, "max_generations": 30, "ga_trials": 1,
              "final_trials": 1000, "chunk_trials": 100, "seed": 2013},
    "quick": {"suite": "smoke", "test_suite": "test50", "ga_runs": 3, "population": 10, "max_generations": 6, "ga_trials": 1,
              "final_trials": 40, "chunk_trials": 20, "seed": 2013},
    "robust": {"suite": "paper50", "test_suite": "test50", "ga_runs": 5, "population": 20, "max_generations": 20, "ga_trials": 0,
               "reevaluate": 1, "validation_trials": 20, "objective": "mean", "converge": 0, "optimizer_runs": 2,
               "final_trials": 500, "chunk_trials": 100, "seed": 2013},
    "robust-quick": {"suite": "smoke", "test_suite": "test50", "ga_runs": 2, "population": 8, "max_generations": 4, "ga_trials": 0,
                     "reevaluate": 1, "validation_trials": 4, "objective": "mean", "converge": 0, "optimizer_runs": 1,
                     "final_trials": 6, "chunk_trials": 6, "seed": 2013},
}
#: The robust edition's settings and their defaults (the paper's experiment): a preset without
#: them is the paper's, and its settings (and so its experiment id) are what they always were.
ROBUST_DEFAULTS: dict[str, Any] = {"test_suite": "", "objective": "mean", "reevaluate": 0, "validation_trials": 0, "converge": 1,
                                   "optimizer_runs": 0}
#: Presets that are smoke tests: their reports say so at the top.
SMOKE_PRESETS = ("quick", "robust-quick")

#: The four evaluations: label -> (weights source, conflicts).
EVALUATIONS: dict[str, tuple[str, bool]] = {
    "ga-cr": ("ga-cr", True),
    "ga-nocr": ("ga-nocr", False),
    "intuitive-nocr": ("intuitive", False),
    "intuitive-cr": ("intuitive", True),
}
GA_KINDS = {"ga-cr": True, "ga-nocr": False}


#: Bounds of a preset's settings: (least, most). Seeds fit SQLite's and the engine's integers.
#: ``ga_trials`` 0 asks the trials study to choose.
BOUNDS: dict[str, tuple[int, int]] = {
    "ga_runs": (1, 1000), "population": (2, 10_000), "max_generations": (1, 100_000), "ga_trials": (0, 10_000),
    "final_trials": (1, 1_000_000), "chunk_trials": (1, 100_000), "seed": (0, 2**63 - 1),
    "reevaluate": (0, 1), "validation_trials": (0, 100_000), "converge": (0, 1), "optimizer_runs": (0, 1000),
}


def option(settings: dict[str, Any], key: str) -> Any:
    """A robust-edition setting of ``settings``, or its default (the paper's)."""
    return settings.get(key, ROBUST_DEFAULTS[key])


def read_preset(spec: str, presets: dict[str, dict[str, Any]], default_base: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """A preset by name, or a preset file's ``base`` preset and the settings it overrides (unchecked).

    Returns:
        ``(settings, overrides)``: the named preset's settings with ``preset`` (its name, or the
        file's stem), and the file's other keys (none for a name).

    Raises:
        RescueError: for an unknown name, a file that is missing, unreadable or not a mapping, or
            an unknown ``base``, naming the file and the field.
    """
    from pathlib import Path

    from rescuebots.errors import RescueError
    from rescuebots.model.io import parse_text, read_text

    if spec in presets:
        return dict(presets[spec]) | {"preset": spec}, {}
    p = Path(spec)
    if not p.exists() and p.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise RescueError(f"unknown preset; use one of {', '.join(presets)} or a .yaml/.json file", source=spec, field="--preset")
    data = parse_text(read_text(p), spec)
    if not isinstance(data, dict):
        raise RescueError("a preset file is a mapping of settings", source=spec)
    data = dict(data)
    base = data.pop("base", default_base)
    if not isinstance(base, str) or base not in presets:
        raise RescueError(f"must be one of {', '.join(presets)}", source=spec, field="base")
    return dict(presets[base]) | {"preset": p.stem}, data


def load_preset(spec: str) -> dict[str, Any]:
    """A preset by name (``paper``, ``quick``) or from a YAML/JSON file, checked in full.

    A file holds ``base`` (``paper`` or ``quick``, default ``quick``) and any keys of
    :data:`PRESETS` to override, e.g. ``{base: paper, ga_runs: 5, final_trials: 200}``. Every
    value is checked against :data:`BOUNDS` and the suite is resolved here, so nothing about the
    settings can fail once the simulation has started.

    Raises:
        RescueError: for an unknown name, a missing file, an unknown key, a bad value, an unknown
            suite, a held-out suite (test50) to train on, or a population the optimisers would
            refuse, naming the file and the field.
    """
    from rescuebots.errors import RescueError
    from rescuebots.scenarios.library import held_out_hashes, load_suite

    from rescuebots.optim.objectives import OBJECTIVES

    out, data = read_preset(spec, PRESETS, "quick")
    keys = list(dict.fromkeys([k for k in out if k != "preset"] + list(ROBUST_DEFAULTS)))
    for k, v in data.items():
        if not isinstance(k, str) or k not in keys:
            raise RescueError(f"unknown key; use base or one of {', '.join(keys)}", source=spec, field=str(k))
        if k in ("suite", "test_suite"):
            if not isinstance(v, str) or not len(v) <= 4096 or (k == "suite" and not v):
                raise RescueError("must be a suite name or path" + (" (empty: none)" if k == "test_suite" else ""), source=spec, field=k)
        elif k == "objective":
            if v not in OBJECTIVES:
                raise RescueError(f"must be one of {', '.join(OBJECTIVES)} (got {v!r})", source=spec, field=k)
        else:
            lo, hi = BOUNDS[k]
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise RescueError(f"must be a whole number from {lo} to {hi:,} (got {v!r})", source=spec, field=k)
        out[k] = v
    # what the optimisers themselves would refuse, minutes into the run
    if option(out, "reevaluate") and out["population"] <= 5:
        raise RescueError(f"must exceed the GA's five parents with reevaluate: 1 (got {out['population']})", source=spec, field="population")
    if option(out, "optimizer_runs") and out["population"] < 4:
        raise RescueError(f"must be at least 4 for NSGA-II in the optimiser comparison (optimizer_runs; got {out['population']})",
                          source=spec, field="population")
    hashes: dict[str, str] = {}
    for k in ("suite", "test_suite"):
        if not out.get(k):
            continue
        try:
            hashes[k] = suite_hash(load_suite(out[k]).scenarios)
        except RescueError as e:
            raise RescueError(f"{e.detail} ({e.source})" if e.source and e.source != out[k] else e.detail, source=spec, field=k) from None
    held = held_out_hashes()
    if hashes["suite"] in held:  # refused here, not by the first optimiser after minutes of simulation
        name = held[hashes["suite"]]
        raise RescueError(f"{out['suite']} is " + ("a held-out suite" if out["suite"] == name else f"the held-out suite {name}")
                          + ", kept for testing: no optimiser trains on it; train on paper50 or your own suite", source=spec, field="suite")
    if hashes.get("test_suite") == hashes["suite"]:
        raise RescueError("is the training suite itself; a held-out suite must be another (e.g. test50)", source=spec, field="test_suite")
    return out


def reproduce_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], Suite, Suite | None]:
    """The settings of a preset (a name, or a mapping with the keys of :data:`PRESETS`), its
    training suite and its held-out test suite (None without one)."""
    p = load_preset(preset) if isinstance(preset, str) else dict(preset)
    suite = load_suite(p["suite"])
    p.setdefault("preset", "custom")
    p["suite_hash"] = suite_hash(suite.scenarios)
    p["n_scenarios"] = len(suite)
    test = None
    if option(p, "test_suite"):
        test = load_suite(p["test_suite"])
        p["test_suite_hash"] = suite_hash(test.scenarios)
    return p, suite, test


def ga_settings(settings: dict[str, Any], conflicts: bool, trials: int | None = None) -> dict[str, Any]:
    """The optimiser settings of one GA step (``trials``: the GA's trials, when the study chose them)."""
    out = {
        "suite": settings["suite"], "suite_hash": settings["suite_hash"], "conflicts": conflicts, "optimizer": "ga",
        "runs": settings["ga_runs"], "population": settings["population"], "max_generations": settings["max_generations"],
        "trials": trials or settings["ga_trials"], "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1,
        "rel_tol": 0.01 if option(settings, "converge") else 0.0, "window": 3, "seed": settings["seed"] + (0 if conflicts else 1),
    }
    # the robust settings, only where they differ from the paper's (so the paper's GA keeps its id)
    out |= {k: settings[k] for k in ("objective", "reevaluate", "validation_trials") if option(settings, k) != ROBUST_DEFAULTS[k]}
    if option(settings, "validation_trials"):
        out["validation_seed"] = settings["seed"]  # one validation batch for every GA and optimiser of the experiment
    return out


def evaluation_plan(settings: dict[str, Any]) -> list[tuple[str, str, bool, str]]:
    """Every final evaluation of a reproduction: (label, weights source, conflicts, suite) with
    suite ``"train"`` or ``"test"``. The paper's four on the training suite come first; with a
    test suite each is repeated on it (label ``test:...``); with the optimiser comparison, each
    optimiser's winner (with conflict resolution) joins on both."""
    from rescuebots.experiment.robust import OPTIMIZER_ARMS

    plan = [(label, source, conflicts, "train") for label, (source, conflicts) in EVALUATIONS.items()]
    if option(settings, "optimizer_runs"):
        plan += [(f"opt-{arm}", f"opt-{arm}", True, "train") for arm in OPTIMIZER_ARMS]
    if option(settings, "test_suite"):
        plan += [(f"test:{label}", source, conflicts, "test") for label, source, conflicts, _ in list(plan)]
    return plan


@dataclass
class Progress:
    """Progress callbacks: ``step(label, total)`` starts a step, ``advance(label, n)`` moves it."""

    step: Callable[[str, int], None] = lambda label, total: None
    advance: Callable[[str, int], None] = lambda label, n: None


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every evaluation of the reproduction ``key`` is stored in full."""
    return all(sum(c["trials"] for c in store.evaluation_chunks(key, label)) == settings["final_trials"]
               for label, *_ in evaluation_plan(settings))


def run_reproduce(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                  progress: Progress | None = None, command: str = "reproduce") -> str:
    """Run (or resume) the experiment into ``store``; returns its key.

    The suites' scenarios are kept in the store, every mission's result too, and the time of this
    process is added to the experiment's sessions as it goes (a killed run keeps the time up to its
    last commit). No optimiser is ever given a runner on the test suite: it is scored only in the
    final evaluations.
    """
    from rescuebots.experiment.robust import OPTIMIZER_ARMS, arm_settings, trials_study
    from rescuebots.optim.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, suite, test = reproduce_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("reproduce") and is_finished(store, key, settings):
        return key  # the same experiment, already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="reproduce")
    store.add_suite(settings["suite_hash"], suite.scenarios)
    packed = {"train": pack(list(suite.scenarios))}
    if test is not None:
        store.add_suite(settings["test_suite_hash"], test.scenarios)
        packed["test"] = pack(list(test.scenarios))
    store.begin_session(key, command)
    best: dict[str, list[float]] = {}
    runners: dict[tuple[str, bool], Any] = {}

    def runner(conflicts: bool, which: str = "train") -> Any:
        if (which, conflicts) not in runners:
            p = packed[which]
            runners[which, conflicts] = DaskRunner(p, conflicts, dask) if dask else LocalRunner(p, conflicts)
        return runners[which, conflicts]

    def optimise(gs: dict[str, Any], label: str, kind: str) -> list[Any]:
        progress.step(label, gs["runs"] * gs["max_generations"])

        def on_gen(k: int, g: int, b: float, term: Any, _cap: int = gs["max_generations"]) -> None:
            progress.advance(label, 1 if not term.done else _cap - g)

        return optimize(gs, store, runner(gs["conflicts"]), resume=settings_key(gs) in store.experiments(kind), on_generation=on_gen,
                        kind=kind)

    try:
        trials = settings["ga_trials"]
        if trials == 0:
            progress.step("trials study", 1)
            trials = trials_study(store, key, runner(True), settings["seed"])["chosen"]
            progress.advance("trials study", 1)
        for label, conflicts in GA_KINDS.items():
            results = optimise(ga_settings(settings, conflicts, trials) | {"parent": key}, label, f"reproduce-{label}")
            best[label] = min(results, key=lambda r: r.best_score).best_weights
        if option(settings, "optimizer_runs"):
            for arm in OPTIMIZER_ARMS:
                results = optimise(arm_settings(settings, arm, trials) | {"parent": key}, f"opt {arm}", f"reproduce-opt-{arm}")
                best[f"opt-{arm}"] = min(results, key=lambda r: r.best_score).best_weights
        for label, source, conflicts, which in evaluation_plan(settings):
            w = best[source] if source in best else [float(v) for v in load_weights(source)]
            chunks = store.evaluation_chunks(key, label)
            total = settings["final_trials"]
            step = settings["chunk_trials"]
            progress.step(f"eval {label}", total)
            progress.advance(f"eval {label}", sum(c["trials"] for c in chunks))
            for c in range(len(chunks), (total + step - 1) // step):
                off = c * step
                n = min(step, total - off)
                t0 = time.perf_counter()
                sc, steps, done, fail = runner(conflicts, which).missions(np.array([w]), trials=n, seed=settings["seed"], trial_offset=off)
                store.add_evaluation(key, label, c, w, conflicts, settings["seed"], off, sc[0], steps[0], done[0], fail[0],
                                     time.perf_counter() - t0)
                progress.advance(f"eval {label}", n)
    finally:
        for r in runners.values():
            r.close()
        store.end_session()
    return key
