"""Allocation: the seam between the world and an allocation policy (MODEL.md 8, 9 and 15).

The phases call these functions and nothing of a policy directly; each asks the mission's policy
(``c.allocator``, one of :data:`ALLOCATOR_NAMES`) what it decides:

- :func:`hear_call`: a robot hears a call for a part (who answers, and how: a bid, a move, or
  only remembering the part as free);
- :func:`hear_bid`, :func:`hear_claim` and :func:`hear_award`: a robot hears another's bid, claim
  or award (how bids are compared);
- :func:`settle`: once a step, after delivery, pending decisions are settled (who wins);
- :func:`sensed_cost`: what a searching robot that senses parts minimises when it picks one;
- :func:`compete`: a busy robot senses a part that costs it less than its own (when a busy robot
  may leave its task).

What every policy shares stays here: a searching robot goes for the part it picked
(:func:`found_by_search`), and a robot waiting at a part too heavy for it calls for helpers
(:func:`call_for_helpers`). A policy is a module of :mod:`rescuebots.engine.allocators` that
implements its part of the five; another policy is a new module and one more branch in each.

Policies (MODEL.md 15):

- ``immune`` (:mod:`~rescuebots.engine.allocators.immune`): the paper's protocol, bids and
  suppression, and with conflicts on the three conflict decisions (each switchable: ``protocol.conflicts``);
- ``greedy`` (:mod:`~rescuebots.engine.allocators.greedy`): each free robot takes the known part
  it can reach soonest; heavy parts gather helpers first-come; a busy robot never leaves its task
  (the conflict switch does not apply, and no aid is called for);
- ``auction`` (:mod:`~rescuebots.engine.allocators.auction`): a MURDOCH-style single-item auction,
  announce, bid and award over the lossy channel, the caller the auctioneer, with coalitions of
  the cheapest bids for parts that need several robots;
- ``oracle`` (:mod:`~rescuebots.engine.allocators.oracle`): the full-information reference,
  centralised and omniscient, a myopic matching of the free robots to the work left whenever the
  situation changes, and no messages: neither optimal nor a bound;
- ``cbba`` (:mod:`~rescuebots.engine.allocators.cbba`): the consensus-based bundle algorithm,
  bundles of ``bundle_length`` tasks and consensus over the robots that hear each other, with
  coalition slots for parts that need several robots.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.allocators import auction, cbba, greedy, immune, oracle
from rescuebots.engine.phases.common import (
    APPROACH,
    AUCTION,
    CALL_WAIT,
    CBBA,
    DELIVERED,
    EV_CALL,
    EV_CLAIM,
    EV_DROP,
    EV_FOUND,
    EV_LEAVE,
    EXTERNAL,
    FAILED,
    GREEDY,
    HELP,
    IMMUNE,
    LEAVE_ORDERED,
    M_X,
    M_Y,
    MSG_CLAIM,
    NO_ORDER,
    ORACLE,
    ORDER_SEARCH,
    PUSH,
    SEARCH,
    WAIT,
    announce_free,
    detach,
    event,
    go_for,
    post,
    post_call,
)

#: Allocation policies, by number (``c.allocator``: ``IMMUNE``, ``GREEDY``, ``AUCTION``, ``ORACLE``, ``CBBA``).
ALLOCATOR_NAMES = ("immune", "greedy", "auction", "oracle", "cbba")
#: Policies that know what no robot could (the whole map and every part from the start): references, not competitors.
FULL_INFORMATION = ("oracle",)


@njit(cache=True, error_model="numpy", inline="always")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Robot ``r`` hears call ``m`` (of buffer ``cur``) from ``sender`` for part ``j``; replies go into buffer ``nb``
    (``mb``: the mission's handle)."""
    c, rb, bd, pt, cm = mb.c, mb.rb, mb.bd, mb.pt, mb.cm
    if c.allocator == GREEDY:
        greedy.hear_call(r, m, j, cur, t, c, rb, bd, pt, cm)
    elif c.allocator == AUCTION:
        auction.hear_call(r, m, j, sender, cur, c, rb, bd, pt, cm)
    elif c.allocator != CBBA and c.allocator != EXTERNAL:
        immune.answer_call(r, m, j, cur, nb, t, mb)
    # CBBA's robots, and those of a mission that keeps what each robot knows (rescuebots.env), learn of the part
    if bd.cb_known.shape[0] > 0:
        cbba.learn(r, j, cm.msg[cur, m, M_X], cm.msg[cur, m, M_Y], bd)


