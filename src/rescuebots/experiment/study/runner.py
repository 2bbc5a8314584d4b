"""Running a study (or resuming it) into the store, cell by cell, chunk by chunk, on common random
numbers; and reading its cells back."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from rescuebots.experiment.study.design import (
    base_suite,
    cell_label,
    cell_scenarios,
    cells,
    run_of,
)
from rescuebots.experiment.study.spec import load_study
from rescuebots.scenarios.regimes import LEGACY, get_regime


@dataclass
class Cell:
    """One cell's stored missions, each array (trials, scenarios); ``counters`` (trials, scenarios, counters)."""

    index: int
    levels: dict[str, Any]
    scores: np.ndarray
    steps: np.ndarray
    done: np.ndarray
    failures: np.ndarray
    counters: np.ndarray
    wall_s: float

#: What a chunk keeps of each mission (the runner's arrays, in its order).
MISSION_ARRAYS = ("scores", "steps", "done", "failures", "counters")


def run_study(spec: str | dict[str, Any], store: Any, *, resume: bool = False, dask: str | None = None, progress: Any = None,
              command: str = "study", stop_after: Callable[[int], bool] | None = None) -> str:
    """Run (or resume) the study into ``store``; returns its key.

    Args:
        spec: A shipped name or a file (see :func:`load_study`), or settings it returned.
        store: The experiment store (:class:`rescuebots.store.Store`).
        resume: Continue the study stored in ``store``.
        dask: A Dask scheduler address, or ``local``.
        progress: :class:`rescuebots.experiment.reproduce.Progress` hooks.
        stop_after: Called with the number of chunks committed in this session; True stops the
            run there (as a kill would; for tests).
    """
    from rescuebots.engine.pack import pack, suite_hash
    from rescuebots.runs.kinds import Progress, open_experiment, settings_key
    from rescuebots.runs.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings = load_study(spec) if isinstance(spec, str) else dict(spec)
    settings["regime"] = get_regime(settings.get("regime", LEGACY), field="regime").name
    base = base_suite(settings)
    settings["suite_hash"] = suite_hash(base)
    settings["n_scenarios"] = len(base)
    key = settings_key(settings)
    all_cells = cells(settings)
    total, step = settings["trials"], settings["chunk_trials"]
    n_chunks = (total + step - 1) // step
    if not resume and key in store.experiments("study") and is_finished(store, key, settings):
        return key
    key = open_experiment(store, settings, resume, kind="study")
    store.add_suite(settings["suite_hash"], base)
    store.begin_session(key, command)
    done: dict[int, int] = {}
    for c in store.chunks(key, arrays=False):
        done[c["cell"]] = max(done.get(c["cell"], -1), c["chunk"])
    label = f"study {settings['name']}"
    progress.step(label, len(all_cells) * total)
    runner: Any = None
    cache: dict[Any, Any] = {}
    committed = 0
    try:
        for ci, levels in enumerate(all_cells):
            first = done.get(ci, -1) + 1
            progress.advance(label, min(total, first * step))
            if first >= n_chunks:
                continue
            allocator, w, conflicts = run_of(settings, levels)
            packed = pack(cell_scenarios(settings, base, levels, cache=cache))
            if runner is None:
                runner = DaskRunner(packed, conflicts, dask, allocator=allocator) if dask else LocalRunner(packed, conflicts, allocator)
            runner.packed, runner.allocator, runner.conflicts = packed, allocator, conflicts
            for ch in range(first, n_chunks):
                off = ch * step
                n = min(step, total - off)
                t0 = time.perf_counter()
                out = runner.missions_and_counters(np.array([w]), trials=n, seed=settings["seed"], trial_offset=off)
                run = {"cell": ci, "levels": levels, "allocator": allocator, "weights": w, "conflicts": conflicts}
                store.add_chunk(key, str(ci), ch, run=run, seed=settings["seed"], trial_offset=off,
                                missions=dict(zip(MISSION_ARRAYS, (a[0] for a in out))), wall_s=time.perf_counter() - t0)
                progress.advance(label, n)
                committed += 1
                if stop_after is not None and stop_after(committed):
                    return key
    finally:
        if runner is not None:
            runner.close()
        store.end_session()
    return key


def is_finished(store: Any, key: str, settings: dict[str, Any]) -> bool:
    """Whether every cell of the study ``key`` is stored in full."""
    got: dict[int, int] = {}
    for c in store.chunks(key, arrays=False):
        got[c["cell"]] = got.get(c["cell"], 0) + c["trials"]
    return all(got.get(i, 0) == settings["trials"] for i in range(len(cells(settings))))


def load_cells(store: Any, key: str, settings: dict[str, Any]) -> list[Cell]:
    """Every cell of a finished study, from the store.

    Raises:
        RescueError: when a cell is not stored in full (the study was stopped: resume it).
    """
    chunks: dict[int, list[dict[str, Any]]] = {}
    for c in store.chunks(key):
        chunks.setdefault(c["cell"], []).append(c)
    out = []
    for i, levels in enumerate(cells(settings)):
        got = sorted(chunks.get(i, []), key=lambda c: c["chunk"])
        if sum(c["trials"] for c in got) != settings["trials"]:
            from rescuebots.experiment.findings import unfinished

            raise unfinished(store, key, "study", f"cell {cell_label(levels)}")
        arr = {k: np.concatenate([np.asarray(c[k], dtype=np.int64) for c in got]) for k in ("scores", "steps", "done", "failures", "counters")}
        out.append(Cell(i, levels, arr["scores"], arr["steps"], arr["done"].astype(bool), arr["failures"], arr["counters"],
                        float(sum(c["wall_s"] for c in got))))
    return out
