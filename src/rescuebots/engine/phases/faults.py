"""Faults (ours, optional; the immune lineage is about fault tolerance): robots fail and recover
at the steps drawn for them when the mission was made (:func:`rescuebots.engine.state.new_mission`,
from the faults stream). The scenario's ``faults.kind`` says what a failure is:

- ``stop``: the robot stops. It drops what it waits at or pushes, hears and sends nothing; a
  recovering one searches.
- ``mute``: its transmitter is down. It keeps moving, searching and pushing on what it knows and
  still hears the others, but sends nothing (no call, bid, claim or aid call) and relays nothing.
- ``halve``: its carrying capacity halves (a weak motor). Whatever part it is attached to loses
  that capacity at once; a recovering one gets it back.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.phases.common import (
    EV_FAIL,
    EV_RECOVER,
    FAILED,
    LYING,
    PUSH,
    SEARCH,
    WAIT,
    detach,
    event,
)
from rescuebots.engine.phases.transport import set_off

#: The fault kinds, as ``faults.kind`` names them and the engine numbers them.
STOP, MUTE, HALVE = 0, 1, 2


@njit(cache=True, error_model="numpy")
def _capacity(r: int, delta: float, t: int, c, rb, pt, log) -> None:
    """Robot ``r``'s capacity changes by ``delta``, and with it the part it is attached to: a part
    it waits at that now has the capacity it needs sets off (one pushed short of it stops, in
    :func:`~rescuebots.engine.phases.transport.parts_move`)."""
    c.rcapy[r] += delta
    if rb.state[r] == WAIT or rb.state[r] == PUSH:
        j = rb.target[r]
        pt.att_cap[j] += delta
        if rb.state[r] == WAIT and pt.status[j] == LYING and pt.att_cap[j] >= c.pw[j]:
            set_off(r, j, t, c, rb, pt, log)


@njit(cache=True, error_model="numpy")
def faults(t: int, c, rb, bd, pt, cm, log):
    """Step 0 of ``t``: failures and recoveries due now."""
    for r in range(c.R):
        if rb.fail_at[r] == t:
            if c.fkind == MUTE:
                cm.silent[r] = True
            elif c.fkind == HALVE:
                _capacity(r, -0.5 * c.rcapy[r], t, c, rb, pt, log)
            elif rb.state[r] != FAILED:
                if rb.state[r] == WAIT or rb.state[r] == PUSH:
                    detach(r, rb.target[r], c, pt)
                rb.state[r] = FAILED
                rb.target[r] = -1
                bd.part[r] = -1
            if log.on:
                event(log, t, EV_FAIL, r, -1, float(c.fkind), 0.0)
        elif rb.recover_at[r] == t:
            if c.fkind == MUTE:
                cm.silent[r] = False
            elif c.fkind == HALVE:
                _capacity(r, c.rcapy[r], t, c, rb, pt, log)
            elif rb.state[r] == FAILED:
                rb.state[r] = SEARCH
                rb.wp_until[r] = 0
            if log.on:
                event(log, t, EV_RECOVER, r, -1, float(c.fkind), 0.0)
