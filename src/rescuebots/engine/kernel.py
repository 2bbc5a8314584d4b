"""The compiled mission engine: one mission (:func:`simulate`) and a parallel batch (:func:`run_batch`).

Everything here is numba nopython code over struct-of-arrays state (see :mod:`.pack`). One call
of :func:`run_batch` runs many missions (weight sets x scenarios x trials) in parallel on threads
(:func:`run_chunk`); each mission draws only from its own streams (:mod:`.rng`), so its
result never depends on the batch, the thread count or the process.

The model itself is not here: :func:`rescuebots.engine.mission.advance` runs the step, phase by
phase, in the model's order (its docstring is the step list), over the state of
:mod:`rescuebots.engine.state`; each phase is a module of :mod:`rescuebots.engine.phases` that
says which section of MODEL.md it implements and which choices are ours.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.allocators.registry import group_key
from rescuebots.engine.mission import advance
from rescuebots.engine.pack import F_H, F_NAVCELL, F_W, I_KNOW, I_NP, I_NR, PackedSuite
from rescuebots.engine.per_policy import per_policy
from rescuebots.engine.phases.allocation import ALLOCATOR_NAMES, FULL_INFORMATION, policy_flags  # noqa: F401 - the engine's public names
from rescuebots.engine.phases.common import (  # noqa: F401 - the engine's public names
    APPROACH,
    CALL_AID,
    CALL_DROP,
    CALL_FOUND,
    CALL_INBOUND,
    CALL_NAMES,
    CALL_WAIT,
    CONF_AID,
    CONF_INBOUND,
    CONF_INPROCESS,
    CONFLICT_NAMES,
    COUNTER_NAMES,
    DELIVERED,
    EV_BID,
    EV_CALL,
    EV_CLAIM,
    EV_CONFLICT,
    EV_DELIVER,
    EV_DROP,
    EV_FAIL,
    EV_FOUND,
    EV_JOIN,
    EV_LEAVE,
    EV_LOST,
    EV_PRIORITY,
    EV_PUSH,
    EV_RECOVER,
    EV_SUPPRESS,
    EVENT_NAMES,
    FAILED,
    HELP,
    LYING,
    MESSAGE_COUNTERS,
    MESSAGE_NAMES,
    MOVING,
    MSG_AWARD,
    MSG_BID,
    MSG_CALL,
    MSG_CLAIM,
    MSG_ENTRY,
    MSG_MAP,
    NCOUNT,
    NSTATE,
    PUSH,
    SC_DONE,
    SC_T,
    SEARCH,
    STATE_NAMES,
    WAIT,
)
from rescuebots.engine.phases.movement import GIVE_UP, HIDDEN_PENALTY  # noqa: F401
from rescuebots.engine.phases.navigation import LOOKAHEAD  # noqa: F401
from rescuebots.engine.phases.record import KNOW_NAMES  # noqa: F401 - the engine's public names
from rescuebots.engine.phases.transport import CONTACT  # noqa: F401
from rescuebots.engine.records import Batch, Outputs, Suite, alloc_batch, alloc_outputs, alloc_suite
from rescuebots.engine.state import new_mission


def suite_record(p: PackedSuite) -> Suite:
    """Packed suite ``p`` as one record for compiled code (:class:`rescuebots.engine.records.Suite`),
    made anew at each call (a record does not pickle, and suites go to Dask workers)."""
    return alloc_suite(*p.arrays())


@njit(cache=True, error_model="numpy")
def simulate(
    s: int, w: np.ndarray, seed: np.uint64, trial: int, conflicts: int, allocator: int, pol, trace: bool, q: Suite,
    out: tuple[np.ndarray, np.ndarray, np.ndarray], work: np.ndarray,
):
    """Run one mission of scenario ``s`` of a packed suite to its end.

    Args:
        s: Scenario index in the packed arrays.
        w: The seven weights, shape (7,).
        seed: The experiment's seed (uint64).
        trial: The trial number.
        conflicts: The conflict decisions busy robots make (MODEL.md section 9): an int64 bit mask,
            in-process 1, in-bound 2, aiding 4 (:func:`rescuebots.model.scenario.conflict_mask`),
            intersected with the scenario's ``protocol.conflicts``. Always an int64: one compiled signature.
        allocator: The allocation policy, its number in :func:`rescuebots.engine.allocators.registry.policies`
            (0: immune).
        pol: The key of the policies the engine is compiled for, a compile-time constant that stands
            for ``allocator``'s policy alone or for a group of them
            (:func:`rescuebots.engine.allocators.registry.group_key`; from Python: :func:`simulate_for`).
        trace: Whether to record every step and every event.
        q: The packed suite, one record (:class:`rescuebots.engine.records.Suite`, :func:`suite_record`).
        out: ``(deliv, state, count)``, filled: int32 (n_parts,) each part's delivery step (-1: not
            delivered), int32 (n_robots, NSTATE) the steps spent in each state, int64 (NCOUNT,) the
            counters of :data:`COUNTER_NAMES`.
        work: int32 scratch of at least :func:`work_size` elements for the distance fields, reused
            across missions (a fresh large allocation per mission costs more than the mission).

    Returns:
        ``(steps, score, completed, tr_robots, tr_parts, tr_dyn, events, n_events, known_at, beliefs,
        n_beliefs)``: the trace arrays have shapes (steps + 1, n_robots, 5) [x, y, heading, state, target],
        (steps + 1, n_parts, 4) [x, y, status, priority], (steps + 1, n_dyn, 2) and (n, 6)
        [step, kind, robot, part, value, value2]; ``known_at`` (maps, n_obstacles) the step each
        debris map learnt each obstacle (-1: never), ``beliefs`` (n, 7) the changes of what robots
        believe of parts (:func:`rescuebots.engine.phases.record.record`); without ``trace`` they are
        not filled.
    """
    out_deliv, out_state, out_count = out
    m = new_mission(s, w, seed, trial, conflicts, allocator, policy_flags(pol, allocator), trace, q, out_count.shape[0], work)
    advance(m, m.c.limit, pol)
    out_state[:, :] = m.rb.st_time
    out_deliv[:] = m.pt.deliv
    out_count[:] = m.count
    t = m.sc[SC_T]
    done = m.sc[SC_DONE] == m.c.P
    score = t if done else m.c.penalty
    log = m.log
    return t, score, done, log.rob, log.part, log.dyn, log.ev, log.n, log.known_at, log.kev, log.kn


@njit(cache=True)
def work_size(sf: np.ndarray, si: np.ndarray, s: int) -> int:
    """Scratch elements :func:`simulate` needs for scenario ``s``."""
    gny = max(1, int(math.ceil(sf[s, F_H] / sf[s, F_NAVCELL])))
    gnx = max(1, int(math.ceil(sf[s, F_W] / sf[s, F_NAVCELL])))
    rows = max(si[s, I_NP] + 1, si[s, I_NR]) if si[s, I_KNOW] != 0 else si[s, I_NP] + 1  # own maps: a row per robot
    return rows * gny * gnx


def run_batch(missions: tuple[np.ndarray, ...], weights: np.ndarray, seed: np.uint64, q: Suite,
              outputs: tuple[np.ndarray, ...]) -> None:
    """Run missions in parallel (one per index of ``missions[0]``), writing into ``outputs``.

    The missions go in chunks to ``numba.get_num_threads()`` threads, each chunk one compiled call
    (:func:`run_chunk`, which releases the GIL) with one scratch buffer. Which chunk or thread a
    mission is in changes nothing in its result. (Threads rather than ``prange``: the same speed,
    and a parallel-accelerated function cost a fifth of the engine's compilation time.)

    Args:
        missions: ``(scen, weight, trial, conf, alloc)``, int64 (M,) each: each mission's scenario,
            weight-set row, trial, conflict switch (a bit mask, see :func:`simulate`) and policy (an
            index of ``ALLOCATOR_NAMES``): the fields of :class:`rescuebots.engine.records.Batch`.
        weights: float64 (n_sets, 7).
        seed: The experiment's seed.
        q: The packed suite (:func:`suite_record`).
        outputs: ``(steps, score, done, deliv, off_p, state, off_r, count)``: the fields of
            :class:`rescuebots.engine.records.Outputs` (steps, score int64 (M,); done bool (M,);
            deliv int32 (sum of parts,), mission ``i``'s parts at ``off_p[i]``; state int32 (sum of
            robots, NSTATE), mission ``i``'s robots at ``off_r[i]``; count int64 (M, NCOUNT)).
    """
    import numba

    M = int(missions[0].shape[0])
    b = alloc_batch(*missions, weights)
    out = alloc_outputs(*outputs)
    size = max(1, min(16, M // 64 + 1))
    chunks = [(lo, min(M, lo + size)) for lo in range(0, M, size)]
    run = run_chunk_for(group_key())
    threads = min(numba.get_num_threads(), len(chunks))
    if threads <= 1:
        for lo, hi in chunks:
            run(lo, hi, b, seed, q, out)
        return
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=threads) as pool:
        for f in [pool.submit(run, lo, hi, b, seed, q, out) for lo, hi in chunks]:
            f.result()


@njit(cache=True, nogil=True, error_model="numpy")
def run_chunk(lo: int, hi: int, b: Batch, seed: np.uint64, q: Suite, out: Outputs, pol) -> None:
    """Missions ``lo`` .. ``hi - 1`` of a :func:`run_batch` call, one after another, with one scratch
    buffer, with the engine compiled for the policies of key ``pol`` (see :func:`simulate`; from
    Python: :func:`run_chunk_for`)."""
    need = 1
    for s in range(q.sf.shape[0]):
        need = max(need, work_size(q.sf, q.si, s))
    work = np.empty(need, dtype=np.int32)
    for i in range(lo, hi):
        s = b.scen[i]
        nP = q.si[s, I_NP]
        nR = q.si[s, I_NR]
        res = simulate(
            s, b.weights[b.weight[i]], seed, b.trial[i], b.conf[i], b.alloc[i], pol, False, q,
            (out.deliv[out.off_p[i]: out.off_p[i] + nP], out.state[out.off_r[i]: out.off_r[i] + nR], out.count[i]), work,
        )
        out.steps[i] = res[0]
        out.score[i] = res[1]
        out.done[i] = res[2]


def _simulate_entry(key: str):
    def simulate_policy(s: int, w: np.ndarray, seed: np.uint64, trial: int, conflicts: int, allocator: int, trace: bool,
                        q: Suite, out: tuple[np.ndarray, np.ndarray, np.ndarray], work: np.ndarray):
        return simulate(s, w, seed, trial, conflicts, allocator, key, trace, q, out, work)
    return simulate_policy


def simulate_for(key: str):
    """:func:`simulate` compiled for the policies of key ``key``: call it with :func:`simulate`'s
    arguments less ``pol``."""
    return per_policy(_simulate_entry, key)


def _run_chunk_entry(key: str):
    def run_chunk_policy(lo: int, hi: int, b: Batch, seed: np.uint64, q: Suite, out: Outputs) -> None:
        run_chunk(lo, hi, b, seed, q, out, key)
    return run_chunk_policy


def run_chunk_for(key: str):
    """:func:`run_chunk` compiled for the policies of key ``key`` (it releases the GIL): call it with
    :func:`run_chunk`'s arguments less ``pol``."""
    return per_policy(_run_chunk_entry, key, nogil=True)
