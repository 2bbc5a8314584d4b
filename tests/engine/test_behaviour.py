"""The mission engine's behaviour, each on a scenario built for it (MODEL.md sections 4 to 10)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.cost import eq3, normalisation
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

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


@pytest.mark.parametrize("far_wins", [False, True])
def test_a_part_the_finder_cannot_move_goes_to_the_robot_the_cost_function_picks(far_wins):
    s = incapable_finder(far_wins)
    w = np.array([-1.0 if far_wins else 1.0, 0, 0, 0, 0, 0, 0])
    res = run_mission(s, w, trace=True)
    assert res.completed
    calls = events(res, K.EV_CALL)
    assert calls and int(calls[0][2]) == 0 and int(calls[0][4]) == K.CALL_FOUND  # the finder called
    bids = {int(e[2]): e[4] for e in events(res, K.EV_BID)}
    assert set(bids) == {1, 2}
    # the bids are equation 3 of each robot at the moment it heard the call
    step = int(events(res, K.EV_BID)[0][0])
    norm = normalisation(s)
    for r in (1, 2):
        x, y, h = res.trace.robots[step - 1, r, :3]
        px, py = s.parts[0].position
        theta = abs(math.remainder(math.atan2(py - y, px - x) - h, 2 * math.pi))
        assert bids[r] == pytest.approx(eq3(w, norm, math.hypot(px - x, py - y), 1.0, theta, 1.0, 1.0), abs=1e-9)
    winner = min(bids, key=lambda r: (bids[r], r))
    assert winner == (1 if far_wins else 2)
    claims = events(res, K.EV_CLAIM)
    assert [int(e[2]) for e in claims] == [winner]
    delivered_by = int(events(res, K.EV_DELIVER)[0][2])
    assert delivered_by == winner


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


def inbound_scenario():
    d = base_data()
    d["robots"][0]["detection_range"] = 10.0
    d["parts"].append({"id": "q", "position": [55.0, 57.0], "radius": 1.0, "weight": 1.0, "capability": "push"})
    return scenario_from_data(d, "inbound")


def test_the_in_bound_decision_plays_out_differently_with_conflicts_on_and_off():
    s = inbound_scenario()
    w = np.array([-1.0, 0, 0, 0, 0, 0, 0])  # a farther part is cheaper: the robot prefers the one it sees
    on = run_mission(s, w, conflicts=True, trace=True)
    off = run_mission(s, w, conflicts=False, trace=True)
    assert on.completed and off.completed
    conf = events(on, K.EV_CONFLICT)
    assert conf and int(conf[0][4]) == K.CONF_INBOUND and int(conf[0][5]) == 0 and int(conf[0][3]) == 1
    assert not events(off, K.EV_CONFLICT)
    assert off.delivered["p"] < off.delivered["q"]  # without conflicts: the first part first
    assert on.delivered["q"] < on.delivered["p"]  # with: it dropped p for q
    assert on.counters["conflicts_in_bound"] == 1 and off.counters["drops"] == 0


def test_step_limit_and_penalty():
    d = base_data(limits={"step_limit": 20, "penalty": 777})
    res = run_mission(scenario_from_data(d, "short"), INTUITIVE)
    assert res.steps == 20 and res.score == 777 and not res.completed


def test_a_u_shaped_wall_between_part_and_goal_does_not_trap_the_robot():
    # the part and its robot sit inside a U whose closed side faces the goal
    d = base_data()
    d["robots"][0].update(position=[24.0, 50.0], heading=0.0, detection_range=6.0)
    d["parts"][0]["position"] = [30.0, 50.0]
    d["obstacles"] = [
        {"id": "u-base", "shape": "rect", "min": [36.0, 38.0], "max": [38.0, 62.0]},
        {"id": "u-top", "shape": "rect", "min": [20.0, 60.0], "max": [38.0, 62.0]},
        {"id": "u-bottom", "shape": "rect", "min": [20.0, 38.0], "max": [38.0, 40.0]},
    ]
    s = scenario_from_data(d, "u-wall")
    for seed in range(3):
        res = run_mission(s, INTUITIVE, seed=seed, trace=True)
        assert res.completed, f"seed {seed}: trapped"
        # out of the open side (about 12 units), round the wall (about 25) and on to the goal (about 45)
        assert res.steps < 200, res.steps
        xs = res.trace.parts[: res.steps, 0, 0]
        assert xs.min() < 20.0, "the part left the U through its open side"

        assert res.counters["fields_built"] >= 1  # it had to plan around the wall
