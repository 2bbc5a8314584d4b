"""Faults (ours, optional; the immune lineage is about fault tolerance): robots fail and recover
at the steps drawn for them when the mission was made (:func:`rescuebots.engine.state.new_mission`,
from the faults stream). A failing robot drops what it waits at or pushes; a recovering one searches.
"""

from __future__ import annotations

from numba import njit

from rescuebots.engine.phases.common import (
    EV_FAIL,
    EV_RECOVER,
    FAILED,
    PUSH,
    SEARCH,
    WAIT,
    detach,
    event,
)


@njit(cache=True, error_model="numpy")
def faults(t: int, c, rb, bd, pt, log):
    """Step 0 of ``t``: failures and recoveries due now. Returns the event buffer and its count."""
    for r in range(c.R):
        if rb.fail_at[r] == t and rb.state[r] != FAILED:
            if rb.state[r] == WAIT or rb.state[r] == PUSH:
                detach(r, rb.target[r], c, pt)
            rb.state[r] = FAILED
            rb.target[r] = -1
            bd.part[r] = -1
            if log.on:
                event(log, t, EV_FAIL, r, -1, 0.0, 0.0)
        elif rb.recover_at[r] == t and rb.state[r] == FAILED:
            rb.state[r] = SEARCH
            rb.wp_until[r] = 0
            if log.on:
                event(log, t, EV_RECOVER, r, -1, 0.0, 0.0)
