"""Greedy with a one-message claim (MODEL.md 15): the naive baseline that coordinates.

It is :mod:`.greedy` (each free robot takes the known part it can move that it reaches soonest;
calls are answered without bids) plus one message: a robot that goes for a part it can move alone
(its capacity at least the part's weight) broadcasts a claim for it, when it picks it by sensing
(:func:`took`) and when it answers a call (:func:`settle`). A robot that hears a claim:

- leaves the part alone for ``protocol.recall_interval`` steps (as the immune protocol's robots do
  when they hear that another won a part: ``taken_until``), so a free robot does not pick it;
- if it is on its way to that part, not yet at it, it yields and searches again (a ``leave``,
  not needed), unless it claimed the part itself and has the lower id: of two robots that claim
  one part in the same step, the lower id keeps it (the tie rule of MODEL.md 8), and the other
  yields when it hears that claim.

A part that needs several robots is claimed by nobody: its helpers gather first-come, as under
greedy, and the first to wait calls for more (:func:`rescuebots.engine.phases.allocation.call_for_helpers`).
Nothing else is negotiated: no bids, no awards, no renewals, and a lost claim is simply not heard
(the robots that missed it may head for the part too; at the part the first capable arrivals
attach and the others go back to searching). A busy robot never leaves its task, so the conflict
switch (MODEL.md 9) does not apply and no aid is called for. The weights are not used.

Its hooks (:data:`rescuebots.engine.allocators.registry.HOOKS`): :func:`hear_call`, :func:`settle`,
:func:`sensed_cost` and :func:`took`, as greedy's and claiming; :func:`hear_claim`.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.allocators import greedy
from rescuebots.engine.allocators.greedy import travel_time
from rescuebots.engine.phases.common import (
    APPROACH,
    EV_CLAIM,
    EV_LEAVE,
    HELP,
    LEAVE_NOT_NEEDED,
    MSG_CLAIM,
    SEARCH,
    event,
    go_for,
    gone,
    post,
)


@njit(cache=True, error_model="numpy", inline="always")
def _alone(r: int, j: int, c) -> bool:
    """Whether robot ``r`` moves part ``j`` alone (capable, and its capacity at least the weight)."""
    return ((c.caps[r] >> c.pbit[j]) & 1) != 0 and c.rcapy[r] >= c.pw[j]


@njit(cache=True, error_model="numpy", inline="always")
def _claim(r: int, j: int, nb: int, t: int, mb, note: bool) -> None:
    """Robot ``r`` has gone for part ``j``: if it moves the part alone, it claims it (a ``claim``
    event if ``note``: where no event said so already)."""
    c = mb.c
    if _alone(r, j, c) and post(nb, MSG_CLAIM, 0, r, j, 0.0, c.rcapy[r], t, c, mb.cm, mb.count, mb.pt) and note and mb.log.on:
        event(mb.log, t, EV_CLAIM, r, j, 0.0, 0.0)


@njit(cache=True, error_model="numpy")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Greedy's answer to a call (:func:`rescuebots.engine.allocators.greedy.hear_call`), for a part
    ``r`` does not believe claimed by another."""
    if mb.rb.taken_until[r, j] <= t:
        greedy.hear_call(r, m, j, sender, cur, nb, t, mb)


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Every robot that kept a called part this step goes for it (``help``), if still free, the part
    not delivered and not claimed by another meanwhile; one that moves it alone claims it."""
    c, rb, bd, pt, log = mb.c, mb.rb, mb.bd, mb.pt, mb.log
    for r in range(c.R):
        j = bd.part[r]
        if j >= 0:
            bd.part[r] = -1
            if rb.state[r] == SEARCH and not gone(r, j, c, rb, pt) and rb.taken_until[r, j] <= t:
                go_for(r, j, HELP, t, bd.x[r], bd.y[r], rb)
                if log.on:
                    event(log, t, EV_CLAIM, r, j, bd.cost[r], 0.0)
                _claim(r, j, nb, t, mb, False)


@njit(cache=True, error_model="numpy", inline="always")
def sensed_cost(r: int, j: int, dist: float, theta: float, mb) -> float:
    """A searching robot takes the part it senses that it reaches soonest (greedy's rule; sensing
    skips the parts it believes claimed)."""
    return travel_time(r, dist, mb.c)


@njit(cache=True, error_model="numpy")
def took(r: int, j: int, nb: int, t: int, mb) -> None:
    """A searching robot went for a part it sensed: it claims it if it moves it alone."""
    _claim(r, j, nb, t, mb, True)


@njit(cache=True, error_model="numpy")
def hear_claim(r: int, m: int, j: int, sender: int, cur: int, t: int, mb) -> None:
    """Robot ``r`` hears ``sender``'s claim of part ``j``: it leaves the part alone for a while and,
    if on its way to it, yields, unless it claimed it too and has the lower id."""
    c, rb, log = mb.c, mb.rb, mb.log
    heading = rb.target[r] == j and (rb.state[r] == APPROACH or rb.state[r] == HELP)
    if heading and _alone(r, j, c) and r < sender:
        return  # it claimed the part too, and keeps it
    rb.taken_until[r, j] = t + c.recall
    rb.heard_free[r, j] = False
    if heading:
        rb.state[r] = SEARCH
        rb.target[r] = -1
        rb.wp_until[r] = 0
        if log.on:
            event(log, t, EV_LEAVE, r, j, float(LEAVE_NOT_NEEDED), 0.0)
