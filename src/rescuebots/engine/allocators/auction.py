"""A MURDOCH-style single-item auction (MODEL.md 15), over the same lossy channel as every message.

The standard market-based allocation of multi-robot task allocation (Gerkey and Mataric, "Sold!:
auction methods for multirobot coordination", IEEE Trans. Robotics and Automation 18(5), 2002;
the single-item, announce-bid-award cycle of their MURDOCH; not the sequential single-item auction
of Lagoudakis, Koenig et al., whose bids are the marginal cost of inserting a task in a path): one
part is auctioned at a time by the robot that calls for it, and a robot holds one bid at a time.

- **Announce.** Every call is an auction, and its caller the auctioneer: a robot that found a part
  it cannot move, a robot waiting at a part for helpers (again every ``recall_interval``), a robot
  that let a part go.
- **Bid.** A searching, capable robot that hears one or more announcements in a step bids, the
  next step, on the one it reaches soonest (its travel time, distance over speed in a straight
  line, as :mod:`.greedy` measures it) with its capacity, and then holds that bid (it bids on
  nothing else) until it is awarded or the award is overdue (``BID_DELAY + 1`` steps after the
  announcement).
- **Award, with coalitions.** ``BID_DELAY`` steps after its announcement the auctioneer awards the
  part to the cheapest bids (ties to the lower id) whose capacities together cover what the part
  still needs (its weight less the capacity at it); if all the bids together do not cover it, all
  of them win, and the next call gathers the rest. One award message goes to each winner. An
  auctioneer runs one auction at a time: bids for another of its calls are not kept (that part is
  auctioned again at its next call).
- **Re-announce on timeout.** An auctioneer waiting at its part (for helpers) holds a contract
  with the winners it awarded: it expects the capacity they bid by ``TIMEOUT_FACTOR`` times the
  slowest winner's travel time (its bid) plus ``TIMEOUT_SLACK`` steps after the award. If they
  have not arrived by then (a lost award, or a winner held up or failed), it announces the part
  again at once instead of at its next call (MURDOCH's fault-tolerant re-auction; without the
  contract-renewal messages of Gerkey and Mataric's robots: the auctioneer at the part sees who
  arrives). A lost announcement gets no bid and a lost bid no award; these, and an auctioneer
  not at its part (a robot that found a part it cannot move), are recovered by the next call.
- **Remembering.** A capable robot that hears an announcement keeps the part in mind as free, as
  under the other policies: a free robot that was not awarded it may search there, and take it if
  it finds it first. Robots that hear an award for a part leave it alone for ``recall_interval``
  steps, as after an immune claim.

A busy robot never leaves its task (the conflict switch does not apply, and no aid is called
for); a searching robot goes for the part it senses that it reaches soonest, as in every policy.
The weights are not used.

Its hooks (:data:`rescuebots.engine.allocators.registry.HOOKS`): :func:`hear_call`,
:func:`hear_bid`, :func:`hear_award`, :func:`settle` and :func:`sensed_cost` (the greedy one).
"""

from __future__ import annotations

import math

from numba import njit

from rescuebots.engine.allocators.greedy import travel_time
from rescuebots.engine.phases.common import (
    EV_BID,
    EV_CLAIM,
    FAILED,
    HELP,
    MSG_AWARD,
    MSG_BID,
    M_CAP,
    M_COST,
    M_ROUND,
    M_SUB,
    M_X,
    M_Y,
    SEARCH,
    WAIT,
    event,
    go_for,
    gone,
    hyp,
    post,
    remember,
)

#: Steps between an announcement and its award (as the immune protocol resolves its bids).
BID_DELAY = 2
#: An award's winners are expected within this many times the slowest one's travel time (its bid)...
TIMEOUT_FACTOR = 2.0
#: ... plus these steps, after the award (the award's delivery and the turns and detours a straight line leaves out).
TIMEOUT_SLACK = 10


