"""The mission loop: one step calls the phases in the model's order (MODEL.md 2 to 10).

    0. faults            robots fail and recover                         (.phases.faults)
    0b. orders           a driven mission's orders (rescuebots.env)      (.phases.allocation)
    1. deliver           last step's messages reach their recipients     (.phases.messages, .phases.allocation)
    1b. settle           the allocation policy's winners go              (.phases.allocation)
    2. robots act        sense, decide, head somewhere, move             (.phases.sensing, .phases.movement)
    3. parts move        pushed to the goal; delivery, priorities flow   (.phases.transport)
    4. moving obstacles                                                  (.phases.dynamic)
    5. book-keeping      time per state; this step's recipients, loss    (.phases.messages)
    at the step limit    how a failed mission ended                      (.phases.outcome)

:func:`advance` runs ``k`` steps of a :class:`~rescuebots.engine.state.Mission` in one compiled
call (the run to the end is ``advance(m, limit)``); the state holds everything, so a mission
advanced 1, 37 or all steps at a time is the same mission.

The phases called every step (and the busiest of their callees) take the mission's handle ``mb``
and read its counters (``mb.sc``, ``mb.count``) from it rather than taking them as arrays: an array
argument is reference-counted at every call (a call to the runtime each way, the registers saved
around it), a field read from a handle is not (:mod:`.borrowed`). Measured: 13% of the engine's time.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.borrowed import borrow
from rescuebots.engine.per_policy import per_policy
from rescuebots.engine.phases.allocation import obey, settle
from rescuebots.engine.phases.common import SC_CUR, SC_DONE, SC_T
from rescuebots.engine.phases.dynamic import move_obstacles
from rescuebots.engine.phases.faults import faults
from rescuebots.engine.phases.messages import deliver, send
from rescuebots.engine.phases.movement import robots_act
from rescuebots.engine.phases.outcome import outcome
from rescuebots.engine.phases.record import record
from rescuebots.engine.phases.transport import parts_move


@njit(cache=True, error_model="numpy")
def advance(m, k: int, pol) -> None:
    """Run up to ``k`` steps of mission ``m`` (fewer if it ends: every part delivered, or the step limit),
    with the engine compiled for the policies of key ``pol`` (a compile-time constant: from Python, call
    :func:`advance_for`; see :mod:`rescuebots.engine.phases.allocation`).

    A traced mission (``m.log.on``) records step ``t`` in row ``t`` of its log and appends its events.
    """
    b = borrow(m)  # the phases get handles, not counted references (see .borrowed)
    c, rb, bd, pt, dyn, nav, cm, log, sc, count = b.c, b.rb, b.bd, b.pt, b.dyn, b.nav, b.cm, b.log, b.sc, b.count
    t = sc[SC_T]
    cur = sc[SC_CUR]
    end = min(c.limit, t + k)
    while t < end and sc[SC_DONE] < c.P:
        t += 1
        sc[SC_T] = t
        nb = 1 - cur  # the buffer filled this step
        cm.nmsg[nb] = 0
        if c.fprob > 0.0:
            faults(t, c, rb, bd, pt, cm, log)
        obey(nb, t, c, rb, bd, pt, cm, b, log)
        deliver(pol, cur, nb, t, c, rb, bd, pt, nav, cm, b, log)
        settle(pol, nb, t, b)
        robots_act(pol, t, nb, c, rb, bd, pt, dyn, nav, cm, b, log)
        parts_move(t, nb, c, rb, pt, dyn, nav, cm, b, log)
        move_obstacles(c, rb, pt, dyn)
        for r in range(c.R):
            rb.st_time[r, rb.state[r]] += 1
        send(nb, t, c, rb, cm, b, log)
        cur = nb
        sc[SC_CUR] = cur
        if log.on:
            record(t, c, rb, b.known, pt, dyn, nav, log)
    if t >= c.limit and sc[SC_DONE] < c.P:
        outcome(c, rb, pt, count)


@njit(cache=True)
def finished(m):
    """``(steps, ended)`` of mission ``m``: ended when every part is delivered or the step limit is reached."""
    t = m.sc[SC_T]
    return t, m.sc[SC_DONE] == m.c.P or t >= m.c.limit


def _advance_entry(key: str):
    def advance_policy(m, k: int) -> None:
        advance(m, k, key)
    return advance_policy


def advance_for(key: str):
    """:func:`advance` compiled for the policies of key ``key``: ``advance_for(key)(m, k)`` runs up to ``k`` steps."""
    return per_policy(_advance_entry, key)
