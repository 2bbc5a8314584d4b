"""How a mission ended (MODEL.md 8.4 and 10): why a mission that did not complete failed.

At the step limit the engine looks at the team once:

- *deadlock*: some robots wait at parts for helpers and every working robot able to help at any of
  those parts (it has the capability) is itself waiting: nobody is left to come (the paper's
  protocol can end so; with ``wait_patience`` set a robot leaves in time);
- *lost in the search*: not a deadlock, and some part not delivered was never sensed by any robot;
- *other*: neither (parts found but not brought in time: slow pushes, robots stuck, failed robots).

The counters ``ended_deadlocked`` (0 or 1) and ``parts_never_found`` hold the answer
(:func:`rescuebots.engine.api.failure_cause` names it); a completed mission has both 0.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import C_DEADLOCK, C_UNFOUND, DELIVERED, FAILED, WAIT

#: Failure causes, as :func:`rescuebots.engine.api.failure_cause` names them (None: completed).
CAUSES = ("deadlock", "lost in the search", "other")


@njit(cache=True, error_model="numpy")
def outcome(c, rb, pt, count: np.ndarray) -> None:
    """Fill the counters ``ended_deadlocked`` and ``parts_never_found`` for a mission that has ended
    without every part delivered (both 0 otherwise; idempotent)."""
    count[C_DEADLOCK] = 0
    count[C_UNFOUND] = 0
    waited = np.int64(0)  # capabilities of the parts robots wait at, as bits
    for r in range(c.R):
        if rb.state[r] == WAIT:
            waited |= np.int64(1) << c.pbit[rb.target[r]]
    if waited != 0:
        stuck = True
        for r in range(c.R):
            if rb.state[r] != FAILED and rb.state[r] != WAIT and (c.caps[r] & waited) != 0:
                stuck = False
                break
        if stuck:
            count[C_DEADLOCK] = 1
    for j in range(c.P):
        if pt.status[j] != DELIVERED and not pt.seen[j]:
            count[C_UNFOUND] += 1
