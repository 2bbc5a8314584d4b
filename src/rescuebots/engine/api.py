"""The engine's Python API: :func:`run_mission` (one mission, optionally traced) and
:func:`evaluate` (a suite under one or more weight sets, many trials, in parallel).

The conflict switch ``conflicts`` (MODEL.md 9) of each call is True (every decision of
:data:`CONFLICT_DECISIONS`), False (none) or an iterable of decision names; the engine takes it as
a bit mask (:func:`conflict_mask`) and intersects it with each scenario's ``protocol.conflicts``.
Results record it as True or False for all or none (as before the decisions were split), else as
the list of names (:func:`conflict_label`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.allocators import registry
from rescuebots.engine.pack import I_NP, I_NR, PackedSuite, pack
from rescuebots.engine.phases.common import LEAVE_REASONS
from rescuebots.engine.phases.outcome import CAUSES
from rescuebots.model.scenario import (  # noqa: F401 - the API's names too
    CONFLICT_DECISIONS,
    Scenario,
    conflict_label,
    conflict_mask,
)
from rescuebots.model.weights import as_mapping

WeightsLike = np.ndarray | Sequence[float] | Sequence[Sequence[float]]
#: A conflict switch: True (all decisions), False (none), or decision names of :data:`CONFLICT_DECISIONS`.
ConflictsLike = bool | Iterable[str]
#: Largest trace kept in memory (bytes): a trace holds every step of every robot and part.
MAX_TRACE_BYTES = 4 << 30


#: Why a robot left the part it was going to (a ``leave`` event's value, by number): the first
#: capable robots were there already; it gave up on the way; it waited longer than its patience;
#: the part was not where the call said; an order (from a driver of the learning environment) sent
#: it searching.


def _weights(w: WeightsLike) -> np.ndarray:
    arr = np.asarray(w, dtype=np.float64)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 7:
        raise ValueError(f"weights must have shape (7,) or (n, 7), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("weights must be finite")
    from rescuebots.model.weights import MAX_WEIGHT

    if np.any(np.abs(arr) > MAX_WEIGHT):
        raise ValueError(f"weights must lie in [-{MAX_WEIGHT:g}, {MAX_WEIGHT:g}] (the optimisers search [-1, 1]; only their ratios matter)")
    return np.ascontiguousarray(arr)


def _seed(seed: int) -> np.uint64:
    if not 0 <= int(seed) < 2**64:
        raise ValueError("seed must be in [0, 2**64)")
    return np.uint64(int(seed))


def _trial(trial: int) -> int:
    """A trial number as the engine takes it (int64: the compiled signature never changes)."""
    if not 0 <= int(trial) < 2**63:
        raise ValueError("trial must be in [0, 2**63)")
    return int(trial)


@dataclass
class Trace:
    """Every step and every event of one mission.

    Attributes:
        robots: float64 (steps + 1, n_robots, 5): x, y, heading (rad), state, target part (-1 none).
        parts: float64 (steps + 1, n_parts, 4): x, y, status (0 lying, 1 moving, 2 delivered), priority.
        dynamic: float64 (steps + 1, n_dynamic, 2): x, y of the moving obstacles.
        events: float64 (n_events, 6): step, kind, robot, part, value, value2 (see
            :data:`~rescuebots.engine.kernel.EVENT_NAMES`).
        map_known: int64 (n_maps, n_obstacles): the step at which each debris map learnt each
            obstacle (-1: never). One map, the team's, or each robot's own with ``knowledge: own``.
        beliefs: float64 (n_changes, 7): step, robot, part, what the robot believes of the part
            (an index of :data:`~rescuebots.engine.kernel.KNOW_NAMES`), where it believes the part
            lies (x, y; 0 when it has no place in mind), the priority it believes (-1: the team's,
            which is the truth); one row each time one of them changes, so a robot's belief at step
            ``t`` is its last row for that part at or before ``t`` ("nothing" before the first).
    """

    robots: np.ndarray
    parts: np.ndarray
    dynamic: np.ndarray
    events: np.ndarray
    map_known: np.ndarray = field(default_factory=lambda: np.zeros((1, 0), dtype=np.int64))
    beliefs: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)))

    def event_records(self, scenario: Scenario) -> list[dict[str, object]]:
        """The events as readable records."""
        out: list[dict[str, object]] = []
        for step, kind, r, j, v1, v2 in self.events:
            k = int(kind)
            rec: dict[str, object] = {"step": int(step), "event": K.EVENT_NAMES[k]}
            if r >= 0:
                rec["robot"] = scenario.robots[int(r)].id
            if j >= 0 and k == K.EV_LOST and int(v2) == K.MSG_MAP:  # a map update is about an obstacle
                rec["obstacle"] = scenario.obstacles[int(j)].id
            elif j >= 0:
                rec["part"] = scenario.parts[int(j)].id
            if k == K.EV_CALL:
                rec["call"] = K.CALL_NAMES[int(v1)]
                rec["needed_capacity"] = round(float(v2), 6)
            elif k in (K.EV_BID, K.EV_CLAIM, K.EV_SUPPRESS, K.EV_FOUND):
                rec["cost"] = round(float(v1), 6)
            elif k == K.EV_PRIORITY:
                rec["priority"] = round(float(v1), 6)
                rec["delivered"] = scenario.parts[int(v2)].id
            elif k == K.EV_CONFLICT:
                rec["decision"] = K.CONFLICT_NAMES[int(v1)]
                rec["dropped"] = scenario.parts[int(v2)].id
            elif k in (K.EV_JOIN, K.EV_PUSH, K.EV_DELIVER):
                rec["capacity"] = round(float(v1), 6)
            elif k == K.EV_LOST:  # robot: the recipient; part (or obstacle): what the message was about
                rec["from"] = scenario.robots[int(v1)].id
                rec["message"] = K.MESSAGE_NAMES[int(v2)]
            elif k == K.EV_LEAVE:
                rec["reason"] = LEAVE_REASONS[int(v1)]
            out.append(rec)
        return out


@dataclass
class MissionResult:
    """The outcome of one mission.

    Attributes:
        scenario: The scenario's name.
        steps: Steps simulated.
        score: ``steps`` if completed, else the penalty.
        completed: Whether every part reached the goal within the step limit.
        delivered: Each part's delivery step (None: not delivered), by part id.
        state_steps: Steps each robot spent in each state, by robot id then state name.
        counters: Message and decision counters (see :data:`~rescuebots.engine.kernel.COUNTER_NAMES`).
        seed, trial, conflicts, weights: The inputs (``conflicts``: True or False for all or none of the
            decisions, else the list of those on: :func:`conflict_label`).
        trace: With ``trace=True``, the :class:`Trace`.
        allocator: The allocation policy's name (:data:`ALLOCATORS`).
    """

    scenario: str
    steps: int
    score: int
    completed: bool
    delivered: dict[str, int | None]
    state_steps: dict[str, dict[str, int]]
    counters: dict[str, int]
    seed: int
    trial: int
    conflicts: bool | list[str]
    weights: dict[str, float]
    trace: Trace | None = None
    allocator: str = "immune"

    @property
    def failure(self) -> str | None:
        """Why the mission failed (:func:`failure_cause`); None when it completed."""
        return failure_cause(self.completed, self.counters["ended_deadlocked"], self.counters["parts_never_found"])

    def to_dict(self) -> dict[str, object]:
        """Plain data (without the trace)."""
        return {
            "scenario": self.scenario, "steps": self.steps, "score": self.score, "completed": self.completed, "failure": self.failure,
            "delivered": self.delivered, "state_steps": self.state_steps, "counters": self.counters,
            "seed": self.seed, "trial": self.trial, "conflicts": self.conflicts, "weights": self.weights,
            "allocator": self.allocator,
        }


#: Why a mission failed, in the order of :func:`failure_codes` (MODEL.md 8.4; see :mod:`.phases.outcome`).
FAILURE_CAUSES: tuple[str, ...] = CAUSES


def failure_cause(completed: bool, deadlocked: int, never_found: int) -> str | None:
    """Why a mission failed: None (it completed), ``deadlock`` (every robot able to help waits),
    ``lost in the search`` (a part was never sensed) or ``other``."""
    if completed:
        return None
    return CAUSES[0] if deadlocked else (CAUSES[1] if never_found else CAUSES[2])


def failure_codes(completed: np.ndarray, counters: np.ndarray) -> np.ndarray:
    """Each mission's failure as a number: -1 completed, else an index of :data:`FAILURE_CAUSES`.

    Args:
        completed: bool (...,).
        counters: int64 (..., NCOUNT), as :class:`Evaluation` holds them.
    """
    dl = counters[..., K.COUNTER_NAMES.index("ended_deadlocked")] > 0
    nf = counters[..., K.COUNTER_NAMES.index("parts_never_found")] > 0
    return np.where(completed, -1, np.where(dl, 0, np.where(nf, 1, 2))).astype(np.int64)


#: The shipped allocation policies, by name (MODEL.md 15); :func:`rescuebots.engine.allocators.registry.names`
#: adds any registered since.
ALLOCATORS: tuple[str, ...] = K.ALLOCATOR_NAMES


def allocator_index(name: str) -> int:
    """The engine's number for allocation policy ``name`` (shipped or registered); ValueError naming the choices otherwise."""
    if name not in registry.names():
        raise ValueError(f"unknown allocator {name!r}: choose one of {', '.join(registry.names())}")
    return registry.number(name)


