"""A greedy allocation policy (MODEL.md 15): the simplest rule a rescue planner would try first.

Each free robot takes the known part it can move that it can reach soonest (distance over its
speed; a straight line, as the paper's own cost function measures distance). Known parts are those
it senses and those it hears called for. Calls are answered without bids: a searching, capable
robot that hears one or more calls in a step goes, that step, for the one it reaches soonest
(ties to the earlier call). Nothing is claimed, so several robots may head for one part; at the
part the first capable arrivals attach and the others, not needed, go back to searching (the
rule every policy shares, :func:`rescuebots.engine.phases.transport.arrive`): heavy parts gather
their helpers first-come. A busy robot never leaves its task, so the conflict switch (MODEL.md 9)
does not apply and no aid is called for. The weights are not used.

Its hooks (:data:`rescuebots.engine.allocators.registry.HOOKS`): :func:`hear_call`,
:func:`settle` and :func:`sensed_cost`; it has no bids, no claims and no competitions.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.phases.common import EV_CLAIM, HELP, M_X, M_Y, SEARCH, event, go_for, gone, hyp, remember


@njit(cache=True, error_model="numpy", inline="always")
def travel_time(r: int, dist: float, c) -> float:
    """Steps robot ``r`` needs to cover ``dist`` in a straight line at full speed."""
    return dist / c.spd[r]


@njit(cache=True, error_model="numpy")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Robot ``r`` hears a call for part ``j``: if free and capable, it keeps the part it reaches soonest
    of this step's calls (in ``bd.part``, ``bd.cost``), and remembers the part as free."""
    c, rb, bd, pt, cm = mb.c, mb.rb, mb.bd, mb.pt, mb.cm
    if ((c.caps[r] >> c.pbit[j]) & 1) != 0 and not gone(r, j, c, rb, pt) and rb.target[r] != j:
        if rb.state[r] == SEARCH:
            x = cm.msg[cur, m, M_X]  # where the call says the part is
            y = cm.msg[cur, m, M_Y]
            tt = travel_time(r, hyp(x - rb.x[r], y - rb.y[r]), c)
            if bd.part[r] < 0 or tt < bd.cost[r]:
                bd.part[r] = j
                bd.cost[r] = tt
                bd.round[r] = t
                bd.x[r] = x
                bd.y[r] = y
        remember(r, j, cm.msg[cur, m, M_X], cm.msg[cur, m, M_Y], rb)


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Every robot that kept a called part this step goes for it (``help``), if still free and the part not delivered."""
    c, rb, bd, pt, log = mb.c, mb.rb, mb.bd, mb.pt, mb.log
    for r in range(c.R):
        j = bd.part[r]
        if j >= 0:
            bd.part[r] = -1
            if rb.state[r] == SEARCH and not gone(r, j, c, rb, pt):
                go_for(r, j, HELP, t, bd.x[r], bd.y[r], rb)
                if log.on:
                    event(log, t, EV_CLAIM, r, j, bd.cost[r], 0.0)


@njit(cache=True, error_model="numpy", inline="always")
def sensed_cost(r: int, j: int, dist: float, theta: float, mb) -> float:
    """A searching robot takes the part it senses that it reaches soonest (:func:`travel_time`)."""
    return travel_time(r, dist, mb.c)
