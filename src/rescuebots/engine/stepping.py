"""A mission advanced ``k`` steps at a time: the base of a stepping API (Gymnasium, PettingZoo).

    m = SteppedMission(load_named_scenario("cart"), load_weights("intuitive"), seed=3)
    while not m.done:
        m.step(37)          # one compiled call runs 37 steps
    m.result()              # the same MissionResult as run_mission(..., seed=3)

The state (:class:`rescuebots.engine.state.Mission`) holds everything a mission needs between two
steps, its random streams included, so a mission stepped 1 or 37 steps at a time equals the one run
to its end in one call, and :meth:`SteppedMission.copy` gives a mission that replays the same
future. Per step there is no Python: each :meth:`~SteppedMission.step` is one compiled call.
"""

from __future__ import annotations

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import (
    ConflictsLike,
    MissionResult,
    WeightsLike,
    _seed,
    _trial,
    _weights,
    allocator_index,
    conflict_label,
    conflict_mask,
    mission_result,
)
from rescuebots.engine.allocators import registry
from rescuebots.engine.mission import advance_for, finished
from rescuebots.engine.pack import pack
from rescuebots.engine.state import copy_mission, new_mission, outputs, without_grids
from rescuebots.model.scenario import Scenario
from rescuebots.model.weights import as_mapping


class SteppedMission:
    """One mission, advanced step by step.

    Args:
        scenario: The scenario.
        weights: The seven weights, shape (7,).
        conflicts: Which conflict decisions busy robots make (MODEL.md 9): True, False or decision names
            (see :func:`rescuebots.engine.api.run_mission`).
        seed: As for :func:`rescuebots.engine.api.run_mission`.
        trial: As for :func:`rescuebots.engine.api.run_mission`.
        trace: Record every step and event (see :class:`rescuebots.engine.api.Trace`).
        allocator: The allocation policy (see :func:`rescuebots.engine.api.run_mission`).
        grids: False makes every spatial grid one cell, so that each question of what is near looks
            at everything (slower for large teams; the same mission: the reference for the grids).

    Attributes:
        state: The :class:`~rescuebots.engine.state.Mission` (read it; the arrays are live).
    """

    def __init__(self, scenario: Scenario, weights: WeightsLike, *, conflicts: ConflictsLike = True, seed: int = 0, trial: int = 0,
                 trace: bool = False, allocator: str = "immune", grids: bool = True) -> None:
        self.scenario = scenario
        mask = conflict_mask(conflicts)
        self.seed, self.trial, self.conflicts, self.trace_on = int(seed), int(trial), conflict_label(mask), bool(trace)
        self.weights = _weights(weights)[0]
        number = allocator_index(allocator)
        self.allocator = allocator
        self._advance = advance_for(registry.group_key())
        p = pack([scenario])
        work = np.empty(K.work_size(p.sf, p.si, 0), dtype=np.int32)
        self.state = new_mission(0, self.weights, _seed(seed), np.int64(_trial(trial)), np.int64(mask),
                                 number, registry.policies()[number].flags, self.trace_on, K.suite_record(p), K.NCOUNT, work)
        if not grids:
            without_grids(self.state)
        self._t = 0
        self._done = False

    @property
    def t(self) -> int:
        """Steps simulated so far."""
        return self._t

    @property
    def done(self) -> bool:
        """Whether the mission has ended: every part delivered, or the step limit reached."""
        return self._done or self._t >= self.scenario.limits.step_limit

    def step(self, k: int = 1) -> int:
        """Advance ``k`` steps (fewer if the mission ends); returns the steps taken."""
        if k < 1:
            raise ValueError("k must be at least 1")
        before = self._t
        self._advance(self.state, int(k))
        self._t, self._done = finished(self.state)
        return self._t - before

    def copy(self) -> SteppedMission:
        """An independent mission in the same state: stepped alike, it gives the same future."""
        other = object.__new__(SteppedMission)
        other.__dict__ = dict(self.__dict__)
        other.state = copy_mission(self.state)
        return other

    def result(self) -> MissionResult:
        """The mission's result so far (final once :attr:`done`), as :func:`run_mission` gives it."""
        t, ndone, deliv, st_time, count, *log = outputs(self.state)
        return mission_result(self.scenario, int(t), int(ndone) == len(self.scenario.parts), deliv, st_time, count,
                              tuple(log) if self.trace_on else None, seed=self.seed, trial=self.trial,
                              conflicts=self.conflicts, weights=as_mapping(self.weights), allocator=self.allocator)