def run_mission(
    scenario: Scenario, weights: WeightsLike, *, conflicts: ConflictsLike = True, seed: int = 0, trial: int = 0, trace: bool = False,
    allocator: str = "immune",
) -> MissionResult:
    """Run one mission.

    Args:
        scenario: The scenario.
        weights: The seven weights, shape (7,).
        conflicts: Which conflict decisions busy robots make (MODEL.md section 9): True (all), False
            (none) or a list of names of :data:`CONFLICT_DECISIONS`; intersected with the scenario's
            ``protocol.conflicts``. An unknown name is a :class:`~rescuebots.errors.RescueError`.
        seed: The experiment's seed; with ``trial`` and the scenario, it fixes every random draw.
        trial: The trial number (a mission of :func:`evaluate` uses trials 0 .. trials - 1).
        trace: Record every step and event (returned as ``result.trace``).
        allocator: The allocation policy (:data:`ALLOCATORS`): ``immune``, the paper's protocol, or
            ``greedy`` (MODEL.md 15; it ignores ``conflicts`` and the weights).
    """
    w = _weights(weights)[0]
    a = allocator_index(allocator)
    mask = conflict_mask(conflicts)
    p = pack([scenario])
    R, P = len(scenario.robots), len(scenario.parts)
    if trace:
        maps = R if scenario.communication.knowledge == "own" else 1
        need = ((scenario.limits.step_limit + 1) * (5 * R + 4 * P + 2 * len(scenario.dynamic_obstacles)) + 4 * R * P
                + maps * len(scenario.obstacles)) * 8
        if need > MAX_TRACE_BYTES:
            from rescuebots.errors import RescueError

            raise RescueError(f"a trace of this mission would need {need / 2**30:,.1f} GiB (at most {MAX_TRACE_BYTES >> 30}); "
                              "lower limits.step_limit, or run it without a trace", source=scenario.name, field="limits.step_limit")
    deliv = np.zeros(P, dtype=np.int32)
    states = np.zeros((R, K.NSTATE), dtype=np.int32)
    counts = np.zeros(K.NCOUNT, dtype=np.int64)
    work = np.empty(K.work_size(p.sf, p.si, 0), dtype=np.int32)
    steps, _score, done, tr_r, tr_p, tr_d, ev, nev, known_at, kev, kn = K.simulate_for(registry.group_key())(
        0, w, _seed(seed), np.int64(_trial(trial)), np.int64(mask), np.int64(a), bool(trace), K.suite_record(p),
        (deliv, states, counts), work
    )
    trace_arrays = (tr_r, tr_p, tr_d, ev, nev, known_at, kev, kn) if trace else None
    return mission_result(scenario, int(steps), bool(done), deliv, states, counts, trace_arrays,
                          seed=int(seed), trial=int(trial), conflicts=conflict_label(mask), weights=as_mapping(w), allocator=allocator)


