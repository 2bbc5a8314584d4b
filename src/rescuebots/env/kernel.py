"""The compiled core of :class:`rescuebots.env.BatchedRescueEnv`: many missions stepped at once.

Each environment ``e`` holds one mission (a :class:`rescuebots.engine.state.Mission`, in a typed
list) and a few arrays of its own, all shaped (envs, robots, ...) with the robots padded to the
largest team (``Rmax``) and the parts to the most parts (``Pmax``). One call of :func:`step_range`
steps environments ``lo`` .. ``hi - 1``: it hands each mission its actions (orders for the
allocation mode, weights for the weights mode), advances it one engine step at a time until a
robot comes to a decision point (or ``interval`` steps, or the mission ends), keeps what each
robot heard, and writes the observations. No Python runs per engine step, nor per environment.

Decision points (allocation mode): a working robot decides when it can go for some part (one it
knows of, can move, not delivered and not its own task) and, since it last decided, it has
learned of a new part or become free (its task ended: delivered, given up, out of patience).
Robots not at a decision point keep what they do, whatever action they are given.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.typed import List

from rescuebots.engine.allocators.registry import FLAG_DRIVEN
from rescuebots.engine.borrowed import borrow
from rescuebots.engine.mission import advance
from rescuebots.engine.per_policy import per_policy
from rescuebots.engine.phases.common import (
    FAILED,
    M_CAP,
    M_COST,
    M_FROM,
    M_KIND,
    M_PART,
    M_SUB,
    M_X,
    M_Y,
    MOVING,
    ORDER_SEARCH,
    PUSH,
    SC_CUR,
    SC_DONE,
    SC_T,
    SEARCH,
    WAIT,
    gone,
    prio,
)
from rescuebots.engine.records import EnvConfig, EnvObs, EnvOut, EnvScratch
from rescuebots.engine.state import new_mission

#: The actions of the allocation mode: keep the current task, search, or part ``a - FIRST_PART``.
KEEP, SEARCH_ACTION, FIRST_PART = 0, 1, 2
#: The two action modes.
ALLOCATION, WEIGHTS = 0, 1

#: Robot features (``obs["robot"]``, float32 (envs, Rmax, NROB)); the capability bits follow, one per capability.
(RF_X, RF_Y, RF_HX, RF_HY, RF_STATE, RF_CAPACITY, RF_SPEED, RF_RANGE, RF_DECIDE, RF_TIME, RF_ALIVE) = (0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 15)
NROB_BASE = 16
ROBOT_FEATURES = ("x", "y", "heading_x", "heading_y", "search", "approach", "help", "wait", "push", "failed",
                  "capacity", "speed", "range", "decide", "time", "alive")
#: Part features as robot ``r`` sees part ``j`` (``obs["parts"]``, float32 (envs, Rmax, Pmax, NPART)).
(PF_KNOWN, PF_DX, PF_DY, PF_DIST, PF_WEIGHT, PF_CAPABLE, PF_PRIORITY, PF_COMMITTED, PF_ATTACHED, PF_MINE, PF_MOVING,
 PF_HEAVY, PF_GOAL) = range(13)
NPART = 13
PART_FEATURES = ("known", "dx", "dy", "distance", "weight", "capable", "priority", "committed", "attached", "mine",
                 "moving", "heavy", "goal_distance")
#: Message features (``obs["messages"]``, float32 (envs, Rmax, L, NMSG)), the newest first.
(MF_VALID, MF_KIND, MF_SUB, MF_SENDER, MF_PART, MF_COST, MF_CAP, MF_DX, MF_DY, MF_AGE) = range(10)
NMSG = 10
MESSAGE_FEATURES = ("valid", "kind", "subtype", "sender", "part", "cost", "capacity", "dx", "dy", "age")


@njit(cache=True, error_model="numpy")
def new_missions(scen: np.ndarray, trial: np.ndarray, w: np.ndarray, seed: np.uint64, conflicts: int, allocator: int,
                 flags: int, q, ncount: int, work: np.ndarray):
    """The missions at step 0 of environments 0 .. E-1 (scenario ``scen[e]``, trial ``trial[e]``), in a typed list."""
    out = List()
    for e in range(scen.shape[0]):
        m = new_mission(scen[e], w, seed, trial[e], conflicts, allocator, flags | FLAG_DRIVEN, False, q, ncount, work[e])
        out.append(m)
    return out


@njit(cache=True, error_model="numpy")
def renew(missions, which: np.ndarray, scen: np.ndarray, trial: np.ndarray, w: np.ndarray, seed: np.uint64, conflicts: int,
          allocator: int, flags: int, q, ncount: int, work: np.ndarray) -> None:
    """Environments ``e`` with ``which[e]`` start a new mission (scenario ``scen[e]``, trial ``trial[e]``)."""
    for e in range(which.shape[0]):
        if which[e]:
            m = new_mission(scen[e], w, seed, trial[e], conflicts, allocator, flags | FLAG_DRIVEN, False, q, ncount, work[e])
            missions[e] = m


@njit(cache=True, error_model="numpy", inline="always")
def _available(m, r: int, j: int) -> bool:
    """Whether robot ``r`` of mission ``m`` may be sent to part ``j``: it knows of it, can move it,
    it does not know the part delivered, and the part is not already its task."""
    c = m.c
    return (m.known.known[r, j] and not gone(r, j, c, m.rb, m.pt) and ((c.caps[r] >> c.pbit[j]) & 1) != 0
            and not (m.rb.target[r] == j and m.rb.state[r] != SEARCH))


@njit(cache=True, error_model="numpy")
def _hear(e: int, m, msgs: np.ndarray) -> None:
    """The messages sent this step, into each recipient's memory (newest first, the oldest dropped)."""
    cm = m.cm
    cur = m.sc[SC_CUR]
    R = m.c.R
    L = msgs.shape[2]
    t = m.sc[SC_T]
    for q in range(cm.nmsg[cur]):
        for w in range(cm.rec.shape[2]):
            bits = cm.rec[cur, q, w]
            for b in range(min(64, R - 64 * w) if bits != 0 else 0):
                if ((bits >> np.uint64(b)) & np.uint64(1)) == 0:
                    continue
                r = 64 * w + b
                for k in range(L - 1, 0, -1):
                    msgs[e, r, k, :] = msgs[e, r, k - 1, :]
                row = cm.msg[cur, q]
                msgs[e, r, 0, MF_VALID] = 1.0
                msgs[e, r, 0, MF_KIND] = row[M_KIND]
                msgs[e, r, 0, MF_SUB] = row[M_SUB]
                msgs[e, r, 0, MF_SENDER] = row[M_FROM]
                msgs[e, r, 0, MF_PART] = row[M_PART]
                msgs[e, r, 0, MF_COST] = row[M_COST]
                msgs[e, r, 0, MF_CAP] = row[M_CAP]
                msgs[e, r, 0, MF_DX] = row[M_X]  # absolute until observed (made relative there)
                msgs[e, r, 0, MF_DY] = row[M_Y]
                msgs[e, r, 0, MF_AGE] = t


