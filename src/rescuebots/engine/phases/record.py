"""The trace (ours): every robot's pose, state and target, every part's position, status and
priority, and every moving obstacle's position, at each step (columns of
:class:`rescuebots.engine.api.Trace`)."""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, error_model="numpy")
def record(row: int, c, rb, pt, dyn, log) -> None:
    """Write the state into row ``row`` of the log's trace arrays (robots' state and target from step 1 on)."""
    tr_r = log.rob
    tr_p = log.part
    tr_d = log.dyn
    for r in range(c.R):
        tr_r[row, r, 0] = rb.x[r]
        tr_r[row, r, 1] = rb.y[r]
        tr_r[row, r, 2] = math.atan2(rb.hy[r], rb.hx[r])
        tr_r[row, r, 3] = rb.state[r]
        tr_r[row, r, 4] = rb.target[r]
    for j in range(c.P):
        tr_p[row, j, 0] = pt.px[j]
        tr_p[row, j, 1] = pt.py[j]
        tr_p[row, j, 2] = pt.status[j]
        tr_p[row, j, 3] = pt.prio[j]
    for k in range(c.D):
        tr_d[row, k, 0] = dyn.dx[k]
        tr_d[row, k, 1] = dyn.dy[k]