def mission_result(scenario: Scenario, steps: int, done: bool, deliv: np.ndarray, states: np.ndarray, counts: np.ndarray,
                   trace_arrays: tuple | None, **inputs: object) -> MissionResult:
    """A :class:`MissionResult` from the engine's arrays: each part's delivery step (P,), steps per
    state (R, NSTATE), the counters (NCOUNT,) and, for a traced mission, ``(robots, parts, dynamic,
    events, n_events, known_at, beliefs, n_beliefs)`` (cut to ``steps + 1`` rows, ``n_events`` events and
    ``n_beliefs`` beliefs here)."""
    tr = None
    if trace_arrays is not None:
        tr_r, tr_p, tr_d, ev, nev, known_at, kev, kn = trace_arrays
        tr = Trace(tr_r[: steps + 1].copy(), tr_p[: steps + 1].copy(), tr_d[: steps + 1].copy(), ev[:nev].copy(), known_at.copy(),
                   kev[:kn].copy())
    return MissionResult(
        scenario=scenario.name, steps=steps, score=steps if done else scenario.limits.penalty, completed=done,
        delivered={pt.id: (int(d) if d >= 0 else None) for pt, d in zip(scenario.parts, deliv)},
        state_steps={rb.id: {n: int(v) for n, v in zip(K.STATE_NAMES, row)} for rb, row in zip(scenario.robots, states)},
        counters={n: int(v) for n, v in zip(K.COUNTER_NAMES, counts)},
        trace=tr, **inputs,
    )