@njit(cache=True, error_model="numpy")
def _watch(e: int, m, nknown: np.ndarray, newk: np.ndarray, freed: np.ndarray, was: np.ndarray) -> None:
    """After an engine step: which robots learned of a part, and which became free."""
    R = m.c.R
    P = m.c.P
    for r in range(R):
        k = 0
        for j in range(P):
            if m.known.known[r, j]:
                k += 1
        if k > nknown[e, r]:
            newk[e, r] = True
            nknown[e, r] = k
        st = m.rb.state[r]
        if st == SEARCH and was[e, r] != SEARCH:
            freed[e, r] = True
        was[e, r] = st


@njit(cache=True, error_model="numpy")
def _decisions(e: int, m, newk: np.ndarray, freed: np.ndarray, decide: np.ndarray) -> bool:
    """Robots of environment ``e`` at a decision point (into ``decide[e]``); whether there is any."""
    any_ = False
    for r in range(decide.shape[1]):
        d = False
        if r < m.c.R and m.rb.state[r] != FAILED and (newk[e, r] or freed[e, r]):
            for j in range(m.c.P):
                if _available(m, r, j):
                    d = True
                    break
        decide[e, r] = d
        any_ = any_ or d
    return any_


@njit(cache=True, error_model="numpy")
def observe(e: int, m, decide: np.ndarray, msgs: np.ndarray, o_robot: np.ndarray, o_parts: np.ndarray, o_pmask: np.ndarray,
            o_msgs: np.ndarray, o_amask: np.ndarray, o_rmask: np.ndarray, o_target: np.ndarray, committed: np.ndarray) -> None:
    """Write environment ``e``'s observations (see the feature tuples of this module)."""
    c = m.c
    rb = m.rb
    pt = m.pt
    R = c.R
    P = c.P
    W = c.W
    H = c.H
    diag = math.sqrt(W * W + H * H)
    t = m.sc[SC_T]
    o_robot[e] = 0.0
    o_parts[e] = 0.0
    o_pmask[e] = False
    o_msgs[e] = 0.0
    o_amask[e] = False
    o_amask[e, :, KEEP] = True  # every robot, padding too, may keep (so a masked sample always exists)
    o_rmask[e] = False
    o_target[e] = -1
    committed[:] = 0
    for r in range(R):
        if rb.state[r] != SEARCH and rb.state[r] != FAILED and rb.target[r] >= 0:
            committed[rb.target[r]] += 1
    ncap = o_robot.shape[2] - NROB_BASE
    for r in range(R):
        alive = rb.state[r] != FAILED
        o_rmask[e, r] = alive
        ro = o_robot[e, r]
        ro[RF_X] = rb.x[r] / W
        ro[RF_Y] = rb.y[r] / H
        ro[RF_HX] = rb.hx[r]
        ro[RF_HY] = rb.hy[r]
        ro[RF_STATE + rb.state[r]] = 1.0
        ro[RF_CAPACITY] = c.rcapy[r]
        ro[RF_SPEED] = c.spd[r]
        ro[RF_RANGE] = c.rng[r] / diag
        ro[RF_DECIDE] = 1.0 if decide[e, r] else 0.0
        ro[RF_TIME] = t / c.limit
        ro[RF_ALIVE] = 1.0 if alive else 0.0
        for b in range(ncap):
            ro[NROB_BASE + b] = float((c.caps[r] >> b) & 1)
        if rb.state[r] != SEARCH and rb.state[r] != FAILED:
            o_target[e, r] = rb.target[r]
        if decide[e, r]:
            o_amask[e, r, SEARCH_ACTION] = True
        for j in range(P):
            if not m.known.known[r, j]:
                continue
            x = m.known.x[r, j]
            y = m.known.y[r, j]
            dxt = pt.px[j] - rb.x[r]
            dyt = pt.py[j] - rb.y[r]
            if math.sqrt(dxt * dxt + dyt * dyt) - c.prad[j] <= c.rng[r] or (rb.target[r] == j and (rb.state[r] == WAIT or rb.state[r] == PUSH)):
                x = pt.px[j]  # in sight, or at it: where it is
                y = pt.py[j]
            po = o_parts[e, r, j]
            dx = x - rb.x[r]
            dy = y - rb.y[r]
            po[PF_KNOWN] = 1.0
            po[PF_DX] = dx / W
            po[PF_DY] = dy / H
            po[PF_DIST] = math.sqrt(dx * dx + dy * dy) / diag
            po[PF_WEIGHT] = c.pw[j]
            capable = ((c.caps[r] >> c.pbit[j]) & 1) != 0
            po[PF_CAPABLE] = 1.0 if capable else 0.0
            po[PF_PRIORITY] = prio(r, j, c, rb, pt)  # as it knows it (MODEL.md 14)
            po[PF_COMMITTED] = committed[j]
            po[PF_ATTACHED] = pt.att_cap[j]
            po[PF_MINE] = 1.0 if (rb.target[r] == j and rb.state[r] != SEARCH) else 0.0
            po[PF_MOVING] = 1.0 if pt.status[j] == MOVING else 0.0
            po[PF_HEAVY] = 1.0 if c.pw[j] > c.rcapy[r] else 0.0
            gdx = c.gx - x
            gdy = c.gy - y
            po[PF_GOAL] = math.sqrt(gdx * gdx + gdy * gdy) / diag
            o_pmask[e, r, j] = not gone(r, j, c, rb, pt)
            if decide[e, r] and _available(m, r, j):
                o_amask[e, r, FIRST_PART + j] = True
        for k in range(msgs.shape[2]):
            if msgs[e, r, k, MF_VALID] == 0.0:
                break
            o_msgs[e, r, k, :] = msgs[e, r, k, :]
            o_msgs[e, r, k, MF_DX] = (msgs[e, r, k, MF_DX] - rb.x[r]) / W
            o_msgs[e, r, k, MF_DY] = (msgs[e, r, k, MF_DY] - rb.y[r]) / H
            o_msgs[e, r, k, MF_AGE] = t - msgs[e, r, k, MF_AGE]


