"""The trace (ours): every robot's pose, state and target, every part's position, status and
priority, and every moving obstacle's position, at each step (columns of
:class:`rescuebots.engine.api.Trace`); and what each robot knows: the step at which each debris
map learnt each obstacle, and each change of what a robot believes of a part (``KNOW_*``: its
target, in mind as free, taken by another, delivered; where it believes it lies; the priority it
believes), so that a viewer can show a robot's own map and beliefs at any step. Recording reads
the state and changes nothing in it.
"""

from __future__ import annotations

import math

from numba import njit

from rescuebots.engine.phases.common import FAILED, PUSH, SEARCH, grown

#: What a robot believes of a part (a ``beliefs`` row's code): nothing in mind; in mind as free to
#: take (heard of, or seen, and remembered at a place); its target (heading for it, waiting at it or
#: pushing it); taken by another robot (it heard a claim or an award, for the recall interval);
#: delivered (with ``knowledge: own``: it heard or saw so).
KNOW_NONE, KNOW_FREE, KNOW_TARGET, KNOW_TAKEN, KNOW_DELIVERED = 0, 1, 2, 3, 4
KNOW_NAMES = ("nothing", "in mind", "target", "taken by another", "delivered")
#: Columns of a ``beliefs`` row.
NKB = 7


@njit(cache=True, error_model="numpy")
def record(row: int, c, rb, kn, pt, dyn, nav, log) -> None:
    """Write the state into row ``row`` of the log's trace arrays (robots' state and target from step
    1 on), note the obstacles each debris map has learnt since, and append a ``beliefs`` row
    (step, robot, part, ``KNOW_*`` code, believed x, believed y, believed priority (-1: the team's,
    the truth)) for each robot and part whose belief changed since the last row."""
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
    ka = log.known_at
    for m in range(ka.shape[0]):
        for o in range(ka.shape[1]):
            if ka[m, o] < 0 and nav.known[m, o]:
                ka[m, o] = row
    cbk = kn.known.shape[0] > 0
    last = log.klast
    for r in range(c.R):
        st = rb.state[r]
        for j in range(c.P):
            code = KNOW_NONE
            x = 0.0
            y = 0.0
            if rb.target[r] == j and st != SEARCH and st != FAILED:
                code = KNOW_TARGET
                if st == PUSH:
                    x = pt.px[j]
                    y = pt.py[j]
                else:
                    x = rb.aim_x[r]
                    y = rb.aim_y[r]
            elif c.own and not rb.vrem[r, j]:
                code = KNOW_DELIVERED
            elif rb.taken_until[r, j] > row:
                code = KNOW_TAKEN
            elif rb.heard_free[r, j]:
                code = KNOW_FREE
                if c.own:
                    x = rb.mem_x[r, j]
                    y = rb.mem_y[r, j]
                else:  # the team's knowledge: where the part is
                    x = pt.px[j]
                    y = pt.py[j]
            elif cbk and kn.known[r, j]:
                code = KNOW_FREE
                x = kn.x[r, j]
                y = kn.y[r, j]
            pr = rb.vprio[r, j] if c.own else -1.0
            if code != last[r, j, 0] or x != last[r, j, 1] or y != last[r, j, 2] or pr != last[r, j, 3]:
                last[r, j, 0] = code
                last[r, j, 1] = x
                last[r, j, 2] = y
                last[r, j, 3] = pr
                n = log.kn
                kev = log.kev
                if n >= kev.shape[0]:
                    kev = grown(kev)
                    log.kev = kev
                kev[n, 0], kev[n, 1], kev[n, 2], kev[n, 3], kev[n, 4], kev[n, 5], kev[n, 6] = row, r, j, code, x, y, pr
                log.kn = n + 1
