"""The full-information reference (MODEL.md 15): centralised and omniscient, neither optimal nor a bound.

It knows every part from the start (where it is, what it weighs, who is at it and who is on the
way), and each time the situation changes it matches the free robots to the work left by an
optimal assignment (:func:`linear_sum_assignment`, the shortest augmenting path form of the
Jonker-Volgenant algorithm, compiled; as in Crouse, "On implementing 2D rectangular assignment
algorithms", IEEE Trans. Aerospace and Electronic Systems 52(4), 2016, the algorithm of
``scipy.optimize.linear_sum_assignment``). It sends no messages: what it knows costs nothing.
The assignment is optimal for its own myopic objective only (straight-line travel to the parts,
recomputed when the situation changes): it ignores the push to the goal, effort and priorities,
never re-matches a robot on its way and never calls for aid, so its missions are neither the
shortest possible nor a bound on them (for that, :mod:`rescuebots.scenarios.bound`). Results
under it are marked as full information wherever they appear.

- **Work left: slots.** A part not delivered needs its weight less the capacity at it and on its
  way to it. It offers as many slots as the fewest free robots able to move it cover that need
  with (largest capacities first); a part the free robots cannot cover offers none (nobody is
  sent to wait).
- **Whole teams only.** The teams the matching makes whole go; the robots matched to parts whose
  team falls short (slots filled by robots of less capacity, or not filled) stay free, and the
  matching is solved again over the robots and parts left. If no team is whole, the part whose team
  came closest gets a whole team of its cheapest able robots. Every round sends a team, so a part
  the free robots can move always gets one.
- **Cost.** A free robot's cost for a slot of a part is its travel time there (distance over
  speed, straight line, as :mod:`.greedy` measures it); a robot unable to move the part cannot
  take its slot. The matching minimises the sum of the travel times; every free robot matched
  goes (``help``) to where the part is.
- **When.** Each step, before the robots act, if the situation differs from the one last solved:
  the free robots, the parts lying, the deliveries and the robots at or bound for parts (a
  signature of four counts). Robots on their way are not re-matched.

A searching robot does not go for a part it senses (the oracle decides, and knew the part
already); a busy robot never leaves its task; the conflict switch does not apply. The weights are
not used.

Its hook (:data:`rescuebots.engine.allocators.registry.HOOKS`): :func:`settle`; nothing is
heard, since nothing is sent, and without ``sensed_cost`` no robot picks a part itself.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import (
    APPROACH,
    C_SOLVES,
    DELIVERED,
    EV_CLAIM,
    HELP,
    SC_DONE,
    SC_LYINGVER,
    SEARCH,
    event,
    go_for,
    hyp,
)

#: The cost of a pair that may not be matched (a robot unable to move the part).
FORBIDDEN = 1e30


@njit(cache=True, error_model="numpy")
def linear_sum_assignment(cost: np.ndarray) -> np.ndarray:
    """An optimal assignment of the rows of ``cost`` to its columns (each row one column, each column
    at most one row), minimising the sum of the costs matched.

    Args:
        cost: float64 (n, m) with n <= m, finite.

    Returns:
        int64 (n,): the column of each row.

    The shortest augmenting path algorithm (Jonker-Volgenant, in Crouse's rectangular form): rows
    are added one at a time, each by a Dijkstra search over reduced costs for the cheapest path to
    a free column, and the dual prices kept feasible, so the assignment of the rows so far stays
    optimal. O(n^2 m).
    """
    n, m = cost.shape
    u = np.zeros(n)
    v = np.zeros(m)
    shortest = np.empty(m)
    path = -np.ones(m, dtype=np.int64)
    col4row = -np.ones(n, dtype=np.int64)
    row4col = -np.ones(m, dtype=np.int64)
    SR = np.zeros(n, dtype=np.bool_)
    SC = np.zeros(m, dtype=np.bool_)
    remaining = np.empty(m, dtype=np.int64)
    for cur in range(n):
        for it in range(m):
            remaining[it] = m - it - 1
        SR[:] = False
        SC[:] = False
        shortest[:] = np.inf
        nrem = m
        min_val = 0.0
        i = cur
        sink = -1
        while sink == -1:
            index = -1
            lowest = np.inf
            SR[i] = True
            for it in range(nrem):
                j = remaining[it]
                r = min_val + cost[i, j] - u[i] - v[j]
                if r < shortest[j]:
                    path[j] = i
                    shortest[j] = r
                if shortest[j] < lowest or (shortest[j] == lowest and row4col[j] == -1):
                    lowest = shortest[j]
                    index = it
            min_val = lowest
            j = remaining[index]
            if row4col[j] == -1:
                sink = j
            else:
                i = row4col[j]
            SC[j] = True
            nrem -= 1
            remaining[index] = remaining[nrem]
        u[cur] += min_val
        for i in range(n):
            if SR[i] and i != cur:
                u[i] += min_val - shortest[col4row[i]]
        for j in range(m):
            if SC[j]:
                v[j] -= min_val - shortest[j]
        j = sink
        while True:
            i = path[j]
            row4col[j] = i
            nxt = col4row[i]
            col4row[i] = j
            j = nxt
            if i == cur:
                break
    return col4row


@njit(cache=True, error_model="numpy")
def _signature(c, rb, pt, sc: np.ndarray, sig: np.ndarray) -> None:
    free = 0
    bound = 0
    for r in range(c.R):
        if rb.state[r] == SEARCH:
            free += 1
        elif rb.state[r] == APPROACH or rb.state[r] == HELP:
            bound += 1
    at = 0
    for j in range(c.P):
        at += pt.att_n[j]
    sig[0] = free
    sig[1] = sc[SC_LYINGVER]
    sig[2] = sc[SC_DONE]
    sig[3] = bound + at * (c.R + 1)


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Step 1b: if the situation changed, the free robots are matched to the slots of the work left."""
    c, rb, orc, pt, sc, count, log = mb.c, mb.rb, mb.oracle, mb.pt, mb.sc, mb.count, mb.log
    sig = np.empty(4, dtype=np.int64)
    _signature(c, rb, pt, sc, sig)
    same = True
    for k in range(4):
        same = same and sig[k] == orc.sig[k]
    if same:
        return
    R = c.R
    free = np.empty(R, dtype=np.int64)
    nf = 0
    for r in range(R):
        if rb.state[r] == SEARCH:
            free[nf] = r
            nf += 1
    if nf > 0:
        # what each part still needs: its weight less the capacity at it and bound for it
        cover = pt.att_cap.copy()
        for r in range(R):
            if rb.state[r] == APPROACH or rb.state[r] == HELP:
                cover[rb.target[r]] += c.rcapy[r]
        served = np.zeros(c.P, dtype=np.bool_)  # parts given a whole team (or that need none)
        sent = np.zeros(nf, dtype=np.bool_)
        slot_part = np.empty(nf * c.P, dtype=np.int64)
        caps = np.empty(nf)
        for rnd in range(c.P + 1):
            ns = _slots(c, pt, free, nf, sent, served, cover, slot_part, caps)
            if ns == 0:
                break
            who, team, left, nl = _match(c, rb, pt, free, nf, sent, slot_part, ns, cover, count)
            whole = False
            for e in range(ns):
                whole = whole or team[slot_part[e]] >= c.pw[slot_part[e]]
            if not whole:
                _closest_whole(c, rb, pt, free, left, nl, sent, slot_part, ns, who, team, cover)
            # the whole teams go; their parts are served
            for e in range(ns):
                q = who[e]
                j = slot_part[e]
                if q < 0 or team[j] < c.pw[j]:
                    continue
                sent[q] = True
                served[j] = True
                r = free[q]
                go_for(r, j, HELP, t, pt.px[j], pt.py[j], rb)
                if log.on:
                    event(log, t, EV_CLAIM, r, j, hyp(pt.px[j] - rb.x[r], pt.py[j] - rb.y[r]) / c.spd[r], 0.0)
        _signature(c, rb, pt, sc, sig)
    orc.sig[:] = sig


@njit(cache=True, error_model="numpy")
def _slots(c, pt, free: np.ndarray, nf: int, sent: np.ndarray, served: np.ndarray, cover: np.ndarray, slot_part: np.ndarray,
           caps: np.ndarray) -> int:
    """This round's slots, into ``slot_part``: for each part still to serve, as many as the fewest
    robots left (``free[q]`` not ``sent[q]``) that cover its need; their number."""
    ns = 0
    for j in range(c.P):
        if served[j] or pt.status[j] == DELIVERED or cover[j] >= c.pw[j]:
            continue
        need = c.pw[j] - cover[j]
        na = 0
        for q in range(nf):
            if not sent[q] and ((c.caps[free[q]] >> c.pbit[j]) & 1) != 0:
                caps[na] = c.rcapy[free[q]]
                na += 1
        srt = np.sort(caps[:na])[::-1]
        k = 0
        got = 0.0
        while k < na and got < need:
            got += srt[k]
            k += 1
        if got < need:
            continue  # the robots left cannot move it: none is sent to wait there
        for q in range(k):
            slot_part[ns] = j
            ns += 1
    return ns


@njit(cache=True, error_model="numpy")
def _match(c, rb, pt, free: np.ndarray, nf: int, sent: np.ndarray, slot_part: np.ndarray, ns: int, cover: np.ndarray,
           count: np.ndarray):
    """The robots left matched to the ``ns`` slots at least total travel time (an optimal assignment):
    ``(who, team, left, nl)``: the robot (index into ``free``) of each slot (-1: none), the capacity
    each part's team would have, the robots left (indices into ``free``) and their number."""
    left = np.empty(nf, dtype=np.int64)
    nl = 0
    for q in range(nf):
        if not sent[q]:
            left[nl] = q
            nl += 1
    rows_are_robots = nl <= ns
    n = nl if rows_are_robots else ns
    m = ns if rows_are_robots else nl
    cost = np.empty((n, m))
    for a in range(nl):
        r = free[left[a]]
        for e in range(ns):
            j = slot_part[e]
            v = FORBIDDEN
            if ((c.caps[r] >> c.pbit[j]) & 1) != 0:
                v = hyp(pt.px[j] - rb.x[r], pt.py[j] - rb.y[r]) / c.spd[r]
            if rows_are_robots:
                cost[a, e] = v
            else:
                cost[e, a] = v
    col = linear_sum_assignment(cost)
    count[C_SOLVES] += 1
    who = -np.ones(ns, dtype=np.int64)
    team = cover.copy()
    for a in range(n):
        if cost[a, col[a]] >= FORBIDDEN:
            continue
        q = left[a] if rows_are_robots else left[col[a]]
        e = col[a] if rows_are_robots else a
        who[e] = q
        team[slot_part[e]] += c.rcapy[free[q]]
    return who, team, left, nl


@njit(cache=True, error_model="numpy")
def _closest_whole(c, rb, pt, free: np.ndarray, left: np.ndarray, nl: int, sent: np.ndarray, slot_part: np.ndarray, ns: int,
                   who: np.ndarray, team: np.ndarray, cover: np.ndarray) -> None:
    """No team is whole (the cheap matches spread over parts): the part whose team came closest gets
    a whole team, its cheapest able robots first (``who`` and ``team`` rewritten)."""
    jb = -1
    best = -1.0
    for e in range(ns):
        j = slot_part[e]
        ratio = team[j] / c.pw[j]
        if ratio > best:
            best = ratio
            jb = j
    who[:] = -1
    got = cover[jb]
    while got < c.pw[jb]:
        qb = -1
        vb = np.inf
        for a in range(nl):
            q = left[a]
            r = free[q]
            if sent[q] or ((c.caps[r] >> c.pbit[jb]) & 1) == 0:
                continue
            v = hyp(pt.px[jb] - rb.x[r], pt.py[jb] - rb.y[r]) / c.spd[r]
            taken = False
            for e in range(ns):
                taken = taken or who[e] == q
            if not taken and v < vb:
                vb = v
                qb = q
        for e in range(ns):
            if slot_part[e] == jb and who[e] < 0:
                who[e] = qb
                break
        got += c.rcapy[free[qb]]
    team[:] = 0.0
    team[jb] = got
