"""Messages (MODEL.md 6): lost, unheard, and more in a step than the buffers hold."""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.engine.check import result_digest
from rescuebots.engine.phases.common import room
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import (
    base_data,
    events,
    incapable_finder,
)

INTUITIVE = load_weights("intuitive")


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


def test_with_every_message_lost_help_never_comes():
    # The finder cannot move the part and calls; with every message lost no one hears it: no bid,
    # no claim, no robot ever on its way to help. (A gripper may still stumble on the part while
    # searching: whether it does is the mission's luck, so it is not asserted either way.)
    s = incapable_finder(False, loss=1.0, step_limit=600)
    for seed in range(4):
        res = run_mission(s, INTUITIVE, seed=seed)
        assert res.counters["calls"] > 0 and res.counters["messages_lost"] == res.counters["messages_sent"] > 0
        assert res.counters["bids"] == 0 and res.counters["claims"] == 0
        assert all(v["help"] == 0 for v in res.state_steps.values())
        assert res.score == (res.steps if res.completed else s.limits.penalty)
    # the same mission with messages delivered: a gripper wins the call, goes to help, and it completes
    ok = run_mission(incapable_finder(False, loss=0.0, step_limit=600), INTUITIVE)
    assert ok.completed and ok.counters["claims"] >= 1 and ok.state_steps["near"]["help"] + ok.state_steps["far"]["help"] > 0


def test_a_robot_that_did_not_hear_a_call_does_not_act_on_it():
    """Robot a waits at a part too heavy for it and calls; b is free, capable and far. With every
    message lost b never bids nor helps; with none lost it does."""
    def mission(loss: float):
        d = base_data()
        d["robots"] = [
            {"id": "a", "position": [20.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0},
            {"id": "b", "position": [20.0, 90.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0, "detection_range": 2.0},
        ]
        d["parts"][0]["weight"] = 2.0
        d["communication"] = {"loss": loss}
        d["limits"] = {"step_limit": 400}
        d["protocol"] = {"wait_patience": None}
        return run_mission(scenario_from_data(d, "deaf"), INTUITIVE, trace=True)

    deaf = mission(1.0)
    assert deaf.counters["calls"] >= 1 and deaf.counters["messages_lost"] == deaf.counters["messages_sent"] > 0
    assert not [e for e in events(deaf, K.EV_BID) if int(e[2]) == 1]
    assert not (deaf.trace.robots[:, 1, 3] == K.HELP).any()
    heard = mission(0.0)
    assert [e for e in events(heard, K.EV_BID) if int(e[2]) == 1] and (heard.trace.robots[:, 1, 3] == K.HELP).any()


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
