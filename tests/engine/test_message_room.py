"""The message buffers start small and grow as a step needs (engine/phases/common.py ``room``): a
mission whose robots tell of hundreds of obstacles in one step grows them, and runs exactly as the
same mission with buffers at their full room (MCAP) from the start."""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.check import result_digest
from rescuebots.engine.phases.common import room
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights

W = load_weights("intuitive")


def crowded(n_debris: int = 240):
    """Three robots with a 40-unit sensing range among ``n_debris`` small boxes, each robot on its own
    knowledge (the default): each tells the others of every box it learns, a hundred or more in its first step."""
    rng = np.random.default_rng(3)
    boxes = []
    while len(boxes) < n_debris:
        x, y = (round(float(v), 2) for v in rng.uniform(5.0, 95.0, 2))
        if abs(x - 50.0) < 8.0 and abs(y - 50.0) < 8.0:
            continue  # the robots' corner
        if abs(x - 85.0) < 8.0 and abs(y - 85.0) < 8.0:
            continue  # the goal
        if abs(x - 20.0) < 4.0 and abs(y - 20.0) < 4.0:
            continue  # the part
        boxes.append({"id": f"b{len(boxes)}", "shape": "rect", "min": [x, y], "max": [round(x + 0.6, 2), round(y + 0.6, 2)]})
    robots = [{"id": f"r{k}", "position": [48.0 + 2.0 * k, 50.0], "speed": 1.0, "capabilities": ["push"], "capacity": 2.0,
               "detection_range": 40.0} for k in range(3)]
    d = {"name": "crowded", "world": {"width": 100.0, "height": 100.0}, "goal": {"position": [85.0, 85.0], "radius": 4.0},
         "robots": robots, "obstacles": boxes,
         "parts": [{"id": "p", "position": [20.0, 20.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"}],
         "communication": {"knowledge": "own", "loss": 0.1}, "limits": {"step_limit": 300}}
    return scenario_from_data(d, "crowded")


@njit
def _rows(m):
    """(rows the buffers have, the most one step may send)."""
    return m.cm.msg.shape[1], m.c.MCAP


@njit
def _full_room(m) -> None:
    room(m.cm, m.c.MCAP, m.c.MCAP)


def test_a_step_that_sends_more_than_the_buffers_hold_grows_them_and_changes_nothing():
    s = crowded()
    grown = SteppedMission(s, W, seed=5, trace=True)
    full = SteppedMission(s, W, seed=5, trace=True)
    first, cap = _rows(grown.state)
    _full_room(full.state)
    assert first < 100 < cap and _rows(full.state)[0] == cap
    grown.step(1)
    assert _rows(grown.state)[0] > first, "the first step sends more than the first room: the buffers grow"
    for m in (grown, full):
        while not m.done:
            m.step(50)
    a, b = grown.result(), full.result()
    assert a.counters["messages_sent"] > 2 * first
    assert a.counters["message_overflow"] == 0
    assert result_digest(a) == result_digest(b)  # the result and every array of the trace