@njit(cache=True, error_model="numpy", inline="always")
def hear_bid(r: int, m: int, j: int, sender: int, cur: int, c, bd, cm) -> None:
    """Robot ``r`` hears bid ``m`` for part ``j`` from ``sender``."""
    if c.allocator == IMMUNE:
        immune.hear_bid(r, m, j, sender, cur, bd, cm)
    elif c.allocator == AUCTION:
        auction.hear_bid(r, m, j, sender, cur, bd, cm)


@njit(cache=True, error_model="numpy", inline="always")
def hear_claim(r: int, j: int, t: int, c, rb) -> None:
    """Robot ``r`` hears that another won part ``j``."""
    if c.allocator == IMMUNE:
        immune.hear_claim(r, j, t, c, rb)


@njit(cache=True, error_model="numpy", inline="always")
def hear_award(r: int, m: int, j: int, cur: int, t: int, c, rb, bd, pt, cm, log) -> None:
    """Robot ``r`` hears that part ``j`` was awarded (the auction's award, ``m`` of buffer ``cur``)."""
    if c.allocator == AUCTION:
        auction.hear_award(r, m, j, cur, t, c, rb, bd, pt, cm, log)


@njit(cache=True, error_model="numpy", inline="always")
def hear_entry(r: int, m: int, cur: int, t: int, c, bd, cm) -> None:
    """Robot ``r`` hears another's entry for a task (CBBA's consensus, ``m`` of buffer ``cur``)."""
    if c.allocator == CBBA:
        cbba.hear_entry(r, m, cur, t, c, bd, cm)


@njit(cache=True, error_model="numpy", inline="always")
def saw(r: int, j: int, c, bd, pt) -> None:
    """Robot ``r`` senses part ``j`` lying (every policy's robots see it; CBBA's, and those of a mission
    that keeps what each robot knows, learn of it)."""
    if bd.cb_known.shape[0] > 0:
        cbba.learn(r, j, pt.px[j], pt.py[j], bd)


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, c, rb, bd, pt, cm, mb, log) -> None:
    """Step 1b: pending decisions are settled; winners go (messages into buffer ``nb``)."""
    sc = mb.sc
    count = mb.count
    if c.allocator == GREEDY:
        greedy.settle(t, c, rb, bd, pt, log)
    elif c.allocator == AUCTION:
        auction.settle(nb, t, c, rb, bd, pt, cm, count, log)
    elif c.allocator == ORACLE:
        oracle.settle(t, c, rb, bd, pt, sc, count, log)
    elif c.allocator == CBBA:
        cbba.settle(nb, t, c, rb, bd, pt, cm, count, log)
    elif c.allocator == IMMUNE:
        immune.resolve_bids(nb, t, c, rb, bd, pt, cm, mb, log)


