"""Transport and delivery (MODEL.md 4, 5 and 8): robots attach to parts, parts move, priorities flow.

The first capable robots to arrive attach; a part moves once the capacity attached reaches its
weight, at the slowest pusher's speed times ``min(1, capacity / (weight * effort))``, steered to
the goal like a body of the cluster's clearance (the larger of the part's and the pushers' radii);
the pushers ride at its centre. Below ``difficulty_threshold`` of that ratio, with conflicts on,
the lowest-id pusher calls for aid at most every ``aid_interval`` steps. A part whose centre enters
the goal is delivered and the task graph's priorities flow (equation 1,
:func:`rescuebots.model.taskgraph.deliver`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import (
    CALL_AID,
    C_AIDS,
    C_DELIVERIES,
    DELIVERED,
    EV_CALL,
    EV_DELIVER,
    EV_JOIN,
    EV_PRIORITY,
    EV_PUSH,
    LYING,
    MOVING,
    MSG_CALL,
    PUSH,
    SC_DONE,
    SC_LYINGVER,
    SC_MAPVER,
    SEARCH,
    WAIT,
    event,
    hyp,
    post,
)
from rescuebots.engine.phases.navigation import (
    SLIDE_C,
    SLIDE_S,
    blocked_at,
    reveal,
    steer,
)
from rescuebots.model.taskgraph import deliver

#: Contact distance beyond the two radii at which a robot has reached a part (units).
CONTACT = 0.5


@njit(cache=True, error_model="numpy")
def arrive(r: int, j: int, t: int, c, rb, pt, log):
    """Robot ``r`` attaches to part ``j``: it pushes (the part may start moving) or waits for helpers."""
    pt.att_cap[j] += c.rcapy[r]
    pt.att_n[j] += 1
    if log.on:
        event(log, t, EV_JOIN, r, j, pt.att_cap[j], 0.0)
    if pt.status[j] == MOVING:
        rb.state[r] = PUSH
    elif pt.att_cap[j] >= c.pw[j]:
        pt.status[j] = MOVING
        for q in range(c.R):
            if rb.target[q] == j and (rb.state[q] == WAIT or q == r):
                rb.state[q] = PUSH
        if log.on:
            event(log, t, EV_PUSH, r, j, pt.att_cap[j], 0.0)
    else:
        rb.state[r] = WAIT
        if pt.att_n[j] == 1:
            pt.last_call[j] = -(1 << 40)  # the first to wait calls at once


@njit(cache=True, error_model="numpy")
def _aid(j: int, lead: int, capsum: float, t: int, nb: int, c, pt, cm, count: np.ndarray, log):
    """A push with difficulty: the lead pusher calls for aid."""
    pt.last_aid[j] = t
    pt.aid_open[j] = True
    if post(nb, MSG_CALL, CALL_AID, lead, j, 0.0, c.pw[j] * c.peff[j] - capsum, t, c, cm, count):
        count[C_AIDS] += 1
        if log.on:
            event(log, t, EV_CALL, lead, j, float(CALL_AID), c.pw[j] * c.peff[j] - capsum)


@njit(cache=True, error_model="numpy")
def _push(j: int, v: float, clear: float, t: int, c, pt, dyn, nav, sc: np.ndarray, count: np.ndarray):
    """Part ``j`` moves toward the goal by ``v``; returns (moved, direction x, direction y)."""
    px = pt.px
    py = pt.py
    ux = c.gx - px[j]
    uy = c.gy - py[j]
    if c.NO > 0:
        ux, uy = steer(c.R + j, px[j], py[j], c.gx, c.gy, clear, c.P, sc[SC_MAPVER], t, c, nav, count)
    L = math.sqrt(ux * ux + uy * uy)
    mx = 0.0
    my = 0.0
    moved = False
    if L > 1e-12:
        ux /= L
        uy /= L
        for a in range(5):
            mx = ux * SLIDE_C[a] - uy * SLIDE_S[a]
            my = ux * SLIDE_S[a] + uy * SLIDE_C[a]
            nx_ = px[j] + v * mx
            ny_ = py[j] + v * my
            hit = blocked_at(nx_, ny_, clear, c, dyn)
            if a > 0:
                nav.nav_i[c.R + j, 1] = -1
            if hit == -1:
                px[j] = nx_
                py[j] = ny_
                moved = True
                break
            if hit >= 0 and not nav.known[hit]:
                reveal(hit, c, nav, sc)
    return moved, mx, my


@njit(cache=True, error_model="numpy")
def _delivered(j: int, lead: int, capsum: float, t: int, c, rb, pt, sc: np.ndarray, count: np.ndarray, log):
    """Part ``j`` entered the goal: it is delivered, priorities flow, its pushers search again."""
    pt.status[j] = DELIVERED
    pt.deliv[j] = t
    sc[SC_DONE] += 1
    count[C_DELIVERIES] += 1
    deliver(pt.prio, pt.remaining, c.ptr, c.aidx, j)
    if log.on:
        event(log, t, EV_DELIVER, lead, j, capsum, 0.0)
        for e in range(c.ptr[j], c.ptr[j + 1]):
            q = c.aidx[e]
            if pt.remaining[q]:
                event(log, t, EV_PRIORITY, -1, q, pt.prio[q], float(j))
    pt.att_cap[j] = 0.0
    pt.att_n[j] = 0
    for e in range(pt.pstart[j], pt.pstart[j + 1]):  # its pushers (see pushers)
        r = pt.pitems[e]
        if rb.target[r] == j and rb.state[r] == PUSH:
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0


@njit(cache=True, error_model="numpy")
def pushers(c, rb, pt) -> None:
    """Each part's pushers, in id order: part ``j``'s are ``pt.pitems[pt.pstart[j]:pt.pstart[j + 1]]``
    (one pass over the robots; a robot pushes one part at most)."""
    start = pt.pstart
    items = pt.pitems
    fill = pt.pfill
    start[:] = 0
    for r in range(c.R):
        if rb.state[r] == PUSH and rb.target[r] >= 0:
            start[rb.target[r] + 1] += 1
    for j in range(c.P):
        start[j + 1] += start[j]
    fill[: c.P] = start[: c.P]
    for r in range(c.R):
        if rb.state[r] == PUSH and rb.target[r] >= 0:
            items[fill[rb.target[r]]] = r
            fill[rb.target[r]] += 1


@njit(cache=True, error_model="numpy")
def parts_move(t: int, nb: int, c, rb, pt, dyn, nav, cm, sc: np.ndarray, count: np.ndarray, log):
    """Step 3: every moving part moves with its pushers; a part in the goal is delivered."""
    x = rb.x
    y = rb.y
    pushers(c, rb, pt)
    start = pt.pstart
    items = pt.pitems
    for j in range(c.P):
        if pt.status[j] != MOVING:
            continue
        capsum = 0.0
        vmin = np.inf
        clear = c.prad[j]
        lead = -1
        for e in range(start[j], start[j + 1]):
            r = items[e]
            capsum += c.rcapy[r]
            vmin = min(vmin, c.spd[r])
            clear = max(clear, c.rrad[r])
            if lead < 0:
                lead = r
        if lead < 0 or capsum < c.pw[j]:
            pt.status[j] = LYING
            sc[SC_LYINGVER] += 1
            for e in range(start[j], start[j + 1]):
                rb.state[items[e]] = WAIT
            continue
        ratio = capsum / (c.pw[j] * c.peff[j])
        v = vmin * min(1.0, ratio)
        if ratio >= 1.0:
            pt.aid_open[j] = False
        elif ratio < c.thr and c.conflicts and t - pt.last_aid[j] >= c.aid_every:
            _aid(j, lead, capsum, t, nb, c, pt, cm, count, log)
        moved, mx, my = _push(j, v, clear, t, c, pt, dyn, nav, sc, count)
        for e in range(start[j], start[j + 1]):
            r = items[e]
            if rb.state[r] == PUSH:
                x[r] = pt.px[j]
                y[r] = pt.py[j]
                if moved:
                    rb.hx[r] = mx
                    rb.hy[r] = my
        if hyp(pt.px[j] - c.gx, pt.py[j] - c.gy) < c.gr:
            _delivered(j, lead, capsum, t, c, rb, pt, sc, count, log)