@dataclass
class Evaluation:
    """Scores of a suite under one or more weight sets.

    Attributes:
        scenarios: The scenarios' names, in order.
        scores: int64 (n_sets, trials, n_scenarios): each mission's score.
        steps: int64 (n_sets, trials, n_scenarios): steps simulated per mission.
        completed: bool (n_sets, trials, n_scenarios).
        robot_steps: Robots x steps summed over all missions (the benchmark's unit of work).
        seed, conflicts, allocator: The inputs (``conflicts`` as :class:`MissionResult` records it).
    """

    scenarios: list[str]
    scores: np.ndarray
    steps: np.ndarray
    completed: np.ndarray
    robot_steps: int
    seed: int
    conflicts: bool | list[str]
    counters: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    allocator: str = "immune"

    @property
    def failures(self) -> np.ndarray:
        """Each mission's failure (:func:`failure_codes`): int64 (n_sets, trials, n_scenarios)."""
        return failure_codes(self.completed, self.counters)

    @property
    def suite_scores(self) -> np.ndarray:
        """The suite score ``S`` (sum over scenarios): int64 (n_sets, trials)."""
        return self.scores.sum(axis=-1)


def evaluate_packed(
    packed: PackedSuite,
    weights: WeightsLike,
    *,
    conflicts: ConflictsLike = True,
    trials: int = 1,
    seed: int = 0,
    trial_offset: int = 0,
    chunk: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    allocator: str = "immune",
) -> Evaluation:
    """:func:`evaluate` on an already packed suite (see there)."""
    W = _weights(weights)
    alloc = np.full(1, allocator_index(allocator), dtype=np.int64)
    mask = conflict_mask(conflicts)
    if trials < 1:
        raise ValueError("trials must be at least 1")
    nS, nW = packed.n, W.shape[0]
    # mission order: weight set, trial, scenario (row-major in the result)
    wi, ti, si_ = np.meshgrid(np.arange(nW), np.arange(trials), np.arange(nS), indexing="ij")
    m_w = wi.ravel().astype(np.int64)
    m_t = (ti.ravel() + trial_offset).astype(np.int64)
    m_s = si_.ravel().astype(np.int64)
    M = m_s.shape[0]
    nP = packed.si[m_s, I_NP]
    nR = packed.si[m_s, I_NR]
    off_p = np.concatenate([[0], np.cumsum(nP)]).astype(np.int64)
    off_r = np.concatenate([[0], np.cumsum(nR)]).astype(np.int64)
    steps = np.zeros(M, dtype=np.int64)
    score = np.zeros(M, dtype=np.int64)
    done = np.zeros(M, dtype=np.bool_)
    deliv = np.zeros(int(off_p[-1]), dtype=np.int32)
    states = np.zeros((int(off_r[-1]), K.NSTATE), dtype=np.int32)
    counts = np.zeros((M, K.NCOUNT), dtype=np.int64)
    conf = np.full(M, mask, dtype=np.int64)
    alloc = np.full(M, alloc[0], dtype=np.int64)
    sd = _seed(seed)
    step = M if chunk is None else max(1, int(chunk))
    q = K.suite_record(packed)
    for a in range(0, M, step):
        b = min(M, a + step)
        K.run_batch((m_s[a:b], m_w[a:b], m_t[a:b], conf[a:b], alloc[a:b]), W, sd, q,
                    (steps[a:b], score[a:b], done[a:b], deliv, off_p[a:b], states, off_r[a:b], counts[a:b]))
        if progress is not None:
            progress(b, M)
    shape = (nW, trials, nS)
    return Evaluation(
        scenarios=list(packed.names), scores=score.reshape(shape), steps=steps.reshape(shape), completed=done.reshape(shape),
        robot_steps=int((steps * nR).sum()), seed=int(seed), conflicts=conflict_label(mask), counters=counts.reshape(*shape, K.NCOUNT),
        allocator=allocator,
    )


