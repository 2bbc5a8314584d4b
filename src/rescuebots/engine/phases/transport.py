"""Transport and delivery (MODEL.md 4, 5 and 8): robots attach to parts, parts move, priorities flow.

The first capable robots to arrive attach; a part moves once the capacity attached reaches its
weight, at the slowest pusher's speed times ``min(1, capacity / (weight * effort))``, steered to
the goal like a body of the cluster's clearance (the larger of the part's and the pushers' radii),
turning no faster than its slowest-turning pusher; the pushers stay where they touched the part
(they attach at its rim and never jump), move with it and turn (at their own rates) to face its heading. A pusher whose body
would hit debris where the part could go walks round the rim toward the part's back while the part
waits (:func:`_reseat`). A pusher whose own speed is then below ``difficulty_threshold``
of its maximum pushes with difficulty (MODEL.md 4: a fast robot held back by a slow partner, or a
part too heavy or awkward for the team's capacity); with the aiding decision on, when more capacity would
speed the part up (capacity below weight x effort), the lowest-id pusher calls for aid, at most
every ``aid_interval`` steps, for the capacity missing to full speed. Helpers that come attach
while the aid call is open and the capacity is short of weight x effort. A part whose centre enters
the goal is delivered and the task graph's priorities flow (equation 1,
:func:`rescuebots.model.taskgraph.deliver`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import (
    CALL_AID,
    CONF_AID,
    C_AIDS,
    C_DELIVERIES,
    DELIVERED,
    EV_CALL,
    EV_DELIVER,
    EV_JOIN,
    EV_PRIORITY,
    EV_PUSH,
    LYING,
    MOVING,
    MSG_DELIVERED,
    PUSH,
    SC_DONE,
    SC_LYINGVER,
    SEARCH,
    WAIT,
    decides,
    event,
    field_row,
    hyp,
    learn_delivery,
    map_of,
    post_at,
    post_call,
)
from rescuebots.engine.phases.navigation import (
    SLIDE_C,
    SLIDE_S,
    bin_bodies,
    blocked_move,
    reveal,
    steer,
    turn_toward,
)
from rescuebots.engine.rng import STREAM_PATIENCE, draw
from rescuebots.model.taskgraph import deliver

#: Contact distance beyond the two radii at which a robot has reached a part (units).
CONTACT = 0.5


@njit(cache=True, error_model="numpy")
def start_wait(r: int, t: int, c, rb) -> None:
    """Robot ``r`` starts waiting at its part at step ``t``, with this wait's patience: it leaves at
    ``wait_until`` (with ``wait_patience`` set). The patience is ``wait_patience`` plus a draw of up
    to half of it, counter-based on (robot, the step the wait began), so that two robots at two
    heavy parts do not leave in the same step and swap parts for ever (MODEL.md 8.4)."""
    rb.state[r] = WAIT
    if c.patience >= 0:
        rb.wait_until[r] = t + c.patience + int(draw(c.root[0], STREAM_PATIENCE, r, t) * (c.patience // 2 + 1))


@njit(cache=True, error_model="numpy")
def set_off(r: int, j: int, t: int, c, rb, pt, log):
    """Part ``j`` has the capacity it needs: it moves, the way robot ``r`` (which completed the
    team) faces, and every robot waiting at it pushes."""
    pt.status[j] = MOVING
    pt.phx[j] = rb.hx[r]
    pt.phy[j] = rb.hy[r]
    for q in range(c.R):
        if rb.target[q] == j and (rb.state[q] == WAIT or q == r):
            rb.state[q] = PUSH
    if log.on:
        event(log, t, EV_PUSH, r, j, pt.att_cap[j], 0.0)


@njit(cache=True, error_model="numpy")
def arrive(r: int, j: int, t: int, c, rb, pt, log):
    """Robot ``r`` attaches to part ``j``: it pushes (the part may start moving) or waits for helpers."""
    pt.att_cap[j] += c.rcapy[r]
    pt.att_n[j] += 1
    if log.on:
        event(log, t, EV_JOIN, r, j, pt.att_cap[j], 0.0)
    if pt.status[j] == MOVING:
        rb.state[r] = PUSH
    elif pt.att_cap[j] >= c.pw[j]:
        set_off(r, j, t, c, rb, pt, log)
    else:
        start_wait(r, t, c, rb)
        if pt.att_n[j] == 1:
            pt.last_call[j] = -(1 << 40)  # the first to wait calls at once


@njit(cache=True, error_model="numpy")
def _aid(j: int, lead: int, capsum: float, t: int, nb: int, c, rb, pt, cm, count: np.ndarray, log):
    """A push with difficulty: the lead pusher calls for aid."""
    pt.last_aid[j] = t
    pt.aid_open[j] = True
    if post_call(nb, CALL_AID, lead, j, c.pload[j] - capsum, t, c, rb, pt, cm, count):
        count[C_AIDS] += 1
        if log.on:
            event(log, t, EV_CALL, lead, j, float(CALL_AID), c.pload[j] - capsum)


@njit(cache=True, error_model="numpy")
def _push(j: int, v: float, clear: float, slow: int, lead: int, t: int, mb):
    """Part ``j`` and its pushers move toward the goal by up to ``v``, steered on the map of its lead
    pusher ``lead`` (the team's, or the lead's own: knowledge own): the part's heading turns at
    most the turn rate of its slowest-turning pusher ``slow``, the move is ``v`` times the cosine of
    the heading error and never beyond the goal's centre, and it slides along debris like a robot.
    The part (a disc of clearance ``clear``) and every pusher are swept against the debris, the
    walls and the moving obstacles, and (each at its own radius) against the other bodies: robots
    not pushing it and other pushed parts (:func:`.navigation.blocked_move`); the pushers keep their
    places at the part (a rigid translation)."""
    c, rb, pt, dyn, nav, cm = mb.c, mb.rb, mb.pt, mb.dyn, mb.nav, mb.cm
    sc = mb.sc
    count = mb.count
    px = pt.px
    py = pt.py
    ux = c.gx - px[j]
    uy = c.gy - py[j]
    to_goal = hyp(ux, uy)
    if c.NO > 0:
        ux, uy = steer(c.R + j, px[j], py[j], c.gx, c.gy, clear, field_row(lead, c.P, c), map_of(lead, c), t, c, nav, count)
    L = math.sqrt(ux * ux + uy * uy)
    if L <= 1e-12:
        return
    ux /= L
    uy /= L
    hx, hy = turn_toward(pt.phx[j], pt.phy[j], ux, uy, c.cturn[slow], c.sturn[slow])
    pt.phx[j] = hx
    pt.phy[j] = hy
    ce = hx * ux + hy * uy
    if ce <= 0.0:
        return  # turning on the spot
    v = min(v * ce, to_goal)
    start = pt.pstart
    items = pt.pitems
    stuck = -1  # the first pusher in the way of a move the part itself could make
    for a in range(5):
        mx = hx * SLIDE_C[a] - hy * SLIDE_S[a]
        my = hx * SLIDE_S[a] + hy * SLIDE_C[a]
        # the part itself (its clearance against debris, its own radius against other bodies): when it
        # is blocked, no pusher can make room
        hit = blocked_move(px[j], py[j], px[j] + v * mx, py[j] + v * my, clear, c.prad[j], -1, j, c, rb, pt, dyn)
        for e in range(start[j], start[j + 1]):
            if hit != -1:
                break
            r = items[e]
            hit = blocked_move(rb.x[r], rb.y[r], rb.x[r] + v * mx, rb.y[r] + v * my, c.rrad[r], c.rrad[r], r, j, c, rb, pt, dyn)
            if hit != -1 and stuck < 0:
                stuck = r
        if a > 0:
            nav.nav_i[c.R + j, 1] = -1
        if hit == -1:
            px[j] += v * mx
            py[j] += v * my
            for e in range(start[j], start[j + 1]):
                r = items[e]
                rb.x[r] += v * mx
                rb.y[r] += v * my
            return
        if hit >= 0 and not nav.known[map_of(lead, c), hit]:
            reveal(hit, lead, c, nav, cm, sc, count)  # the lead feels the bump
    if stuck >= 0:
        _reseat(stuck, j, hx, hy, c, rb, pt, dyn)


#: A pusher in its part's way moves round the part's rim by at most this angle a step (radians).
RESEAT = 0.3


@njit(cache=True, error_model="numpy")
def _reseat(r: int, j: int, hx: float, hy: float, c, rb, pt, dyn) -> None:
    """Pusher ``r`` is in the way of its part ``j`` (its body would hit debris or another body where the part could go):
    it walks round the part's rim toward the part's back (opposite the heading ``hx``, ``hy``), by at
    most :data:`RESEAT` a step, where the way round is free; the part waits for it."""
    ox = rb.x[r] - pt.px[j]
    oy = rb.y[r] - pt.py[j]
    rad = hyp(ox, oy)
    if rad <= 1e-12:
        return
    # the side to turn: toward the back, the shorter way
    cross = ox * -hy - oy * -hx
    sg = 1.0 if cross >= 0.0 else -1.0
    back = math.acos(min(1.0, max(-1.0, -(ox * hx + oy * hy) / rad)))
    for k in range(2):
        a = sg * min(RESEAT, back) if k == 0 else -sg * RESEAT
        if a == 0.0:
            continue
        ca = math.cos(a)
        sa = math.sin(a)
        nx_ = pt.px[j] + ox * ca - oy * sa
        ny_ = pt.py[j] + ox * sa + oy * ca
        if blocked_move(rb.x[r], rb.y[r], nx_, ny_, c.rrad[r], c.rrad[r], r, j, c, rb, pt, dyn) == -1:
            rb.x[r] = nx_
            rb.y[r] = ny_
            return


@njit(cache=True, error_model="numpy")
def _delivered(j: int, lead: int, capsum: float, t: int, nb: int, c, rb, pt, cm, sc: np.ndarray, count: np.ndarray, log):
    """Part ``j`` entered the goal: it is delivered, priorities flow, its pushers search again.
    With ``knowledge: own`` its pushers know it, and the lead announces it (MODEL.md 14)."""
    pt.status[j] = DELIVERED
    pt.deliv[j] = t
    sc[SC_DONE] += 1
    count[C_DELIVERIES] += 1
    deliver(pt.prio, pt.remaining, c.ptr, c.aidx, j)
    if log.on:
        event(log, t, EV_DELIVER, lead, j, capsum, 0.0)
        for e in range(c.ptr[j], c.ptr[j + 1]):
            q = c.aidx[e]
            if pt.remaining[q]:
                event(log, t, EV_PRIORITY, -1, q, pt.prio[q], float(j))
    pt.att_cap[j] = 0.0
    pt.att_n[j] = 0
    if c.own:
        post_at(nb, MSG_DELIVERED, 0, lead, j, 0.0, 0.0, t, (pt.px[j], pt.py[j]), c, cm, count)
    for e in range(pt.pstart[j], pt.pstart[j + 1]):  # its pushers (see pushers)
        r = pt.pitems[e]
        if c.own:
            learn_delivery(r, j, c, rb)
        if rb.target[r] == j and rb.state[r] == PUSH:
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0


@njit(cache=True, error_model="numpy")
def pushers(c, rb, pt) -> None:
    """Each part's pushers, in id order: part ``j``'s are ``pt.pitems[pt.pstart[j]:pt.pstart[j + 1]]``
    (one pass over the robots; a robot pushes one part at most)."""
    start = pt.pstart
    items = pt.pitems
    fill = pt.pfill
    start[:] = 0
    for r in range(c.R):
        if rb.state[r] == PUSH and rb.target[r] >= 0:
            start[rb.target[r] + 1] += 1
    for j in range(c.P):
        start[j + 1] += start[j]
    fill[: c.P] = start[: c.P]
    for r in range(c.R):
        if rb.state[r] == PUSH and rb.target[r] >= 0:
            items[fill[rb.target[r]]] = r
            fill[rb.target[r]] += 1


@njit(cache=True, error_model="numpy")
def parts_move(t: int, nb: int, c, rb, pt, dyn, nav, cm, mb, log):
    """Step 3: every moving part moves with its pushers; a part in the goal is delivered (``mb``: the
    mission's handle, for its counters, as in :func:`.movement.robots_act`)."""
    sc = mb.sc
    count = mb.count
    pushers(c, rb, pt)
    if c.collide and c.rnx * c.rny > 1 and pt.pstart[c.P] > 0:
        bin_bodies(c, rb, pt)  # bodies (large teams)
    start = pt.pstart
    items = pt.pitems
    for j in range(c.P):
        if pt.status[j] != MOVING:
            continue
        capsum = 0.0
        vmin = np.inf
        vmax = 0.0
        clear = c.prad[j]
        lead = -1
        slow = -1
        for e in range(start[j], start[j + 1]):
            r = items[e]
            if slow < 0 or c.cturn[r] > c.cturn[slow]:
                slow = r
            capsum += c.rcapy[r]
            vmin = min(vmin, c.spd[r])
            vmax = max(vmax, c.spd[r])
            clear = max(clear, c.rrad[r])
            if lead < 0:
                lead = r
        if lead < 0 or capsum < c.pw[j]:
            pt.status[j] = LYING
            sc[SC_LYINGVER] += 1
            for e in range(start[j], start[j + 1]):
                start_wait(items[e], t, c, rb)
            continue
        ratio = capsum / c.pload[j]
        v = vmin * min(1.0, ratio)
        if ratio >= 1.0:
            pt.aid_open[j] = False
        elif v < c.thr * vmax and decides(c, CONF_AID) and t - pt.last_aid[j] >= c.aid_every:
            # a pusher pushes with difficulty (its speed below the threshold of its own maximum: the
            # fastest pusher's first) and more capacity would speed the part up: the lead calls for aid
            _aid(j, lead, capsum, t, nb, c, rb, pt, cm, count, log)
        _push(j, v, clear, slow, lead, t, mb)
        for e in range(start[j], start[j + 1]):  # the pushers turn, at their own rates, to face its way
            r = items[e]
            rb.hx[r], rb.hy[r] = turn_toward(rb.hx[r], rb.hy[r], pt.phx[j], pt.phy[j], c.cturn[r], c.sturn[r])
        if hyp(pt.px[j] - c.gx, pt.py[j] - c.gy) < c.gr:
            _delivered(j, lead, capsum, t, nb, c, rb, pt, cm, sc, count, log)