@njit(cache=True, error_model="numpy")
def _started(e: int, m, scratch: EnvScratch, out: EnvOut) -> None:
    """Environment ``e`` has just started its mission (reset): its memory cleared, its robots'
    decision points found, nothing run (reward 0)."""
    scratch.fresh[e] = False
    for r in range(scratch.decide.shape[1]):
        scratch.nknown[e, r] = 0
        scratch.newk[e, r] = False
        scratch.freed[e, r] = False
        scratch.was[e, r] = SEARCH
    scratch.msgs[e] = 0.0
    _decisions(e, m, scratch.newk, scratch.freed, scratch.decide)
    out.reward[e] = 0.0
    out.done[e] = False
    out.completed[e] = False
    out.ran[e] = 0
    out.invalid[e] = 0
    out.t[e] = m.sc[SC_T]


@njit(cache=True, error_model="numpy")
def _orders(e: int, m, alloc_act: np.ndarray, decide: np.ndarray, newk: np.ndarray, freed: np.ndarray) -> int:
    """Allocation mode: the actions of environment ``e``'s robots at a decision point become the
    engine's orders (``orders.order``); the number refused (a part not available to the robot)."""
    bad = 0
    for r in range(m.c.R):
        if not decide[e, r]:
            continue
        a = alloc_act[e, r]
        ok = a == KEEP or a == SEARCH_ACTION or (a >= FIRST_PART and a - FIRST_PART < m.c.P and _available(m, r, a - FIRST_PART))
        if not ok:
            bad += 1
            continue
        newk[e, r] = False
        freed[e, r] = False
        if a == SEARCH_ACTION:
            m.orders.order[r] = ORDER_SEARCH
        elif a >= FIRST_PART:
            m.orders.order[r] = a - FIRST_PART
    return bad