def evaluate(
    suite: Sequence[Scenario] | PackedSuite | object,
    weights: WeightsLike,
    *,
    conflicts: ConflictsLike = True,
    trials: int = 1,
    seed: int = 0,
    progress: Callable[[int, int], None] | None = None,
    chunk: int | None = None,
    allocator: str = "immune",
) -> Evaluation:
    """Score a suite: every scenario under every weight set for ``trials`` trials, in parallel.

    Trial ``t`` of scenario ``s`` under seed ``seed`` is the same mission whatever else is in the
    call: the weights do not enter its random streams (common random numbers).

    Args:
        suite: A :class:`~rescuebots.scenarios.library.Suite`, a list of scenarios, or a packed suite.
        weights: Shape (7,) or (n_sets, 7).
        conflicts: The conflict-resolution switch (see :func:`run_mission`): True, False or decision names.
        trials: Trials per scenario (numbered 0 .. trials - 1).
        seed: The experiment's seed.
        progress: Called as ``progress(done, total)`` after each chunk of missions.
        chunk: Missions per compiled call (default: all at once); smaller chunks report progress.
        allocator: The allocation policy (:data:`ALLOCATORS`; see :func:`run_mission`).

    Returns:
        An :class:`Evaluation`; ``scores`` has shape (n_sets, trials, n_scenarios) and
        ``suite_scores`` (n_sets, trials). With a (7,) weight vector, index ``[0]``.
    """
    packed = suite if isinstance(suite, PackedSuite) else pack(list(getattr(suite, "scenarios", suite)))
    return evaluate_packed(packed, weights, conflicts=conflicts, trials=trials, seed=seed, progress=progress, chunk=chunk,
                           allocator=allocator)


def engine_compiled() -> bool:
    """Whether the compiled engine is in numba's cache for this source (False when unsure)."""
    try:
        key = registry.group_key()
        for fn in (K.run_chunk_for(key), K.simulate_for(key)):
            if fn.signatures:  # compiled in this process already
                continue
            mine = fn._cache._index_key((), fn.targetctx.codegen())[2]  # this entry point's code (and its policy)
            if not any(k[2] == mine for k in fn._cache._cache_file._load_index()):  # numba's on-disk index
                return False
        return True
    except Exception:  # noqa: BLE001 - numba's internals moved: say we are compiling, harmlessly
        return False


#: The mission :func:`warm_up` runs: one pusher, one part, one moving obstacle (every compiled path's
#: types are the same whatever the scenario, so the smallest compiles all of it).
_TINY = {
    "name": "warm-up",
    "goal": {"position": [40.0, 20.0], "radius": 4.0},
    "robots": [{"id": "a", "position": [10.0, 20.0], "heading": 0.0, "speed": 1.0, "capabilities": ["push"], "capacity": 2.0}],
    "parts": [{"id": "p", "position": [20.0, 20.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"}],
    "dynamic_obstacles": [{"id": "d", "position": [30.0, 5.0], "radius": 1.0, "heading": 0.5}],
}


def warm_up() -> None:
    """Compile (or load from the cache) everything a mission and a batch need, on a tiny mission."""
    from rescuebots.model.io import scenario_from_data
    from rescuebots.model.weights import NAMED, as_vector

    tiny = scenario_from_data(_TINY, "warm-up")
    w = as_vector(NAMED["intuitive"])
    evaluate([tiny], w, trials=1)
    run_mission(tiny, w, trace=False)
