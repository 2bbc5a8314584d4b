"""Pushing parts (MODEL.md 4): speed by capacity over weight times effort, a part too heavy for one
robot moved by two, a hard push calling for aid, pushers at the rim, delivery at the goal."""

from __future__ import annotations

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.cost import normalisation
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import (
    base_data,
    events,
    heavy_scenario,
)

INTUITIVE = load_weights("intuitive")


def test_lone_robot_pushes_one_part_straight_to_the_goal_in_the_predicted_steps():
    s = scenario_from_data(base_data(), "lone")
    res = run_mission(s, INTUITIVE, trace=True)
    # approach: from 10 units away to contact (radii 0.5 + 1 plus 0.5) at speed 1;
    # push: the part's centre from x=30 to inside the goal (x > 75) at speed 1 * min(1, 2/1)
    approach = (10.0 - (0.5 + 1.0 + K.CONTACT)) / 1.0
    push = (50.0 - 5.0) / 1.0
    assert res.completed
    assert abs(res.steps - (approach + push)) <= 2, res.steps
    assert res.delivered == {"p": res.steps}


def test_push_speed_follows_capacity_over_weight_times_effort():
    d = base_data()
    d["parts"][0].update(weight=1.0, effort=2.0)
    d["robots"][0]["capacity"] = 1.5  # ratio 0.75 of full speed
    res = run_mission(scenario_from_data(d, "slow"), INTUITIVE, conflicts=False)
    expected = 8.0 + 45.0 / 0.75
    assert abs(res.steps - expected) <= 2, res.steps


def test_a_part_too_heavy_for_one_robot_is_delivered_by_two_together():
    res = run_mission(heavy_scenario(0.0), INTUITIVE, trace=True)
    assert res.completed
    tr = res.trace.robots
    both = np.where((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH) & (tr[:, 0, 4] == 0) & (tr[:, 1, 4] == 0))[0]
    assert both.size > 10, "both robots pushed the part together"
    # before the helper came, the finder waited
    assert res.state_steps["a"]["wait"] > 0 and res.state_steps["b"]["help"] > 0
    # the part never moved while only one robot was at it
    parts = res.trace.parts
    moved = np.where(np.abs(np.diff(parts[:, 0, 0])) > 0)[0] + 1
    last = res.delivered["p"]  # at the delivery step the pushers are already released
    assert moved[-1] == last
    assert np.all(np.isin(moved[:-1], both))
    assert events(res, K.EV_DELIVER)[0][4] == 6.0  # delivered with both capacities


def test_the_effort_term_is_the_parts_weight_times_its_effort_factor():
    """A robot that weighs only effort goes for the lighter of two parts with the same effort factor."""
    d = base_data()
    d["robots"][0].update(position=[50.0, 50.0], heading=0.0)
    d["parts"] = [  # at the same distance and angle; the heavier one first, so that a tie would pick it
        {"id": "heavy", "position": [50.0, 55.0], "radius": 1.0, "weight": 1.8, "effort": 1.0, "capability": "push"},
        {"id": "light", "position": [50.0, 45.0], "radius": 1.0, "weight": 0.5, "effort": 1.0, "capability": "push"},
    ]
    s = scenario_from_data(d, "effort")
    assert normalisation(s)[3] == 1.8  # the largest weight x effort
    w = np.zeros(7)
    w[3] = 1.0
    res = run_mission(s, w, trace=True)
    first = events(res, K.EV_FOUND)[0]
    assert s.parts[int(first[3])].id == "light"


def test_a_hard_push_calls_for_aid_and_the_helper_speeds_it_up():
    """A lone robot pushes a part whose weight x effort is three times its capacity: its speed is a
    third of its maximum, below the difficulty threshold (MODEL.md 4). It calls for aid; a searching
    robot comes, joins, and the part moves faster."""
    d = base_data()
    d["goal"] = {"position": [90.0, 50.0], "radius": 4.0}
    d["robots"] = [
        {"id": "a", "position": [20.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0},
        {"id": "b", "position": [20.0, 80.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0, "detection_range": 12.0},
    ]
    d["parts"] = [{"id": "p", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 3.0, "capability": "push"}]
    res = run_mission(scenario_from_data(d, "aid"), INTUITIVE, trace=True)
    assert res.completed and res.counters["aid_calls"] >= 1
    aid = [e for e in events(res, K.EV_CALL) if int(e[4]) == K.CALL_AID]
    joins = events(res, K.EV_JOIN)
    helper = [e for e in joins if int(e[2]) == 1]
    assert aid and helper and helper[0][0] > aid[0][0]
    t_join = int(helper[0][0])
    x = res.trace.parts[:, 0, 0]
    before = x[t_join - 5] - x[t_join - 10]
    after = x[t_join + 10] - x[t_join + 5]
    assert abs(before - 5 / 3) < 0.05, before  # a third of full speed, alone
    assert after > 2.5 * before, (before, after)  # capacity 3 of 3: full speed


def test_a_fast_robot_delivers_without_overshooting_the_goal():
    """Speed 20, a part 45 units from a goal of radius 5: before, the part oscillated round the goal."""
    d = base_data()
    d["robots"][0].update(speed=20.0, turn_rate=3.0)
    res = run_mission(scenario_from_data(d, "speed20"), INTUITIVE, trace=True)
    assert res.completed and res.steps < 20, res.steps


def test_a_pusher_attaches_at_the_rim_and_never_jumps():
    from rescuebots.scenarios.library import load_named_scenario

    s = load_named_scenario("cart")
    res = run_mission(s, INTUITIVE, seed=3, trace=True)
    rob = res.trace.robots
    step = np.hypot(*np.diff(rob[:, :, :2], axis=0).transpose(2, 0, 1))
    speed = np.array([r.speed for r in s.robots])
    assert (step <= speed[None, :] + 1e-9).all()  # no robot ever moves faster than its speed
    for e in events(res, K.EV_JOIN):
        t, r, j = int(e[0]), int(e[2]), int(e[3])
        gap = np.hypot(*(rob[t, r, :2] - res.trace.parts[t, j, :2]))
        moved = np.hypot(*(res.trace.parts[t, j, :2] - res.trace.parts[t - 1, j, :2]))  # a moving part came closer
        rim = s.parts[j].radius + s.robots[r].radius
        assert rim - moved - 1e-9 <= gap <= rim + K.CONTACT + moved + 1e-9, (t, r, j, gap, rim)  # at the rim, not at the centre
