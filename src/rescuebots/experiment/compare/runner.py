"""Running a comparison (or resuming it) into the store, arm by condition, chunk by chunk, on
common random numbers."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.engine.pack import pack
from rescuebots.experiment.compare.spec import (
    ARMS,
    arm_weights,
    compare_settings,
    condition_suite,
    conditions,
)
from rescuebots.runs.kinds import Progress
from rescuebots.store import Store

#: What a chunk keeps of each mission (the runner's arrays, in its order).
MISSION_ARRAYS = ("scores", "steps", "done", "failures", "messages", "bytes")


def is_finished(store: Store, key: str, settings: dict[str, Any]) -> bool:
    """Whether every arm under every condition of the comparison ``key`` is stored in full."""
    got: dict[tuple[str, str], int] = {}
    for c in store.chunks(key, arrays=False):
        got[(c["arm"], c["condition"])] = got.get((c["arm"], c["condition"]), 0) + c["trials"]
    return all(got.get((a, cd.label), 0) == settings["trials"] for a in settings["arms"] for cd in conditions(settings))


def run_compare(preset: str | dict[str, Any], store: Store, *, resume: bool = False, dask: str | None = None,
                progress: Progress | None = None, command: str = "compare") -> str:
    """Run (or resume) the comparison into ``store``; returns its key."""
    from rescuebots.runs.kinds import open_experiment, settings_key
    from rescuebots.runs.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings, suite = compare_settings(preset)
    key = settings_key(settings)
    if not resume and key in store.experiments("compare") and is_finished(store, key, settings):
        return key  # already whole in the store: nothing to simulate
    key = open_experiment(store, settings, resume, kind="compare")
    store.add_suite(settings["suite_hash"], suite.scenarios)
    store.begin_session(key, command)
    runner: Any = None
    done: dict[tuple[str, str], int] = {}
    for c in store.chunks(key, arrays=False):
        done[(c["arm"], c["condition"])] = max(done.get((c["arm"], c["condition"]), -1), c["chunk"])
    total, step = settings["trials"], settings["chunk_trials"]
    n_chunks = (total + step - 1) // step
    try:
        for cond in conditions(settings):
            packed = pack(condition_suite(suite, cond, settings["regime"]))
            progress.step(cond.label, len(settings["arms"]) * total)
            for arm in settings["arms"]:
                allocator = ARMS[arm][0]
                w = arm_weights(settings, arm)
                first = done.get((arm, cond.label), -1) + 1
                progress.advance(cond.label, min(total, first * step))
                if first >= n_chunks:
                    continue
                if runner is None:
                    runner = DaskRunner(packed, True, dask, allocator=allocator) if dask else LocalRunner(packed, True, allocator)
                runner.packed, runner.allocator = packed, allocator  # one runner (one cluster) for every job
                for ch in range(first, n_chunks):
                    off = ch * step
                    n = min(step, total - off)
                    t0 = time.perf_counter()
                    out = runner.missions_and_messages(np.array([w]), trials=n, seed=settings["seed"], trial_offset=off)
                    run = {"arm": arm, "condition": cond.label, "allocator": allocator, "weights": w, "conflicts": True, "loss": cond.loss,
                           "range": cond.crange}
                    store.add_chunk(key, f"{arm}/{cond.label}", ch, run=run, seed=settings["seed"], trial_offset=off,
                                    missions=dict(zip(MISSION_ARRAYS, (a[0] for a in out))), wall_s=time.perf_counter() - t0)
                    progress.advance(cond.label, n)
    finally:
        if runner is not None:
            runner.close()
        store.end_session()
    return key