@njit(cache=True, error_model="numpy")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Robot ``r`` hears the announcement ``m`` of part ``j`` by ``sender``: a free, capable robot
    without a bid keeps the one it reaches soonest of this step's announcements. Nobody keeps the
    part in mind as free: only an award sends a robot to it."""
    c, rb, bd, au, pt, cm = mb.c, mb.rb, mb.bd, mb.auction, mb.pt, mb.cm
    if ((c.caps[r] >> c.pbit[j]) & 1) == 0 or gone(r, j, c, rb, pt) or rb.target[r] == j:
        return
    if rb.state[r] == SEARCH and not au.sent[r]:
        x = cm.msg[cur, m, M_X]
        y = cm.msg[cur, m, M_Y]
        tt = travel_time(r, hyp(x - rb.x[r], y - rb.y[r]), c)
        if bd.part[r] < 0 or tt < bd.cost[r]:
            bd.part[r] = j
            bd.cost[r] = tt
            bd.round[r] = int(cm.msg[cur, m, M_ROUND])
            au.seller[r] = sender
            bd.x[r] = x
            bd.y[r] = y
    remember(r, j, cm.msg[cur, m, M_X], cm.msg[cur, m, M_Y], rb)


@njit(cache=True, error_model="numpy")
def hear_bid(r: int, m: int, j: int, sender: int, cur: int, mb) -> None:
    """Robot ``r`` hears a bid: if it is addressed to ``r`` (the auctioneer, in ``M_SUB``), for the
    auction it runs (or opens), it goes into the book, which keeps the cheapest bids."""
    au, cm = mb.auction, mb.cm
    if int(cm.msg[cur, m, M_SUB]) != r:
        return
    rnd = int(cm.msg[cur, m, M_ROUND])
    if au.book_part[r] < 0:
        au.book_part[r] = j
        au.book_round[r] = rnd
        au.book_n[r] = 0
    elif au.book_part[r] != j or au.book_round[r] != rnd:
        return  # one auction at a time
    cst = cm.msg[cur, m, M_COST]
    K = au.book_who.shape[1]
    n = au.book_n[r]
    if n == K:  # full: the bid replaces the dearest kept, if cheaper
        if cst > au.book_cost[r, n - 1] or (cst == au.book_cost[r, n - 1] and sender > au.book_who[r, n - 1]):
            return
        n -= 1
    # insertion in (cost, id) order
    q = n
    while q > 0 and (au.book_cost[r, q - 1] > cst or (au.book_cost[r, q - 1] == cst and au.book_who[r, q - 1] > sender)):
        au.book_who[r, q] = au.book_who[r, q - 1]
        au.book_cost[r, q] = au.book_cost[r, q - 1]
        au.book_cap[r, q] = au.book_cap[r, q - 1]
        q -= 1
    au.book_who[r, q] = sender
    au.book_cost[r, q] = cst
    au.book_cap[r, q] = cm.msg[cur, m, M_CAP]
    au.book_n[r] = n + 1


@njit(cache=True, error_model="numpy")
def hear_award(r: int, m: int, j: int, cur: int, t: int, mb) -> None:
    """Robot ``r`` hears an award of part ``j``: the winner (``M_SUB``), still free and holding that
    bid, goes to help; everyone else leaves the part alone for a while."""
    c, rb, bd, au, pt, cm, log = mb.c, mb.rb, mb.bd, mb.auction, mb.pt, mb.cm, mb.log
    if int(cm.msg[cur, m, M_SUB]) == r:
        if au.sent[r] and bd.part[r] == j and bd.round[r] == int(cm.msg[cur, m, M_ROUND]):
            bd.part[r] = -1
            au.sent[r] = False
            if rb.state[r] == SEARCH and not gone(r, j, c, rb, pt):
                go_for(r, j, HELP, t, bd.x[r], bd.y[r], rb)
                if log.on:
                    event(log, t, EV_CLAIM, r, j, bd.cost[r], 0.0)
    else:
        rb.taken_until[r, j] = t + c.recall
        rb.heard_free[r, j] = False


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Step 1b: auctions due now are awarded; robots that chose an announcement bid on it; bids
    whose award is overdue lapse."""
    c, rb, bd, au, pt, cm, count, log = mb.c, mb.rb, mb.bd, mb.auction, mb.pt, mb.cm, mb.count, mb.log
    for a in range(c.R):  # contracts: an auctioneer whose winners are overdue announces again
        j = au.due_part[a]
        if j < 0:
            continue
        if (rb.state[a] != WAIT or rb.target[a] != j or pt.att_cap[j] >= min(au.due_cap[a], c.pw[j])
                or pt.last_call[j] > au.due_from[a]):
            au.due_part[a] = -1  # it left, the part moved, the capacity came, or a newer call went out
        elif t >= au.due_at[a]:
            au.due_part[a] = -1
            pt.last_call[j] = -(1 << 40)  # its call for helpers goes out this step
    for a in range(c.R):
        j = au.book_part[a]
        if j < 0 or t < au.book_round[a] + BID_DELAY:
            continue
        au.book_part[a] = -1
        if gone(a, j, c, rb, pt) or rb.state[a] == FAILED:
            au.book_n[a] = 0
            continue
        need = c.pw[j] - pt.att_cap[j]
        got = 0.0
        slowest = 0.0
        for q in range(au.book_n[a]):
            if got >= need:
                break
            got += au.book_cap[a, q]
            slowest = max(slowest, au.book_cost[a, q])
            post(nb, MSG_AWARD, int(au.book_who[a, q]), a, j, au.book_cost[a, q], au.book_cap[a, q], au.book_round[a], c, cm, count, pt)
        au.book_n[a] = 0
        if got > 0.0 and rb.state[a] == WAIT and rb.target[a] == j:
            au.due_part[a] = j
            au.due_from[a] = t
            au.due_at[a] = t + int(math.ceil(TIMEOUT_FACTOR * slowest)) + TIMEOUT_SLACK
            au.due_cap[a] = pt.att_cap[j] + got
    for r in range(c.R):
        j = bd.part[r]
        if j < 0:
            continue
        if au.sent[r]:
            if t > bd.round[r] + BID_DELAY + 1:  # no award came
                bd.part[r] = -1
                au.sent[r] = False
        elif rb.state[r] != SEARCH or gone(r, j, c, rb, pt):
            bd.part[r] = -1
        else:
            au.sent[r] = True
            if post(nb, MSG_BID, int(au.seller[r]), r, j, bd.cost[r], c.rcapy[r], bd.round[r], c, cm, count, pt) and log.on:
                event(log, t, EV_BID, r, j, bd.cost[r], float(bd.round[r]))


@njit(cache=True, error_model="numpy", inline="always")
def sensed_cost(r: int, j: int, dist: float, theta: float, mb) -> float:
    """A searching robot takes the part it senses that it reaches soonest (:func:`travel_time`)."""
    return travel_time(r, dist, mb.c)
