"""CBBA with coalition slots (MODEL.md 15), each behaviour on a scenario built for it, and its
bundles against an assignment computed by hand."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

INTUITIVE = load_weights("intuitive")


def _two_parts(b_y: float):
    """A finder that cannot grip sees two grip parts and calls both; 'A' is near both, 'B' at height ``b_y``."""
    d = base_data()
    d["goal"] = {"position": [50.0, 76.0], "radius": 3.0}
    d["robots"] = [{"id": "f", "position": [50.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0,
                    "detection_range": 30.0, "speed": 0.01},
                   {"id": "A", "position": [40.0, 60.0], "heading": 0.0, "capabilities": ["grip"], "capacity": 2.0,
                    "detection_range": 0.0, "speed": 1.0},
                   {"id": "B", "position": [90.0, b_y], "heading": 0.0, "capabilities": ["grip"], "capacity": 2.0,
                    "detection_range": 0.0, "speed": 1.0}]
    d["parts"] = [{"id": "p0", "position": [40.0, 70.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "grip"},
                  {"id": "p1", "position": [60.0, 70.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "grip"}]
    d["limits"] = {"step_limit": 3000}
    return scenario_from_data(d, "two-parts")


def test_cbba_delivers_a_lone_light_part_and_gathers_two_robots_for_a_heavy_one():
    lone = run_mission(scenario_from_data(base_data(), "lone"), INTUITIVE, allocator="cbba", trace=True)
    assert lone.completed
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator="cbba", trace=True)
    assert res.completed
    tr = res.trace.robots
    assert np.where((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH))[0].size > 10
    assert events(res, K.EV_DELIVER)[0][4] == 6.0
    slots = {int(e[2]): int(e[5]) for e in events(res, K.EV_BID)}
    assert slots == {0: 0, 1: 1}  # the finder took slot 0, the helper slot 1


def test_cbba_settles_on_one_winner_per_single_robot_part_when_no_message_is_lost():
    res = run_mission(incapable_finder(False), INTUITIVE, allocator="cbba", trace=True)
    assert res.completed and res.counters["messages_lost"] == 0
    call = events(res, K.EV_CALL)[0][0]
    tr = res.trace.robots
    # both may set off on their own first bid; two steps later (an exchange of entries) one remains
    heading = [(tr[t, 1:, 3] == K.HELP) & (tr[t, 1:, 4] == 0) for t in range(int(call) + 4, res.steps)]
    assert all(h.sum() <= 1 for h in heading)
    assert int(events(res, K.EV_DELIVER)[0][2]) == 2  # 'near'


def test_cbba_recovers_from_lost_entries():
    # a lost entry leaves two robots each believing it won, or a task nobody knows is won: the next
    # exchange (a changed entry, or a winner's repeat) settles it, and the part is delivered once
    hit = 0
    for seed in range(30):
        res = run_mission(incapable_finder(False, loss=0.3), INTUITIVE, allocator="cbba", seed=seed, trace=True)
        if not any(int(e[5]) == K.MSG_ENTRY for e in events(res, K.EV_LOST)):
            continue
        hit += 1
        assert res.completed, seed
        assert len(events(res, K.EV_DELIVER)) == 1
    assert hit >= 3, hit


@pytest.mark.parametrize("b_y", [70.0, 10.0])
def test_cbbas_bundles_converge_to_the_assignment_computed_by_hand(b_y):
    from rescuebots.engine.allocators.cbba import DISCOUNT

    s = _two_parts(b_y)
    A, B, p0, p1, goal = (40.0, 60.0), (90.0, b_y), (40.0, 70.0), (60.0, 70.0), (50.0, 76.0)
    dist = lambda a, b: float(np.hypot(a[0] - b[0], a[1] - b[1]))  # noqa: E731
    # by hand: A takes p0 first (its best single task); p1 goes to whoever bids more for it:
    # A's marginal gain of p1 after p0 (reach p0, push it home, then go to p1), or B's for p1 alone
    a_p1 = max(DISCOUNT ** (dist(A, p0) + dist(p0, goal) + dist(goal, p1)),  # after p0
               DISCOUNT ** dist(A, p1) + DISCOUNT ** (dist(A, p1) + dist(p1, goal) + dist(goal, p0))
               - DISCOUNT ** dist(A, p0))  # before p0
    b_p1 = DISCOUNT ** dist(B, p1)
    expected = "A" if a_p1 > b_p1 else "B"
    assert expected == ("B" if b_y == 70.0 else "A")  # the two cases differ
    res = run_mission(s, INTUITIVE, allocator="cbba", trace=True)
    assert res.completed and res.counters["messages_lost"] == 0
    # the calls are heard at step 2, the bundles built, the entries exchanged at step 3: from step 4
    # (and until A, done with p0, may bid anew) the assignment is the one by hand
    tr = res.trace.robots
    want = {1: 0} | ({2: 1} if expected == "B" else {})
    for t in range(4, 10):
        heading = {r: int(tr[t, r, 4]) for r in (1, 2) if tr[t, r, 3] == K.HELP}
        assert heading == want, (t, heading)
    assert int(events(res, K.EV_DELIVER)[0][2]) == 1 and int(events(res, K.EV_DELIVER)[0][3]) == 0
