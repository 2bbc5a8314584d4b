"""The paper's experiment (section 4.2; MODEL.md section 13), stored step by step.

1. The GA with conflict resolution, ``ga_runs`` times (the paper: fifteen).
2. The best weight set of those runs, ``final_trials`` trials of the suite, with conflict resolution.
3. The GA without conflict resolution, ``ga_runs`` times.
4. Its best weight set, ``final_trials`` trials, without conflict resolution.
5. The intuitive weights (Table 1), ``final_trials`` trials, without conflict resolution.
6. The intuitive weights, ``final_trials`` trials, with conflict resolution.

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
    "paper": {"suite": "paper50", "ga_runs": 15, "population": 20, "max_generations": 30, "ga_trials": 1,
              "final_trials": 1000, "chunk_trials": 100, "seed": 2013},
    "quick": {"suite": "smoke", "ga_runs": 3, "population": 10, "max_generations": 6, "ga_trials": 1,
              "final_trials": 40, "chunk_trials": 20, "seed": 2013},
}

#: The four evaluations: label -> (weights source, conflicts).
EVALUATIONS: dict[str, tuple[str, bool]] = {
    "ga-cr": ("ga-cr", True),
    "ga-nocr": ("ga-nocr", False),
    "intuitive-nocr": ("intuitive", False),
    "intuitive-cr": ("intuitive", True),
}
GA_KINDS = {"ga-cr": True, "ga-nocr": False}


#: Bounds of a preset's settings: (least, most). Seeds fit SQLite's and the engine's integers.
BOUNDS: dict[str, tuple[int, int]] = {
    "ga_runs": (1, 1000), "population": (2, 10_000), "max_generations": (1, 100_000), "ga_trials": (1, 10_000),
    "final_trials": (1, 1_000_000), "chunk_trials": (1, 100_000), "seed": (0, 2**63 - 1),
}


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
        RescueError: for an unknown name, a missing file, an unknown key, a bad value or an unknown
            suite, naming the file and the field.
    """
    from rescuebots.errors import RescueError
    from rescuebots.scenarios.library import load_suite

    out, data = read_preset(spec, PRESETS, "quick")
    keys = [k for k in out if k != "preset"]
    for k, v in data.items():
        if not isinstance(k, str) or k not in keys:
            raise RescueError(f"unknown key; use base or one of {', '.join(keys)}", source=spec, field=str(k))
        if k == "suite":
            if not isinstance(v, str) or not 0 < len(v) <= 4096:
                raise RescueError("must be a suite name or path", source=spec, field=k)
        else:
            lo, hi = BOUNDS[k]
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise RescueError(f"must be a whole number from {lo} to {hi:,} (got {v!r})", source=spec, field=k)
        out[k] = v
    try:
        load_suite(out["suite"])
    except RescueError as e:
        raise RescueError(f"{e.detail} ({e.source})" if e.source and e.source != out["suite"] else e.detail, source=spec, field="suite") from None
    return out


def reproduce_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], Suite]:
    """The settings of a preset (a name, or a mapping with the keys of :data:`PRESETS`)."""
    p = load_preset(preset) if isinstance(preset, str) else dict(preset)
    suite = load_suite(p["suite"])
    p.setdefault("preset", "custom")
    p["suite_hash"] = suite_hash(suite.scenarios)
    p["n_scenarios"] = len(suite)
    return p, suite


def ga_settings(settings: dict[str, Any], conflicts: bool) -> dict[str, Any]:
    """The optimiser settings of one GA step."""
    return {
        "suite": settings["suite"], "suite_hash": settings["suite_hash"], "conflicts": conflicts, "optimizer": "ga",
        "runs": settings["ga_runs"], "population": settings["population"], "max_generations": settings["max_generations"],
        "trials": settings["ga_trials"], "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1, "rel_tol": 0.01,
        "window": 3, "seed": settings["seed"] + (0 if conflicts else 1),
    }


@dataclass
class Progress:
    """Progress callbacks: ``step(label, total)`` starts a step, ``advance(label, n)`` moves it."""

    step: Callable[[str, int], None] = lambda label, total: None
    advance: Callable[[str, int], None] = lambda label, n: None


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every evaluation of the reproduction ``key`` is stored in full."""
    return all(sum(c["trials"] for c in store.evaluation_chunks(key, label)) == settings["final_trials"] for label in EVALUATIONS)


def run_reproduce(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                  progress: Progress | None = None, command: str = "reproduce") -> str:
    """Run (or resume) the experiment into ``store``; returns its key.

    The suite's scenarios are kept in the store, every mission's result too, and the time of this
    process is added to the experiment's sessions as it goes (a killed run keeps the time up to its
    last commit).
    """
    from rescuebots.optim.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, suite = reproduce_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("reproduce") and is_finished(store, key, settings):
        return key  # the same experiment, already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="reproduce")
    store.add_suite(settings["suite_hash"], suite.scenarios)
    store.begin_session(key, command)
    packed = pack(list(suite.scenarios))
    best: dict[str, list[float]] = {}
    runners: dict[bool, Any] = {}

    def runner(conflicts: bool) -> Any:
        if conflicts not in runners:
            runners[conflicts] = DaskRunner(packed, conflicts, dask) if dask else LocalRunner(packed, conflicts)
        return runners[conflicts]

    try:
        for label, conflicts in GA_KINDS.items():
            gs = ga_settings(settings, conflicts) | {"parent": key}
            kind = f"reproduce-{label}"
            progress.step(label, gs["runs"] * gs["max_generations"])

            def on_gen(k: int, g: int, b: float, term: Any, _label: str = label, _cap: int = gs["max_generations"]) -> None:
                progress.advance(_label, 1 if not term.done else _cap - g)

            results = optimize(gs, store, runner(conflicts), resume=settings_key(gs) in store.experiments(kind),
                               on_generation=on_gen, kind=kind)
            top = min(results, key=lambda r: r.best_score)
            best[label] = top.best_weights
        for label, (source, conflicts) in EVALUATIONS.items():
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
                sc, steps, done, fail = runner(conflicts).missions(np.array([w]), trials=n, seed=settings["seed"], trial_offset=off)
                store.add_evaluation(key, label, c, w, conflicts, settings["seed"], off, sc[0], steps[0], done[0], fail[0],
                                     time.perf_counter() - t0)
                progress.advance(f"eval {label}", n)
    finally:
        for r in runners.values():
            r.close()
        store.end_session()
    return key
