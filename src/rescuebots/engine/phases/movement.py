"""Movement (MODEL.md 3 and 8; search and steering ours): where each robot heads, and its move.

Search: each robot keeps its own coverage map of ``explore_cell`` cells; it heads straight for a
random point (outside known debris) in the least visited of eight randomly drawn cells (a cell
hidden behind known debris counts :data:`HIDDEN_PENALTY` visits more), sliding along debris in its
way, and picks anew on arrival or timeout. A free robot that heard of a free part it can move
searches there first. A robot on its way to a part arrives (:func:`.transport.arrive`) or, if it
has not got closer for :data:`GIVE_UP` steps, gives it up. It heads for where it believes the part
is: where it saw it, or where the call it answered said it was, until it sees it (MODEL.md 14); if
it reaches that place without seeing the part, it searches round there. A robot waiting at a part for helpers
repeats its call, and with ``wait_patience`` set leaves the part when its patience runs out
(:func:`.transport.start_wait`, :func:`leave_wait`; MODEL.md 8.4). Robots turn at most ``turn_rate`` a step and
move at ``speed`` times the cosine of the heading error, never beyond the rim of the part they go
for; every move is swept against the debris (:func:`.navigation.blocked_move`) and, with
``world.robot_collisions`` on (the default), against the other robots and the pushed parts
(:func:`.navigation.bodies_hit`). Robots act in an order drawn each step (MODEL.md 14).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.phases.allocation import call_for_helpers
from rescuebots.engine.phases.common import (
    APPROACH,
    C_ABANDONED,
    EV_LEAVE,
    FAILED,
    HELP,
    LEAVE_GAVE_UP,
    LEAVE_NOT_NEEDED,
    LEAVE_NOT_THERE,
    LEAVE_PATIENCE,
    LYING,
    MOVING,
    SC_BINNED,
    SC_DONE,
    SC_LYINGVER,
    SEARCH,
    WAIT,
    announce_free,
    detach,
    event,
    field_row,
    gone,
    hyp,
    map_of,
    remember,
    see_part,
)
from rescuebots.engine.phases.coverage import enter, visits
from rescuebots.engine.phases.navigation import (
    SLIDE_C,
    SLIDE_S,
    bin_bodies,
    blocked_move,
    los,
    reveal,
    steer,
    turn_toward,
)
from rescuebots.engine.phases.sensing import (
    must_look,
    see_goal,
    sense_debris,
    sense_parts,
)
from rescuebots.engine.phases.spatial import bin_points
from rescuebots.engine.phases.transport import CONTACT, arrive
from rescuebots.engine.rng import uniform, uniform_at
from rescuebots.model.grid import cell_of

#: A robot on its way that has not got closer for this many steps gives the part up.
GIVE_UP = 300
#: Extra visits counted for a search cell whose centre is hidden behind known debris.
HIDDEN_PENALTY = 3


@njit(cache=True, error_model="numpy")
def _bit_index(low: np.uint64) -> int:
    """The index (0-63) of the one bit set in ``low``."""
    k = 0
    while low > np.uint64(1):
        low >>= np.uint64(1)
        k += 1
    return k


@njit(cache=True, error_model="numpy", inline="always")
def search_target(r: int, t: int, c, rb, pt, nav):
    """Where searching robot ``r`` heads: a part it heard of, else its search waypoint.

    Returns:
        ``(tx, ty, fi)``: the point, and the distance-field row to steer by (-1: none).
    """
    x = rb.x
    y = rb.y
    # a part heard of and not taken: search there first
    mem = -1
    md = np.inf
    own = c.own
    bits = rb.heard_bits
    # the parts it keeps in mind, in id order: those of heard_free, found by their words' bits (a bit
    # whose part was forgotten elsewhere is cleared on the way)
    for wd in range(bits.shape[1] if rb.heard_any[r] else 0):
        word = bits[r, wd]
        while word != 0:
            low = word & (~word + np.uint64(1))  # the lowest bit set
            word = bits[r, wd] & ~(low | (low - np.uint64(1)))  # the bits above it, read again: a part put in mind on the way counts
            j = 64 * wd + _bit_index(low)
            if not rb.heard_free[r, j]:
                bits[r, wd] &= ~low
                continue
            if (gone(r, j, c, rb, pt) if own else pt.status[j] != LYING) or rb.taken_until[r, j] > t:
                rb.heard_free[r, j] = False
                bits[r, wd] &= ~low
                continue
            if own and hyp(pt.px[j] - x[r], pt.py[j] - y[r]) - c.prad[j] <= c.rng[r]:
                # it sees the part itself, wherever it believed it: lying, it was sensed above and not
                # taken; pushed by others, or delivered, it is not free: forget it either way
                see_part(r, j, c, rb, pt)
                rb.heard_free[r, j] = False
                bits[r, wd] &= ~low
                continue
            # where it believes the part lies (knowledge own), or where it lies
            dd = hyp(rb.mem_x[r, j] - x[r], rb.mem_y[r, j] - y[r]) if own else hyp(pt.px[j] - x[r], pt.py[j] - y[r])
            if dd < md:
                md = dd
                mem = j
    if mem < 0:
        rb.heard_any[r] = False
    if mem >= 0:
        if md - c.prad[mem] <= c.rng[r]:
            # it sees the place: the part was sensed above and not taken, or it is not there: forget it
            rb.heard_free[r, mem] = False
        tx = rb.mem_x[r, mem] if own else pt.px[mem]
        ty = rb.mem_y[r, mem] if own else pt.py[mem]
    else:
        tx, ty = waypoint(r, t, c, rb, nav)
    return tx, ty, mem


@njit(cache=True, error_model="numpy")
def waypoint(r: int, t: int, c, rb, nav):
    """Searching robot ``r``'s waypoint (x, y): kept, or drawn anew on arrival or timeout."""
    x = rb.x
    y = rb.y
    ecell = c.ecell
    enx = c.enx
    eny = c.eny
    ec = cell_of(x[r], y[r], ecell, eny, enx)
    if ec != rb.ecur[r]:
        rb.ecur[r] = ec
        enter(rb, r, ec)
    wx = rb.wx
    wy = rb.wy
    m = map_of(r, c)
    if rb.wp_until[r] <= t or hyp(wx[r] - x[r], wy[r] - y[r]) < max(1.5, c.spd[r]):
        bestc = -1
        bestv = 1 << 30
        bestdd = np.inf
        for attempt in range(8):
            cc = int(uniform_at(rb.search, r) * enx * eny)
            ci = cc // enx
            cj = cc - ci * enx
            ccx = (cj + 0.5) * ecell
            ccy = (ci + 0.5) * ecell
            dd = hyp(ccx - x[r], ccy - y[r])
            v = visits(rb, r, cc)
            if not los(x[r], y[r], min(ccx, c.W - 1.0), min(ccy, c.H - 1.0), c.rrad[r], c, nav, m):
                v += HIDDEN_PENALTY
            if v < bestv or (v == bestv and dd < bestdd):
                bestv = v
                bestdd = dd
                bestc = cc
        ci = bestc // enx
        cj = bestc - ci * enx
        for attempt in range(4):  # a point of that cell not in known debris
            wx[r] = min(max((cj + uniform_at(rb.search, r)) * ecell, 1.0), c.W - 1.0)
            wy[r] = min(max((ci + uniform_at(rb.search, r)) * ecell, 1.0), c.H - 1.0)
            gc = cell_of(wx[r], wy[r], c.ncell, c.gny, c.gnx)
            if not nav.blocked[m, gc // c.gnx, gc - (gc // c.gnx) * c.gnx]:
                break
        rb.wp_until[r] = t + int(2.0 * hyp(wx[r] - x[r], wy[r] - y[r]) / c.spd[r]) + 20
    return wx[r], wy[r]


@njit(cache=True, error_model="numpy", inline="always")
def _give_up(r: int, j: int, t: int, why: float, c, rb, log):
    """Robot ``r`` leaves part ``j`` for the reason ``why`` (a ``LEAVE_*`` of :class:`.common.Leave`, as a
    float: not needed, gave up on the way, out of patience while waiting, not where it was said to be)
    and searches again."""
    rb.state[r] = SEARCH
    rb.target[r] = -1
    rb.wp_until[r] = 0
    rb.taken_until[r, j] = t + c.recall
    if log.on:
        event(log, t, EV_LEAVE, r, j, why, 0.0)


@njit(cache=True, error_model="numpy")
def leave_wait(r: int, t: int, nb: int, c, rb, pt, cm, sc: np.ndarray, count: np.ndarray, log) -> None:
    """Robot ``r`` has waited at its part longer than its patience: it leaves the part and searches;
    the last to leave announces the part as free (a call, MODEL.md 8.4)."""
    j = rb.target[r]
    detach(r, j, c, pt)
    count[C_ABANDONED] += 1
    _give_up(r, j, t, float(LEAVE_PATIENCE), c, rb, log)
    remember(r, j, pt.px[j], pt.py[j], rb)  # it may come back once others could be free
    announce_free(r, j, nb, t, c, rb, pt, cm, sc, count, log)


@njit(cache=True, error_model="numpy", inline="always")
def heading(r: int, t: int, nb: int, c, rb, pt, cm, sc: np.ndarray, count: np.ndarray, log):
    """Where robot ``r`` heads this step, after the arrivals and give-ups its state brings.

    Returns:
        ``(moves, tx, ty, fi)``: whether it moves, toward what, by which field row.
    """
    st = rb.state[r]
    moves = False
    tx = 0.0
    ty = 0.0
    fi = -1
    if st == SEARCH:
        moves = True
        fi = -2  # the caller asks search_target
    elif st == APPROACH or st == HELP:
        j = rb.target[r]
        dist = hyp(pt.px[j] - rb.x[r], pt.py[j] - rb.y[r])
        seen = dist - c.prad[j] <= c.rng[r]
        if seen:  # it sees the part: it knows where it is (MODEL.md 14)
            rb.aim_x[r] = pt.px[j]
            rb.aim_y[r] = pt.py[j]
        adist = hyp(rb.aim_x[r] - rb.x[r], rb.aim_y[r] - rb.y[r])  # to where it believes the part is
        if seen:
            see_part(r, j, c, rb, pt)  # at the goal, say
        if gone(r, j, c, rb, pt):
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0
        elif dist <= c.rrad[r] + c.prad[j] + CONTACT:
            need = c.pload[j] if pt.aid_open[j] else c.pw[j]
            if pt.att_cap[j] >= need or (pt.status[j] == MOVING and not pt.aid_open[j]):
                # not needed: the first capable arrivals have it
                _give_up(r, j, t, float(LEAVE_NOT_NEEDED), c, rb, log)
            else:
                arrive(r, j, t, c, rb, pt, log)
        elif not seen and adist <= max(1.5, c.rng[r]):
            # it sees the place where the call said the part was, and the part is not there: it
            # searches round there
            _give_up(r, j, t, float(LEAVE_NOT_THERE), c, rb, log)
            a = 2.0 * math.pi * uniform_at(rb.search, r)
            rb.wx[r] = min(max(rb.x[r] + c.rng[r] * math.cos(a), 1.0), c.W - 1.0)
            rb.wy[r] = min(max(rb.y[r] + c.rng[r] * math.sin(a), 1.0), c.H - 1.0)
            rb.wp_until[r] = t + int(2.0 * c.rng[r] / c.spd[r]) + 20
            moves = True
            fi = -2
        elif adist < rb.best_d[r] - 0.05:
            rb.best_d[r] = adist
            rb.best_t[r] = t
            moves = True
        elif t - rb.best_t[r] > GIVE_UP:
            _give_up(r, j, t, float(LEAVE_GAVE_UP), c, rb, log)
        else:
            moves = True
        if moves and fi != -2:
            tx = rb.aim_x[r]
            ty = rb.aim_y[r]
            fi = j
    elif st == WAIT:
        if c.patience >= 0 and t >= rb.wait_until[r]:
            leave_wait(r, t, nb, c, rb, pt, cm, sc, count, log)
            moves = True
            fi = -2  # it searches at once
        elif t - pt.last_call[rb.target[r]] >= c.recall:  # (the call's own first test: no call in between)
            call_for_helpers(r, t, nb, c, rb, pt, cm, count, log)
    # WAIT, or PUSH: the part moves them
    return moves, tx, ty, fi


@njit(cache=True, error_model="numpy", inline="always")
def move(r: int, tx: float, ty: float, fi: int, t: int, c, rb, pt, dyn, nav, cm, mb) -> None:
    """Robot ``r`` steers toward (tx, ty), turns at most its turn rate and moves (sliding along debris):
    by field row ``fi`` on the team's map, or by its own row on its own map (knowledge own)."""
    sc, count = mb.sc, mb.count
    x = rb.x
    y = rb.y
    hx = rb.hx
    hy = rb.hy
    # steer: straight while the line is clear of known debris, else down the field
    ux = tx - x[r]
    uy = ty - y[r]
    if fi >= 0 and c.NO > 0:  # (only when a field can be needed)
        ux, uy = steer(r, x[r], y[r], tx, ty, c.rrad[r], field_row(r, fi, c), map_of(r, c), t, c, nav, count)
    # turn (at most turn_rate) and move forward at speed * cos(remaining error)
    L = math.sqrt(ux * ux + uy * uy)
    if L >= 1e-12:
        ux /= L
        uy /= L
        hx[r], hy[r] = turn_toward(hx[r], hy[r], ux, uy, c.cturn[r], c.sturn[r])
        ce = hx[r] * ux + hy[r] * uy
        if ce > 0.0:
            v = c.spd[r] * ce
            if rb.state[r] != SEARCH:
                ex = tx - x[r]
                ey = ty - y[r]
                v = min(v, max(math.sqrt(ex * ex + ey * ey) - c.rrad[r] - c.prad[rb.target[r]], 0.05))
            forward(r, v, c, rb, pt, dyn, nav, cm, sc, count)


@njit(cache=True, error_model="numpy", inline="always")
def forward(r: int, v: float, c, rb, pt, dyn, nav, cm, sc: np.ndarray, count: np.ndarray) -> None:
    """Robot ``r`` moves ``v`` along its heading, or slides up to 70 degrees either way when debris,
    a wall, a moving obstacle or another body (a robot, a pushed part: :func:`.navigation.blocked_move`)
    is in the way at any point of the move (else it waits); debris it bumps into is revealed."""
    st = rb.state[r]
    own = rb.target[r] if st == APPROACH or st == HELP else -1  # the part it goes for is no body to it
    x = rb.x
    y = rb.y
    hx = rb.hx
    hy = rb.hy
    for a in range(5):
        mx = hx[r] * SLIDE_C[a] - hy[r] * SLIDE_S[a]
        my = hx[r] * SLIDE_S[a] + hy[r] * SLIDE_C[a]
        nx_ = x[r] + v * mx
        ny_ = y[r] + v * my
        hit = blocked_move(x[r], y[r], nx_, ny_, c.rrad[r], c.rrad[r], r, own, c, rb, pt, dyn)
        if a > 0:
            nav.nav_i[r, 1] = -1  # off the straight line: look again next step
        if hit == -1:
            x[r] = nx_
            y[r] = ny_
            break
        if hit >= 0 and not nav.known[map_of(r, c), hit]:
            reveal(hit, r, c, nav, cm, sc, count)  # bumped into it


@njit(cache=True, error_model="numpy")
def robots_act(pol, t: int, nb: int, c, rb, bd, pt, dyn, nav, cm, mb, log):
    """Step 2: robots act one after another, in an order drawn anew each step from the mission's
    order stream (MODEL.md 14: no robot wins a race by its id): the ids in turn from a random first
    robot, upward or downward. Each senses, decides, then heads somewhere and moves.

    ``mb`` is the mission's handle, for its counters (``sc``, ``count``): read here, they are no
    array arguments, which every call would count (see :mod:`rescuebots.engine.borrowed`)."""
    sc = mb.sc
    count = mb.count
    if c.pnx * c.pny > 1 and sc[SC_BINNED] != sc[SC_LYINGVER] + 1:
        # only lying parts are sensed, and a part comes to lie somewhere new only with a new
        # SC_LYINGVER: binned then, the grid holds every lying part where it lies (the others,
        # wherever they were, are passed over as not lying)
        bin_points(pt.px, pt.py, c.P, c.pcell, c.pnx, c.pny, pt.gstart, pt.gitems, pt.gfill, pt.status, -1)  # every part
        sc[SC_BINNED] = sc[SC_LYINGVER] + 1
    if c.collide and c.rnx * c.rny > 1:
        bin_bodies(c, rb, pt)  # bodies (large teams)
    # this step's order: the ids from a random first one, up or down (one draw a step): each robot is
    # first as often as any other, and of any two robots each acts first in half the steps
    u = uniform(rb.ostream) * 2 * c.R
    first = int(u) % c.R
    down = u >= c.R
    for i in range(c.R):
        r = first + i if not down else first - i
        r = r - c.R if r >= c.R else (r + c.R if r < 0 else r)
        if rb.state[r] == FAILED:
            continue
        sense_debris(r, c, rb, nav, cm, sc, count)
        if c.own and rb.ndlv[r] < sc[SC_DONE]:  # (see_goal's own first test)
            see_goal(r, c, rb, pt, sc)
        if must_look(r, rb, sc):
            sense_parts(pol, r, t, nb, c, rb, bd, pt, dyn, cm, mb, log)
        moves, tx, ty, fi = heading(r, t, nb, c, rb, pt, cm, sc, count, log)
        if not moves:
            continue
        if fi == -2:
            tx, ty, fi = search_target(r, t, c, rb, pt, nav)
        move(r, tx, ty, fi, t, c, rb, pt, dyn, nav, cm, mb)
