"""The immune protocol (MODEL.md 8 and 9), the paper's method, as an allocation policy.

A *call* (a part its finder cannot move, a robot waiting for helpers, a dropped part, an aid call,
an in-bound competition) is answered by each capable, free robot with a *bid*: its equation-3
cost. With conflicts on, a busy robot bids too when the called part costs it less than its own by
equation 2 (in-process and aiding decisions), and a busy robot that senses a part cheaper than its
own calls for it and bids (in-bound decision). Each decision is on when its bit of ``c.conflicts``
is (:func:`~rescuebots.engine.phases.common.decides`): a busy robot answers an aid call by the
aiding bit, any other call by the in-process bit, and a busy winner drops its part by the bit of
the decision its bid came from (``im.origin``; a bid made while searching counts as in-process).
Bids are resolved two steps after the call: a bidder wins when the capacity of the bids better
than its own (lower cost, ties to the lower id) is below what the part needs, so the cheapest
robots that together suffice win; the others are suppressed. A winner broadcasts a claim and goes (``help``); a busy winner first drops its part
where it lies and announces it.

Its hooks (:data:`rescuebots.engine.allocators.registry.HOOKS`): who answers a call
(:func:`hear_call`: :func:`answer_call`, :func:`will_answer`), how bids are compared
(:func:`hear_bid`), claims (:func:`hear_claim`), who wins (:func:`settle`: :func:`resolve_bids`),
what a searching robot minimises (:func:`sensed_cost`), and when a busy robot may leave its task
(:func:`will_answer` for calls, :func:`compete`: :func:`inbound` for a part it senses).
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.phases.common import (
    CALL_AID,
    CALL_INBOUND,
    CONF_AID,
    CONF_INBOUND,
    CONF_INPROCESS,
    C_DROPS,
    C_INPROCESS,
    EV_BID,
    EV_CALL,
    EV_CLAIM,
    EV_CONFLICT,
    EV_DROP,
    EV_SUPPRESS,
    FAILED,
    HELP,
    MSG_BID,
    MSG_CALL,
    MSG_CLAIM,
    M_CAP,
    M_COST,
    M_ROUND,
    M_SUB,
    M_X,
    M_Y,
    PUSH,
    SEARCH,
    WAIT,
    angle,
    announce_free,
    decides,
    detach,
    event,
    go_for,
    gone,
    hyp,
    post,
    prio,
    put,
    remember,
    room,
    sent_as,
)
from rescuebots.engine.phases.navigation import crossing
from rescuebots.model.cost import cost

#: Steps between a call and the resolution of its bids.
BID_DELAY = 2


@njit(cache=True, error_model="numpy")
def answer_call(r: int, m: int, j: int, cur: int, nb: int, t: int, mb):
    """Robot ``r`` hears call ``m`` (about part ``j``) and bids, or keeps it in mind as a free part (``mb``: the mission's handle)."""
    c, rb, bd, im, pt, dyn, cm, count, log = mb.c, mb.rb, mb.bd, mb.immune, mb.pt, mb.dyn, mb.cm, mb.count, mb.log
    if ((c.caps[r] >> c.pbit[j]) & 1) != 0 and rb.target[r] != j and bd.part[r] < 0 and not gone(r, j, c, rb, pt):
        msg = cm.msg
        jx = msg[cur, m, M_X]  # where the call says the part is
        jy = msg[cur, m, M_Y]
        ddx = jx - rb.x[r]
        ddy = jy - rb.y[r]
        dist = hyp(ddx, ddy)
        theta = angle(rb.hx[r], rb.hy[r], ddx, ddy)
        go, origin = will_answer(r, j, jx, jy, int(msg[cur, m, M_SUB]), msg[cur, m, M_COST], dist, theta, c, rb, pt, dyn)
        if go:
            c3 = cost(c.w[r], c.norm, dist, c.spd[r], theta, c.pload[j], 0.0, c.rcost[r], 0.0, False)
            bd.part[r] = j
            bd.cost[r] = c3
            bd.round[r] = int(msg[cur, m, M_ROUND])
            im.need[r] = msg[cur, m, M_CAP]
            im.better[r] = 0.0
            im.origin[r] = origin
            bd.x[r] = jx
            bd.y[r] = jy
            # broadcast the bid (into the buffer being filled)
            if post(nb, MSG_BID, 0, r, j, c3, c.rcapy[r], bd.round[r], c, cm, count, pt) and log.on:
                event(log, t, EV_BID, r, j, c3, msg[cur, m, M_ROUND])
        remember(r, j, jx, jy, rb)


@njit(cache=True, error_model="numpy")
def will_answer(r: int, j: int, jx: float, jy: float, sub: int, pj: float, dist: float, theta: float, c, rb, pt, dyn):
    """Whether robot ``r`` answers a call (of subtype ``sub``) for part ``j``, said to be at (jx, jy),
    ``dist`` away at angle ``theta``, with priority ``pj`` as the caller knew it: a searching robot does; with conflicts
    on, a busy one does when the called part costs it less than its own by equation 2 (the in-process decision, or the
    aiding one for an aid call). With ``knowledge: own`` the called part's priority is the call's (MODEL.md 14), its
    own part's its own view; with ``team`` both are the pooled ones.

    Returns:
        ``(go, origin)``: the answer and the decision it comes from (``CONF_*``).
    """
    go = False
    origin = CONF_INPROCESS
    kind = CONF_AID if sub == CALL_AID else CONF_INPROCESS  # the decision a busy robot makes (MODEL.md 9)
    if rb.state[r] == SEARCH:
        go = True
    elif decides(c, kind) and rb.state[r] != FAILED:
        x = rb.x
        y = rb.y
        o1 = rb.target[r]
        # equation 2 for the called part and for the current one (where the robot believes it is)
        ax, ay = aim(r, c, rb, pt)
        o1x = ax - x[r]
        o1y = ay - y[r]
        b2 = crossing(x[r], y[r], jx, jy, c.rrad[r], c.rng[r], c, dyn)
        b1 = crossing(x[r], y[r], ax, ay, c.rrad[r], c.rng[r], c, dyn)
        c2 = cost(c.w[r], c.norm, dist, c.spd[r], theta, c.pload[j], pj if c.own else pt.prio[j], c.rcost[r], b2, True)
        c1 = cost(c.w[r], c.norm, hyp(o1x, o1y), c.spd[r], angle(rb.hx[r], rb.hy[r], o1x, o1y),
                  c.pload[o1], prio(r, o1, c, rb, pt), c.rcost[r], b1, True)
        if c2 < c1:
            go = True
            origin = kind
    return go, origin


@njit(cache=True, error_model="numpy")
def aim(r: int, c, rb, pt):
    """Where busy robot ``r`` believes its part is: where it is, for a robot at it (waiting or
    pushing); else where it last saw it or a call said it was (MODEL.md 14)."""
    o1 = rb.target[r]
    if rb.state[r] == WAIT or rb.state[r] == PUSH:
        return pt.px[o1], pt.py[o1]
    return rb.aim_x[r], rb.aim_y[r]


@njit(cache=True, error_model="numpy", inline="always")
def hear_bid(r: int, m: int, j: int, sender: int, cur: int, mb) -> None:
    """Robot ``r`` hears another's bid for the part it bids on: a better one (lower cost, ties to the
    lower id) adds its capacity to what ``r`` must stay under to win."""
    bd, im, cm = mb.bd, mb.immune, mb.cm
    if bd.part[r] == j and bd.round[r] == int(cm.msg[cur, m, M_ROUND]) and sender != r:
        cst = cm.msg[cur, m, M_COST]
        if cst < bd.cost[r] or (cst == bd.cost[r] and sender < r):
            im.better[r] += cm.msg[cur, m, M_CAP]


@njit(cache=True, error_model="numpy", inline="always")
def hear_claim(r: int, m: int, j: int, sender: int, cur: int, t: int, mb) -> None:
    """Robot ``r`` hears that part ``j`` is taken: it leaves it alone for a while."""
    c, rb = mb.c, mb.rb
    rb.taken_until[r, j] = t + c.recall
    rb.heard_free[r, j] = False


@njit(cache=True, error_model="numpy")
def _drop(r: int, o1: int, j: int, nb: int, t: int, mb):
    """A busy winner drops its part ``o1`` where it lies (a conflict decision) and announces it."""
    c, rb, im, pt, cm, sc, count, log = mb.c, mb.rb, mb.immune, mb.pt, mb.cm, mb.sc, mb.count, mb.log
    if rb.state[r] == WAIT or rb.state[r] == PUSH:
        detach(r, o1, c, pt)
    count[C_DROPS] += 1
    count[C_INPROCESS + im.origin[r]] += 1
    if log.on:
        event(log, t, EV_CONFLICT, r, j, float(im.origin[r]), float(o1))
        event(log, t, EV_DROP, r, o1, 0.0, 0.0)
    ax, ay = aim(r, c, rb, pt)
    remember(r, o1, ax, ay, rb)  # the part it dropped, where it believes it lies
    announce_free(r, o1, nb, t, c, rb, pt, cm, sc, count, log)


@njit(cache=True, error_model="numpy")
def resolve_bids(nb: int, t: int, c, rb, bd, im, pt, cm, mb, log):
    """Step 1b: the bids due now are resolved; winners claim their part and go to help."""
    count = mb.count
    for r in range(c.R):
        j = bd.part[r]
        if j < 0 or bd.round[r] + BID_DELAY > t:
            continue
        bd.part[r] = -1
        if rb.state[r] == FAILED:
            continue
        won = im.better[r] < im.need[r] and not gone(r, j, c, rb, pt)
        if not won:
            if log.on:
                event(log, t, EV_SUPPRESS, r, j, bd.cost[r], 0.0)
            continue
        if rb.state[r] != SEARCH:
            if not decides(c, im.origin[r]) or rb.target[r] == j:  # the decision its bid came from
                continue
            _drop(r, rb.target[r], j, nb, t, mb)
        go_for(r, j, HELP, t, bd.x[r], bd.y[r], rb)
        if post(nb, MSG_CLAIM, 0, r, j, bd.cost[r], c.rcapy[r], bd.round[r], c, cm, count, pt) and log.on:
            event(log, t, EV_CLAIM, r, j, bd.cost[r], 0.0)


@njit(cache=True, error_model="numpy")
def inbound(r: int, best: int, best_c: float, nb: int, t: int, mb):
    """The in-bound decision: busy robot ``r`` sensed part ``best`` (equation-2 cost ``best_c``); if it is
    cheaper than its own part, it calls for it and bids at once (a competition)."""
    c, rb, bd, im, pt, dyn, cm, count, log = mb.c, mb.rb, mb.bd, mb.immune, mb.pt, mb.dyn, mb.cm, mb.count, mb.log
    x = rb.x
    y = rb.y
    o1 = rb.target[r]
    ax, ay = aim(r, c, rb, pt)
    b1 = crossing(x[r], y[r], ax, ay, c.rrad[r], c.rng[r], c, dyn)
    o1x = ax - x[r]
    o1y = ay - y[r]
    c1 = cost(c.w[r], c.norm, hyp(o1x, o1y), c.spd[r], angle(rb.hx[r], rb.hy[r], o1x, o1y), c.pload[o1], prio(r, o1, c, rb, pt), c.rcost[r], b1, True)
    rb.announced_at[r, best] = t
    if best_c < c1 and cm.nmsg[nb] + 1 < c.MCAP and not cm.silent[r]:  # a mute robot cannot call
        j = best
        ddx = pt.px[j] - x[r]
        ddy = pt.py[j] - y[r]
        c3 = cost(c.w[r], c.norm, hyp(ddx, ddy), c.spd[r], angle(rb.hx[r], rb.hy[r], ddx, ddy), c.pload[j], 0.0, c.rcost[r], 0.0, False)
        q = cm.nmsg[nb]
        room(cm, q + 2, c.MCAP)
        need = c.pw[j] - pt.att_cap[j]
        put(cm.msg[nb, q], MSG_CALL, CALL_INBOUND, r, j, prio(r, j, c, rb, pt), need, t, pt.px[j], pt.py[j])
        q += 1
        put(cm.msg[nb, q], MSG_BID, 0, r, j, c3, c.rcapy[r], t, pt.px[j], pt.py[j])
        cm.nmsg[nb] += 2
        sent_as(MSG_CALL, count)
        sent_as(MSG_BID, count)
        bd.part[r] = j
        bd.cost[r] = c3
        bd.round[r] = t
        im.need[r] = need
        im.better[r] = 0.0
        im.origin[r] = CONF_INBOUND
        bd.x[r] = pt.px[j]  # it sees it
        bd.y[r] = pt.py[j]
        if log.on:
            event(log, t, EV_CALL, r, j, float(CALL_INBOUND), need)
            event(log, t, EV_BID, r, j, c3, float(t))


@njit(cache=True, error_model="numpy", inline="always")
def found_cost(r: int, j: int, dist: float, theta: float, c) -> float:
    """Equation 3: what a searching robot minimises over the parts it senses (rule 1)."""
    return cost(c.w[r], c.norm, dist, c.spd[r], theta, c.pload[j], 0.0, c.rcost[r], 0.0, False)


# The hooks of the seam (rescuebots.engine.allocators.registry.HOOKS) that are not defined above.


@njit(cache=True, error_model="numpy", inline="always")
def hear_call(r: int, m: int, j: int, sender: int, cur: int, nb: int, t: int, mb) -> None:
    """Robot ``r`` hears call ``m`` for part ``j``: it bids, or keeps the part in mind (:func:`answer_call`)."""
    answer_call(r, m, j, cur, nb, t, mb)


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Step 1b: the bids due now are resolved (:func:`resolve_bids`)."""
    resolve_bids(nb, t, mb.c, mb.rb, mb.bd, mb.immune, mb.pt, mb.cm, mb, mb.log)


@njit(cache=True, error_model="numpy", inline="always")
def sensed_cost(r: int, j: int, dist: float, theta: float, mb) -> float:
    """A searching robot minimises equation 3 over the parts it senses (:func:`found_cost`)."""
    return found_cost(r, j, dist, theta, mb.c)


@njit(cache=True, error_model="numpy", inline="always")
def compete(r: int, best: int, best_c: float, nb: int, t: int, mb) -> None:
    """A busy robot that sensed a cheaper part may compete for it (:func:`inbound`)."""
    inbound(r, best, best_c, nb, t, mb)