@njit(cache=True, error_model="numpy")
def obey(nb: int, t: int, c, rb, bd, pt, cm, mb, log) -> None:
    """Step 0b, after the faults and before anything else: the orders given from outside (``bd.order``, set by
    :mod:`rescuebots.env` between two steps, on what the robots were doing then) are carried out,
    and cleared; messages go into buffer ``nb``, sent this step.

    An order is ``ORDER_SEARCH`` (leave any task and search) or a part (go for it, where the robot
    believes it is, and broadcast a claim). A robot that leaves a part it holds lets go of it and
    announces it as free, as a conflict's loser does (MODEL.md 9); a robot given a new task drops
    its pending bid (the policy does not send it elsewhere on an old bid). Orders that change
    nothing are no-ops: searching while searching, the part it already has, a part delivered, a
    part it cannot move, or a failed robot. Without orders (every mission but a driven one) this
    is a loop over the robots that finds none.
    """
    sc = mb.sc
    count = mb.count
    for r in range(c.R):
        a = bd.order[r]
        if a == NO_ORDER:
            continue
        bd.order[r] = NO_ORDER
        st = rb.state[r]
        j0 = rb.target[r]
        if st == FAILED or (a == ORDER_SEARCH and st == SEARCH):
            continue
        if a >= 0 and (pt.status[a] == DELIVERED or ((c.caps[r] >> c.pbit[a]) & 1) == 0 or (a == j0 and st != SEARCH)):
            continue
        bd.part[r] = -1
        if st == WAIT or st == PUSH:
            detach(r, j0, c, pt)
            if log.on:
                event(log, t, EV_DROP, r, j0, 0.0, 0.0)
            announce_free(r, j0, nb, t, c, rb, pt, cm, sc, count, log)
        if a == ORDER_SEARCH:
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0
            if log.on and j0 >= 0:
                event(log, t, EV_LEAVE, r, j0, float(LEAVE_ORDERED), 0.0)
            continue
        x = pt.px[a]
        y = pt.py[a]
        if bd.cb_known.shape[0] > 0 and bd.cb_known[r, a]:
            x = bd.cb_kx[r, a]  # where it believes the part is (MODEL.md 14)
            y = bd.cb_ky[r, a]
        go_for(r, a, HELP, t, x, y, rb)
        if post(nb, MSG_CLAIM, 0, r, a, 0.0, c.rcapy[r], t, c, cm, count, pt) and log.on:
            event(log, t, EV_CLAIM, r, a, 0.0, 0.0)


@njit(cache=True, error_model="numpy", inline="always")
def sensed_cost(r: int, j: int, dist: float, theta: float, c, pt) -> float:
    """What searching robot ``r`` minimises over the parts it senses (``j`` at ``dist``, angle ``theta``)."""
    if c.allocator == GREEDY or c.allocator == AUCTION:
        v = greedy.travel_time(r, dist, c)
    elif c.allocator == ORACLE or c.allocator == CBBA or c.allocator == EXTERNAL:
        v = np.inf  # the oracle, or the team's consensus, decides who goes where
    else:
        v = immune.found_cost(r, j, dist, theta, c)
    return v


@njit(cache=True, error_model="numpy", inline="always")
def compete(r: int, best: int, best_c: float, nb: int, t: int, mb) -> None:
    """Busy robot ``r`` sensed part ``best``, cheaper for it by ``best_c`` than its own: it may compete for it."""
    if mb.c.allocator == IMMUNE:
        immune.inbound(r, best, best_c, nb, t, mb)


@njit(cache=True, error_model="numpy", inline="always")
def found_by_search(r: int, best: int, best_c: float, t: int, rb, pt, log):
    """A searching robot goes for the part it sensed that costs it least (equation 3), where it sees it."""
    go_for(r, best, APPROACH, t, pt.px[best], pt.py[best], rb)
    if log.on:
        event(log, t, EV_FOUND, r, best, best_c, 0.0)




@njit(cache=True, error_model="numpy")
def call_for_helpers(r: int, t: int, nb: int, c, rb, pt, cm, count: np.ndarray, log):
    """Robot ``r`` waits at a part too heavy for the robots there: the lowest-id robot waiting calls
    for helpers, and again every ``recall_interval`` steps."""
    j = rb.target[r]
    lowest = True
    for q in range(r):
        if rb.target[q] == j and rb.state[q] == WAIT:
            lowest = False
            break
    if lowest and t - pt.last_call[j] >= c.recall:
        pt.last_call[j] = t
        need = c.pw[j] - pt.att_cap[j]
        if post_call(nb, CALL_WAIT, r, j, need, t, c, rb, pt, cm, count) and log.on:
            event(log, t, EV_CALL, r, j, float(CALL_WAIT), need)