@njit(cache=True, nogil=True, error_model="numpy")
def step_range(lo: int, hi: int, missions, cfg: EnvConfig, alloc_act: np.ndarray, weight_act: np.ndarray, scratch: EnvScratch,
               obs: EnvObs, out: EnvOut, pol) -> None:
    """One batch step of environments ``lo`` .. ``hi - 1``, with the engine compiled for the policies of key
    ``pol`` (a compile-time constant; from Python: :func:`step_range_for`).

    An environment with ``fresh[e]`` has just started its mission (reset): it is not stepped, only
    observed (reward 0). The others take their actions and run (see the module's docstring);
    ``reward`` is minus the engine steps run, and at the step limit minus the penalty's excess
    over it too (so an episode's return is minus the paper's score), plus ``bonus`` per part
    delivered in the step.

    Args:
        missions: The environments' missions (a typed list of :class:`rescuebots.engine.records.Mission`).
        cfg: The settings (:class:`rescuebots.engine.records.EnvConfig`: mode, per_robot, interval,
            max_skip, bonus; a bonus of 0 is the paper's reward alone).
        alloc_act: int64 (E, Rmax): allocation actions (``KEEP``, ``SEARCH_ACTION``, ``FIRST_PART + j``).
        weight_act: float64 (E, Rmax or 1, 7): weights mode actions (clipped to [-1, 1]; row ``r`` is
            robot ``r``'s with ``per_robot``, else row 0 the team's).
        scratch: The memory between steps (:class:`rescuebots.engine.records.EnvScratch`).
        obs: The observations, written (:class:`rescuebots.engine.records.EnvObs`).
        out: Rewards and ends, written (:class:`rescuebots.engine.records.EnvOut`).
    """
    mode, per_robot, interval, max_skip, bonus = cfg.mode, cfg.per_robot, cfg.interval, cfg.max_skip, cfg.bonus
    fresh, decide, nknown, newk, freed, was, msgs = (scratch.fresh, scratch.decide, scratch.nknown, scratch.newk, scratch.freed,
                                                     scratch.was, scratch.msgs)
    o_robot, o_parts, o_pmask, o_msgs, o_amask, o_rmask, o_target = (obs.robot, obs.parts, obs.part_mask, obs.messages,
                                                                     obs.action_mask, obs.robot_mask, obs.target)
    reward, done, completed, t_out, ran, invalid = out.reward, out.done, out.completed, out.t, out.ran, out.invalid
    committed = np.zeros(o_parts.shape[2], dtype=np.int64)
    one = np.int64(1)
    for e in range(lo, hi):
        m = missions[e]
        b = borrow(m)  # the helpers read the state through handles, not counted references (see rescuebots.engine.borrowed)
        c = b.c
        R = c.R
        if fresh[e]:
            _started(e, b, scratch, out)
            observe(e, b, decide, msgs, o_robot, o_parts, o_pmask, o_msgs, o_amask, o_rmask, o_target, committed)
            continue
        if b.sc[SC_DONE] == c.P or b.sc[SC_T] >= c.limit:  # ended, and not renewed (no auto-reset)
            reward[e] = 0.0
            done[e] = True
            ran[e] = 0
            invalid[e] = 0
            decide[e] = False
            observe(e, b, decide, msgs, o_robot, o_parts, o_pmask, o_msgs, o_amask, o_rmask, o_target, committed)
            continue
        bad = 0
        if mode == ALLOCATION:
            bad = _orders(e, b, alloc_act, decide, newk, freed)
        else:
            for r in range(R):
                row = r if per_robot else 0
                for k in range(7):
                    b.c.w[r, k] = min(1.0, max(-1.0, weight_act[e, row, k]))
        before = b.sc[SC_DONE]
        steps = 0
        while True:
            advance(m, one, pol)  # (the engine borrows it itself; an int64, so that advance keeps its one compiled signature)
            steps += 1
            _hear(e, b, msgs)
            if mode == ALLOCATION:
                _watch(e, b, nknown, newk, freed, was)
            t = b.sc[SC_T]
            ended = b.sc[SC_DONE] == c.P or t >= c.limit
            if ended or (max_skip > 0 and steps >= max_skip):
                break
            if mode == ALLOCATION:
                if _decisions(e, b, newk, freed, decide):
                    break
            elif steps >= interval:
                break
        complete = b.sc[SC_DONE] == c.P  # (t and ended as the loop left them)
        r_ = -float(steps)
        if ended and not complete:
            r_ -= float(c.penalty - c.limit)
        r_ += bonus * float(b.sc[SC_DONE] - before)
        reward[e] = r_
        done[e] = ended
        completed[e] = complete
        t_out[e] = t
        ran[e] = steps
        invalid[e] = bad
        if mode == ALLOCATION:
            if ended:
                decide[e] = False
            else:
                _decisions(e, b, newk, freed, decide)
        else:
            for r in range(decide.shape[1]):
                decide[e, r] = r < R and b.rb.state[r] != FAILED and not ended
        observe(e, b, decide, msgs, o_robot, o_parts, o_pmask, o_msgs, o_amask, o_rmask, o_target, committed)


def _step_range_entry(key: str):
    def step_range_policy(lo: int, hi: int, missions, cfg: EnvConfig, alloc_act: np.ndarray, weight_act: np.ndarray,
                          scratch: EnvScratch, obs: EnvObs, out: EnvOut) -> None:
        step_range(lo, hi, missions, cfg, alloc_act, weight_act, scratch, obs, out, key)
    return step_range_policy


def step_range_for(key: str):
    """:func:`step_range` compiled for the policies of key ``key`` (it releases the GIL): call it with
    :func:`step_range`'s arguments less ``pol``."""
    return per_policy(_step_range_entry, key, nogil=True)
