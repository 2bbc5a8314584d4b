"""Sensing and the robots' own knowledge (MODEL.md 2, 3 and 14; the paper: robots do not know
where the parts are).

A robot senses debris and parts within its detection range; a busy robot remembers the parts it
could move that it senses, and goes for them when free (:func:`.movement.search_target`). The debris
it senses goes on the map it acts on: the team's pooled map (``communication.knowledge: team``), or
its own, which it tells the others of by map updates (``own``, MODEL.md 14); with ``own`` a robot
near the goal also sees the deliveries there (:func:`see_goal`). A part a robot cannot move is broadcast as a call (at most once per
``recall_interval``); a searching robot goes for the part it senses that costs it least (equation
3); a busy one, with the in-bound decision on, weighs a sensed part on its way against its own (the in-bound
decision, :func:`rescuebots.engine.phases.allocation.inbound`; on its way: :func:`on_the_way`).

Both looks are skipped, with the same outcome, while nothing sensable can have come into range:
debris while the robot has moved less than the margin by which all unknown debris was out of range;
parts likewise, unless a part has come to lie somewhere new (``SC_LYINGVER`` counts that).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.phases.allocation import compete, found_by_search, saw, sensed_cost, took
from rescuebots.engine.phases.common import (
    CALL_FOUND,
    CONF_INBOUND,
    EV_CALL,
    EV_FOUND,
    LYING,
    PUSH,
    SC_DONE,
    SC_LYINGVER,
    SEARCH,
    WAIT,
    angle,
    decides,
    event,
    hyp,
    learn_delivery,
    map_of,
    post_call,
    prio,
    remember,
)
from rescuebots.engine.phases.navigation import crossing, reveal
from rescuebots.engine.phases.spatial import around, block, block_edge, sort_small
from rescuebots.model.cost import cost
from rescuebots.model.geometry import point_obstacle_distance


@njit(cache=True, error_model="numpy", inline="always")
def sense_debris(r: int, c, rb, nav, cm, sc: np.ndarray, count: np.ndarray) -> None:
    """Robot ``r`` adds the debris within its range to the map it acts on (the team's, or its own:
    :func:`.navigation.reveal`)."""
    so_f = rb.so_f
    x = rb.x
    y = rb.y
    ex = x[r] - so_f[r, 0]
    ey = y[r] - so_f[r, 1]
    if ex * ex + ey * ey < so_f[r, 2] * so_f[r, 2]:
        return
    margin = np.inf
    known = nav.known[map_of(r, c)]
    if c.onx * c.ony == 1:
        # one cell (few obstacles): all of them, without the grid's indirection
        for k in range(c.NO):
            if not known[k]:
                margin = _sense_obstacle(r, k, margin, c, rb, nav, cm, sc, count)
    else:
        # the obstacles binned in the cells within range plus one cell: any other is farther than
        # the edge of that block, so out of range by at least the edge's distance less the range
        cell = c.ocell
        nx = c.onx
        ny = c.ony
        start = c.ostart
        items = c.oitems
        gx0, gx1, gy0, gy1 = block(x[r], y[r], c.rng[r] + cell, cell, nx, ny)
        margin = max(0.0, block_edge(x[r], y[r], gx0, gx1, gy0, gy1, cell, nx, ny) - c.rng[r])
        for gy in range(gy0, gy1 + 1):
            for gx in range(gx0, gx1 + 1):
                g = gy * nx + gx
                for e in range(start[g], start[g + 1]):
                    k = items[e]
                    if not known[k]:
                        margin = _sense_obstacle(r, k, margin, c, rb, nav, cm, sc, count)
    so_f[r, 0] = x[r]
    so_f[r, 1] = y[r]
    so_f[r, 2] = margin


@njit(cache=True, error_model="numpy", inline="always")
def _sense_obstacle(r: int, k: int, margin: float, c, rb, nav, cm, sc: np.ndarray, count: np.ndarray) -> float:
    """Robot ``r`` looks at obstacle ``k``, unknown to it: within range it is revealed; the sensing margin, updated."""
    dd = point_obstacle_distance(rb.x[r], rb.y[r], c.obs[k]) - c.rng[r]
    if dd <= 0.0:
        reveal(k, r, c, nav, cm, sc, count)
        return margin
    return min(margin, dd)


@njit(cache=True, error_model="numpy")
def near_parts(r: int, x: float, y: float, c, pt):
    """The parts that robot ``r`` at (x, y) could sense, in id order, into ``pt.cand``.

    Returns:
        ``(n, edge)``: their count, and how far the nearest part not among them can be at least.

    They are the parts in its cell of the parts' grid and the eight next to it (cells are at least
    the largest detection range plus the largest part radius wide). Every part farther out is at
    least the distance to that block's edge away: the robot's sensing margin is bounded by it.
    """
    cell = c.pcell
    nx = c.pnx
    ny = c.pny
    start = pt.gstart
    items = pt.gitems
    cand = pt.cand
    gx0, gx1, gy0, gy1 = around(x, y, cell, nx, ny)
    n = 0
    for gy in range(gy0, gy1 + 1):
        for gx in range(gx0, gx1 + 1):
            g = gy * nx + gx
            for e in range(start[g], start[g + 1]):
                cand[n] = items[e]
                n += 1
    sort_small(cand, n)
    return n, block_edge(x, y, gx0, gx1, gy0, gy1, cell, nx, ny)


@njit(cache=True, error_model="numpy", inline="always")
def on_the_way(r: int, ddx: float, ddy: float, dist: float, c, rb, pt) -> bool:
    """Whether a part at (ddx, ddy) from busy robot ``r`` (``dist`` away) lies on its way (MODEL.md 9,
    the in-bound decision): within ``inbound_angle`` of its heading to the goal while it pushes,
    or to its own part while it is on its way there."""
    if rb.state[r] == PUSH:
        wx = c.gx - rb.x[r]
        wy = c.gy - rb.y[r]
    else:
        o1 = rb.target[r]
        wx = pt.px[o1] - rb.x[r]
        wy = pt.py[o1] - rb.y[r]
    L = math.sqrt(wx * wx + wy * wy) * dist
    return L <= 0.0 or (wx * ddx + wy * ddy) >= c.cinbound * L


@njit(cache=True, error_model="numpy", inline="always")
def must_look(r: int, rb, sc: np.ndarray) -> bool:
    """Whether robot ``r`` looks for parts this step (:func:`sense_parts`): a part has come to lie
    somewhere new since it last looked, or it has moved farther than its margin since (else no lying
    part can be in range, and a look would find nothing)."""
    sp_f = rb.sp_f
    ex = rb.x[r] - sp_f[r, 0]
    ey = rb.y[r] - sp_f[r, 1]
    return rb.sp_ver[r] != sc[SC_LYINGVER] or ex * ex + ey * ey >= sp_f[r, 2] * sp_f[r, 2]


@njit(cache=True, error_model="numpy")
def sense_parts(pol, r: int, t: int, nb: int, c, rb, bd, pt, dyn, cm, mb, log):
    """Robot ``r`` looks for lying parts within range (called when :func:`must_look`); broadcasts
    those it cannot move, and decides on the cheapest of the others (a searching robot goes for it;
    a busy one may compete)."""
    sc = mb.sc
    count = mb.count
    st = rb.state[r]
    x = rb.x
    y = rb.y
    sp_f = rb.sp_f
    px = pt.px
    py = pt.py
    best = -1
    best_c = np.inf
    sp_f[r, 0] = x[r]
    sp_f[r, 1] = y[r]
    sp_f[r, 2] = np.inf
    rb.sp_ver[r] = sc[SC_LYINGVER]
    direct = c.pnx * c.pny == 1  # one cell: every part, in id order
    if direct:
        n = c.P
    else:
        n, edge = near_parts(r, x[r], y[r], c, pt)
        sp_f[r, 2] = max(0.0, edge - c.rng[r] - c.prmax)  # a part beyond those looked at is out of range by this at least
    cand = pt.cand
    for q in range(n):
        j = q if direct else cand[q]
        if pt.status[j] != LYING:
            continue
        ddx = px[j] - x[r]
        ddy = py[j] - y[r]
        rch = c.rng[r] + c.prad[j]
        d2 = ddx * ddx + ddy * ddy
        if d2 > rch * rch:
            lim = sp_f[r, 2] + rch
            if d2 < lim * lim * 1.000001:  # (else it is farther than the margin by far more than rounding: the margin stays)
                sp_f[r, 2] = min(sp_f[r, 2], math.sqrt(d2) - rch)
            continue
        sp_f[r, 2] = 0.0
        pt.seen[j] = True
        saw(r, j, c, mb.known, pt)
        if j == rb.target[r]:
            continue
        dist = math.sqrt(d2)
        capable = ((c.caps[r] >> c.pbit[j]) & 1) != 0
        if capable and st != SEARCH:
            remember(r, j, px[j], py[j], rb)  # busy: it goes back for it when free
        if not capable:
            # a part it cannot move: broadcast it (rule 2)
            if t - rb.announced_at[r, j] >= c.recall and pt.att_n[j] == 0:
                rb.announced_at[r, j] = t
                if post_call(nb, CALL_FOUND, r, j, c.pw[j], t, c, rb, pt, cm, count) and log.on:
                    event(log, t, EV_FOUND, r, j, 0.0, 0.0)
                    event(log, t, EV_CALL, r, j, float(CALL_FOUND), c.pw[j])
            continue
        if rb.taken_until[r, j] > t:
            continue
        theta = angle(rb.hx[r], rb.hy[r], ddx, ddy)
        if st == SEARCH:
            cst = sensed_cost(pol, r, j, dist, theta, mb)
        else:
            if not decides(c, CONF_INBOUND) or bd.part[r] >= 0 or st == WAIT or t - rb.announced_at[r, j] < c.recall:
                continue
            if not on_the_way(r, ddx, ddy, dist, c, rb, pt):
                continue
            b = crossing(x[r], y[r], px[j], py[j], c.rrad[r], c.rng[r], c, dyn)
            cst = cost(c.w[r], c.norm, dist, c.spd[r], theta, c.pload[j], prio(r, j, c, rb, pt), c.rcost[r], b, True)
        if cst < best_c:
            best_c = cst
            best = j
    if best >= 0 and st == SEARCH:
        found_by_search(r, best, best_c, t, rb, pt, log)
        took(pol, r, best, nb, t, mb)
    elif best >= 0:
        compete(pol, r, best, best_c, nb, t, mb)


@njit(cache=True, error_model="numpy")
def see_goal(r: int, c, rb, pt, sc: np.ndarray) -> None:
    """With ``knowledge: own``: robot ``r`` within range of the goal sees the parts delivered there
    and learns of those it had not heard of, in the order they were delivered (MODEL.md 14)."""
    if rb.ndlv[r] >= sc[SC_DONE] or hyp(rb.x[r] - c.gx, rb.y[r] - c.gy) > c.rng[r] + c.gr:
        return
    while rb.ndlv[r] < sc[SC_DONE]:
        first = -1
        for j in range(c.P):
            if rb.vrem[r, j] and pt.deliv[j] >= 0 and (first < 0 or pt.deliv[j] < pt.deliv[first]):
                first = j
        if first < 0:
            return
        learn_delivery(r, first, c, rb)
