"""The mission engine: compiled (numba) over struct-of-arrays state, batches on all cores."""

import rescuebots._jitcache  # noqa: F401 - before anything compiled is imported: the cache folder
from rescuebots.engine.api import (
    CONFLICT_DECISIONS,
    Evaluation,
    MissionResult,
    Trace,
    conflict_mask,
    evaluate,
    evaluate_packed,
    run_mission,
)
from rescuebots.engine.kernel import COUNTER_NAMES, EVENT_NAMES, STATE_NAMES
from rescuebots.engine.pack import PackedSuite, pack

__all__ = ["CONFLICT_DECISIONS", "COUNTER_NAMES", "EVENT_NAMES", "STATE_NAMES", "Evaluation", "MissionResult", "PackedSuite", "Trace", "conflict_mask", "evaluate", "evaluate_packed", "pack", "run_mission"]
