"""Moving obstacles (MODEL.md 2; ours: the paper says only that the environment has dynamic obstacles).

Each moves in a straight line (``bounce``) or with a heading that takes a normal step each step
(``random_walk``, from the mission's moving-obstacles stream); walls reflect it, and debris, robots
and parts not yet delivered turn it round (it then stays put that step). One turned round two steps
running is wedged (say between a pushed part and its pushers, each blocking the other for ever):
it takes a heading drawn at random from the same stream instead, until it can move.
"""

from __future__ import annotations

import math

from numba import njit

from rescuebots.engine.phases.common import DELIVERED, wrap
from rescuebots.engine.phases.navigation import debris_hit
from rescuebots.engine.rng import normal, uniform


@njit(cache=True, error_model="numpy")
def move_obstacles(c, rb, pt, dyn) -> None:
    """Step 4: every moving obstacle moves, or is reflected."""
    dx = dyn.dx
    dy = dyn.dy
    dh = dyn.dh
    dr = c.dr
    W = c.W
    H = c.H
    for k in range(c.D):
        if c.dwalk[k] > 0.0:
            dh[k] = wrap(dh[k] + c.dsd[k] * normal(dyn.env, dyn.spare))
            _face(k, dyn)
        sp = c.dspeed[k]
        nx_ = dx[k] + sp * dyn.dc[k, 0]
        ny_ = dy[k] + sp * dyn.dc[k, 1]
        ok = nx_ >= dr[k] and nx_ <= W - dr[k] and ny_ >= dr[k] and ny_ <= H - dr[k]
        if not ok:
            if nx_ < dr[k] or nx_ > W - dr[k]:
                dh[k] = wrap(math.pi - dh[k])
            if ny_ < dr[k] or ny_ > H - dr[k]:
                dh[k] = wrap(-dh[k])
            _face(k, dyn)
            continue
        ok = debris_hit(nx_, ny_, nx_, ny_, dr[k], c) < 0
        if ok:
            for r in range(c.R):
                ex = nx_ - rb.x[r]
                ey = ny_ - rb.y[r]
                if ex * ex + ey * ey < (dr[k] + c.rrad[r]) * (dr[k] + c.rrad[r]):
                    ok = False
                    break
        if ok:
            for j in range(c.P):
                ex = nx_ - pt.px[j]
                ey = ny_ - pt.py[j]
                if pt.status[j] != DELIVERED and ex * ex + ey * ey < (dr[k] + c.prad[j]) * (dr[k] + c.prad[j]):
                    ok = False
                    break
        if ok:
            dx[k] = nx_
            dy[k] = ny_
            dyn.stuck[k] = False
        else:
            if dyn.stuck[k]:  # blocked both ways: a new heading at random
                dh[k] = wrap(2.0 * math.pi * uniform(dyn.env))
            else:
                dh[k] = wrap(dh[k] + math.pi)
            dyn.stuck[k] = True
            _face(k, dyn)


@njit(cache=True, error_model="numpy", inline="always")
def _face(k: int, dyn) -> None:
    """Moving obstacle ``k``'s heading changed: its direction (cos, sin), kept in ``dyn.dc``."""
    dyn.dc[k, 0] = math.cos(dyn.dh[k])
    dyn.dc[k, 1] = math.sin(dyn.dh[k])
