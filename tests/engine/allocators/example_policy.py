"""A small allocation policy registered by the tests (the documentation's how-to shows the same one).

``first-call``: a free, capable robot that hears a call goes at once for the called part (no bids,
no claims: the first call heard in a step wins); a searching robot takes the part it senses nearest
(straight-line distance). A busy robot never leaves its task. Two hooks, nothing else.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.phases.common import HELP, M_X, M_Y, SEARCH, go_for, gone


@njit(cache=True, error_model="numpy")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Robot ``r`` hears call ``m`` for part ``j``: if searching and able to move it, it goes for it."""
    c, rb, pt, cm = mb.c, mb.rb, mb.pt, mb.cm
    if rb.state[r] == SEARCH and ((c.caps[r] >> c.pbit[j]) & 1) != 0 and not gone(r, j, c, rb, pt):
        go_for(r, j, HELP, t, cm.msg[cur, m, M_X], cm.msg[cur, m, M_Y], rb)


@njit(cache=True, error_model="numpy")
def sensed_cost(r: int, j: int, dist: float, theta: float, mb) -> float:
    """A searching robot takes the part it senses nearest."""
    return dist
