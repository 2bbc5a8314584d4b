"""Communication (MODEL.md 6; range and relay ours): delivering last step's messages, and choosing
this step's recipients.

Messages are broadcast. Those sent in a step are delivered at the start of the next: each
recipient hears a call, a bid or a claim and the allocation policy decides what it does
(:mod:`.allocation`); with ``communication.knowledge: own`` it also hears map updates and delivery
announcements (MODEL.md 14). Recipients are every robot that is not failed (within ``range`` of the
sender, or with ``relay`` connected to it through robots within range), kept as a bitset of any
length (a team is not limited to 64 robots); within a finite range they are found on a grid of
cells (:func:`neighbourhoods`), so addressing does not grow with the square of the team; each one then misses the
message with probability ``loss``, decided by a counter-based draw of (step, sender, recipient)
(:func:`rescuebots.engine.rng.link_draw_at`), so loss levels nest.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.phases.allocation import hear_award, hear_bid, hear_call, hear_claim, hear_entry
from rescuebots.engine.phases.common import (
    C_LOST,
    C_SENT,
    EV_LOST,
    FAILED,
    M_FROM,
    M_KIND,
    M_PART,
    MSG_BID,
    MSG_AWARD,
    MSG_CALL,
    MSG_CLAIM,
    MSG_DELIVERED,
    MSG_MAP,
    event,
    hyp,
    learn_delivery,
)
from rescuebots.engine.phases.navigation import learn_obstacle
from rescuebots.engine.phases.spatial import around, bin_points
from rescuebots.engine.rng import link_draw_at, link_key


@njit(cache=True, error_model="numpy")
def deliver(pol, cur: int, nb: int, t: int, c, rb, bd, pt, nav, cm, mb, log) -> None:
    """Step 1: every message of buffer ``cur`` reaches its recipients, in id order (replies go into buffer ``nb``).
    A map update marks its obstacle on the recipient's own map; a delivery announcement updates its
    view of the task graph (knowledge own, MODEL.md 14)."""
    msg = cm.msg
    rec = cm.rec
    R = c.R
    for m in range(cm.nmsg[cur]):
        kind = int(msg[cur, m, M_KIND])
        sender = int(msg[cur, m, M_FROM])
        j = int(msg[cur, m, M_PART])
        for w in range(rec.shape[2]):
            bits = rec[cur, m, w]
            for b in range(min(64, R - 64 * w) if bits != 0 else 0):
                r = 64 * w + b
                if ((bits >> np.uint64(b)) & np.uint64(1)) == 0 or rb.state[r] == FAILED:
                    continue
                if kind == MSG_CALL:
                    hear_call(pol, r, m, j, sender, cur, nb, t, mb)
                elif kind == MSG_BID:
                    hear_bid(pol, r, m, j, sender, cur, mb)
                elif kind == MSG_CLAIM:
                    hear_claim(pol, r, m, j, sender, cur, t, mb)
                elif kind == MSG_AWARD:
                    hear_award(pol, r, m, j, cur, t, mb)
                elif kind == MSG_MAP:
                    if not nav.known[r, j]:
                        learn_obstacle(j, r, c, nav)
                elif kind == MSG_DELIVERED:
                    learn_delivery(r, j, c, rb)
                else:  # MSG_ENTRY
                    hear_entry(pol, r, m, cur, t, mb)


@njit(cache=True, error_model="numpy")
def _set(row: np.ndarray, r: int) -> None:
    row[r >> 6] |= np.uint64(1) << np.uint64(r & 63)


@njit(cache=True, error_model="numpy")
def neighbourhoods(c, rb, cm) -> None:
    """Before this step's messages are addressed: the robots binned on a grid of cells at least the
    communication range wide (so a robot's neighbours are in its own and the eight next cells), and,
    with relay, each robot's component of the graph of working robots within range of one another
    (a mute robot, whose transmitter is down, joins the first component that reaches it, as a leaf:
    it hears it and relays nothing).

    Costs O(R + cells) a step (the cells are at most about 4 R), not O(R^2) a message.
    """
    x = rb.x
    y = rb.y
    state = rb.state
    R = c.R
    start = cm.cell_start
    items = cm.cell_items
    nx = cm.grid[0]
    ny = cm.grid[1]
    cell = cm.cellw[0]
    bin_points(x, y, R, cell, nx, ny, start, items, cm.fill, state, -1)  # every robot
    comp = cm.comp
    if c.relay:
        comp[:] = -1
        queue = cm.queue
        for r0 in range(R):
            if comp[r0] >= 0 or state[r0] == FAILED or cm.silent[r0]:
                continue
            comp[r0] = r0
            head = 0
            tail = 1
            queue[0] = r0
            while head < tail:
                q = queue[head]
                head += 1
                gx0, gx1, gy0, gy1 = around(x[q], y[q], cell, nx, ny)
                for gy in range(gy0, gy1 + 1):
                    for gx in range(gx0, gx1 + 1):
                        k = gy * nx + gx
                        for e in range(start[k], start[k + 1]):
                            r = items[e]
                            if comp[r] < 0 and state[r] != FAILED and hyp(x[r] - x[q], y[r] - y[q]) <= c.crange:
                                comp[r] = r0
                                if not cm.silent[r]:  # a mute robot hears its component but relays nothing
                                    queue[tail] = r
                                    tail += 1
        for r in range(R):
            if comp[r] < 0 and state[r] != FAILED:
                comp[r] = r  # a mute robot no working robot reaches: alone


@njit(cache=True, error_model="numpy")
def address(sender: int, row: np.ndarray, c, rb, cm) -> None:
    """The robots a message from ``sender`` reaches before loss, as bits of ``row`` (range and relay)."""
    x = rb.x
    y = rb.y
    state = rb.state
    R = c.R
    crange = c.crange
    row[:] = 0
    if crange == np.inf:
        for r in range(R):
            if r != sender and state[r] != FAILED:
                _set(row, r)
    elif c.relay:
        # everyone connected to the sender through robots within range
        comp = cm.comp
        for r in range(R):
            if r != sender and comp[r] == comp[sender]:
                _set(row, r)
    else:
        start = cm.cell_start
        items = cm.cell_items
        nx = cm.grid[0]
        ny = cm.grid[1]
        cell = cm.cellw[0]
        gx0, gx1, gy0, gy1 = around(x[sender], y[sender], cell, nx, ny)
        for gy in range(gy0, gy1 + 1):
            for gx in range(gx0, gx1 + 1):
                k = gy * nx + gx
                for e in range(start[k], start[k + 1]):
                    r = items[e]
                    if r != sender and state[r] != FAILED and hyp(x[r] - x[sender], y[r] - y[sender]) <= crange:
                        _set(row, r)


@njit(cache=True, error_model="numpy")
def send(nb: int, t: int, c, rb, cm, mb, log) -> None:
    """Step 5: the recipients of every message of buffer ``nb`` (sent this step), after loss."""
    count = mb.count
    msg = cm.msg
    rec = cm.rec
    loss = c.loss
    R = c.R
    lkey = link_key(c.root[0], t)
    if cm.nmsg[nb] > 0 and c.crange != np.inf:
        neighbourhoods(c, rb, cm)
    for m in range(cm.nmsg[nb]):
        sender = int(msg[nb, m, M_FROM])
        row = rec[nb, m]
        address(sender, row, c, rb, cm)
        for w in range(rec.shape[2]):
            bits = row[w]
            for b in range(min(64, R - 64 * w) if bits != 0 else 0):
                if ((bits >> np.uint64(b)) & np.uint64(1)) == 0:
                    continue
                r = 64 * w + b
                count[C_SENT] += 1
                if loss > 0.0 and (loss >= 1.0 or link_draw_at(lkey, sender, r) < loss):
                    row[w] &= ~(np.uint64(1) << np.uint64(b))
                    count[C_LOST] += 1
                    if log.on:
                        event(log, t, EV_LOST, r, int(msg[nb, m, M_PART]), float(sender), msg[nb, m, M_KIND])
