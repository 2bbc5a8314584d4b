"""Running a landscape (or resuming it) into the store: the map, the confirmation and the slice,
each a block of weight sets at a time, on common random numbers.

Each stage's part of the store (:data:`PARTS`) holds its weight sets' missions in chunks of
``chunk_directions`` sets, arrays of shape (trials, sets, scenarios); the sets of a part are the
references (:data:`~rescuebots.experiment.landscape.design.REFERENCES`) first, then the stage's
directions. The confirmation's directions are chosen from the stored map, and the slice's from the
stored confirmation, so a resumed landscape chooses what the first session did."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.engine.pack import pack
from rescuebots.experiment.landscape import design
from rescuebots.experiment.landscape.spec import landscape_settings
from rescuebots.runs.kinds import Progress
from rescuebots.scenarios.regimes import get_regime
from rescuebots.store import Store

#: The stages' parts in the order they run: (part, stage, suite: ``train`` or ``test``).
PARTS = (("map/train", "map", "train"), ("map/test", "map", "test"), ("confirm/train", "confirm", "train"),
         ("confirm/test", "confirm", "test"), ("slice/train", "slice", "train"))

#: What a chunk keeps of each mission (the runner's arrays, in its order).
MISSION_ARRAYS = ("scores", "steps", "done", "failures")


def trials_of(settings: dict[str, Any], part: str) -> tuple[int, int]:
    """A part's trials: ``(first trial, how many)``. The confirmation's trials follow the map's (fresh
    ones); the slice's are the map's first (common with it)."""
    s = settings
    return {"map/train": (0, s["trials"]), "map/test": (0, s["test_trials"]), "confirm/train": (s["trials"], s["confirm_trials"]),
            "confirm/test": (s["test_trials"], s["confirm_test_trials"]), "slice/train": (0, s["slice_trials"])}[part]


def n_sets(settings: dict[str, Any], stage: str) -> int:
    """How many weight sets a stage scores (the references included)."""
    k = len(design.REFERENCES)
    return {"map": k + settings["directions"], "confirm": k + settings["confirm"], "slice": settings["slice"] ** 2}[stage]


def part_arrays(store: Store, key: str, part: str) -> tuple[dict[str, np.ndarray], list[dict[str, Any]]]:
    """A part's stored missions, each array int64 (sets, trials, scenarios) in set order, and its
    chunks (without arrays, in chunk order)."""
    chunks = sorted(store.chunks(key, part), key=lambda c: c["chunk"])
    if not chunks:
        return {}, []
    arrays = {k: np.concatenate([np.asarray(c[k], dtype=np.int64) for c in chunks], axis=1).transpose(1, 0, 2) for k in MISSION_ARRAYS}
    return arrays, [{k: v for k, v in c.items() if k not in MISSION_ARRAYS} for c in chunks]


def mean_S(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """Each set's mean suite score over its trials, float64 (sets,)."""
    return arrays["scores"].sum(axis=2).mean(axis=1)


def stage_sets(settings: dict[str, Any], stage: str, store: Store, key: str) -> tuple[np.ndarray, dict[str, Any]]:
    """A stage's weight sets, float64 (sets, 7), and what chose them (JSON, kept with each chunk).

    The map's are the references and the Sobol directions; the confirmation's, the references and
    the ``confirm`` best directions of the stored map on the training suite; the slice's, the grid
    round the best confirmed direction (by the confirmation's fresh training trials).
    """
    refs = design.reference_weights()
    D = design.directions(settings["directions"], settings["seed"])
    k = len(refs)
    if stage == "map":
        return np.vstack([refs, D]), {}
    m, _ = part_arrays(store, key, "map/train")
    if stage == "confirm":
        chosen = design.best_directions(mean_S(m)[k:], settings["confirm"])
        return np.vstack([refs, D[chosen]]), {"chosen": [int(i) for i in chosen]}
    c, cchunks = part_arrays(store, key, "confirm/train")
    chosen = np.asarray(cchunks[0]["chosen"], dtype=np.int64)
    centre = int(chosen[int(design.best_directions(mean_S(c)[k:], 1)[0])])
    tenth = design.best_directions(mean_S(m)[k:], max(2, settings["directions"] // 10))
    e1, e2 = design.slice_axes(D[centre], refs[0], D[tenth])
    W, _ = design.slice_grid(D[centre], e1, e2, settings["slice"])
    return W, {"centre": centre, "e1": [float(v) for v in e1], "e2": [float(v) for v in e2]}


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every stage of the landscape ``key`` is stored in full."""
    got: dict[str, int] = {}
    for c in store.chunks(key, arrays=False):
        got[c["part"]] = got.get(c["part"], 0) + c["rows"][1] - c["rows"][0]
    return all(got.get(part, 0) == n_sets(settings, stage) for part, stage, _ in PARTS)


def run_landscape(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                  progress: Progress | None = None, command: str = "landscape") -> str:
    """Run (or resume) the landscape into ``store``; returns its key."""
    from rescuebots.runs.kinds import open_experiment, settings_key
    from rescuebots.runs.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, train, test = landscape_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("landscape") and is_finished(store, key, settings):
        return key  # already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="landscape")
    store.add_suite(settings["suite_hash"], train)
    store.add_suite(settings["test_hash"], test)
    regime = get_regime(settings["regime"])
    packed = {"train": pack(regime.apply_all(train)), "test": pack(regime.apply_all(test))}
    store.begin_session(key, command)
    runner: Any = None
    step = settings["chunk_directions"]
    try:
        for part, stage, suite in PARTS:
            done = {c["chunk"] for c in store.chunks(key, part, arrays=False)}
            W, chose = stage_sets(settings, stage, store, key)
            first, trials = trials_of(settings, part)
            n_chunks = (len(W) + step - 1) // step
            progress.step(part, len(W))
            progress.advance(part, min(len(W), len(done) * step))
            for ch in range(n_chunks):
                if ch in done:
                    continue
                if runner is None:
                    runner = DaskRunner(packed[suite], True, dask) if dask else LocalRunner(packed[suite], True)
                runner.packed = packed[suite]  # one runner (one cluster) for every part
                a, b = ch * step, min(len(W), (ch + 1) * step)
                t0 = time.perf_counter()
                out = runner.missions(W[a:b], trials=trials, seed=settings["seed"], trial_offset=first)
                run = {"stage": stage, "suite": suite, "rows": [a, b], "weights": W[a:b].tolist(), "conflicts": True} | chose
                store.add_chunk(key, part, ch, run=run, seed=settings["seed"], trial_offset=first,
                                missions={k: np.asarray(v).transpose(1, 0, 2) for k, v in zip(MISSION_ARRAYS, out)},
                                wall_s=time.perf_counter() - t0)
                progress.advance(part, b - a)
    finally:
        if runner is not None:
            runner.close()
        store.end_session()
    return key
