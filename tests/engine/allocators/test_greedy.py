"""The greedy policy (MODEL.md 15), each behaviour on a scenario built for it."""

from __future__ import annotations

import math

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.check import result_digest
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

INTUITIVE = load_weights("intuitive")


def test_greedy_delivers_a_lone_light_part_as_the_immune_robot_does():
    s = scenario_from_data(base_data(), "lone")
    g = run_mission(s, INTUITIVE, allocator="greedy", trace=True)
    i = run_mission(s, INTUITIVE, trace=True)
    assert g.completed and g.allocator == "greedy"
    assert g.steps == i.steps  # one robot, one part it senses: no allocation to speak of
    assert g.counters["messages_sent"] == 0


def test_greedy_gathers_two_robots_first_come_for_a_part_one_cannot_move():
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator="greedy", trace=True)
    assert res.completed
    assert res.counters["bids"] == 0 and res.counters["claims"] == 0  # no auction: calls only
    assert res.counters["calls"] >= 1
    tr = res.trace.robots
    both = np.where((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH))[0]
    assert both.size > 10, "both robots pushed the part together"
    assert res.state_steps["a"]["wait"] > 0 and res.state_steps["b"]["help"] > 0
    assert events(res, K.EV_DELIVER)[0][4] == 6.0  # delivered with both capacities


def test_greedy_sends_the_robot_that_arrives_soonest_whatever_the_weights():
    # 'near' reaches the part first; weights that make the immune bids pick 'far' change nothing
    far_wins = np.array([-1.0, 0, 0, 0, 0, 0, 0])
    immune = run_mission(incapable_finder(True), far_wins, trace=True)
    assert int(events(immune, K.EV_DELIVER)[0][2]) == 1  # 'far', as the cost function says
    results = [run_mission(incapable_finder(True), w, allocator="greedy", trace=True) for w in (far_wins, INTUITIVE)]
    assert result_digest(results[0]) != result_digest(immune)
    for res in results:
        assert res.completed
        assert int(events(res, K.EV_DELIVER)[0][2]) == 2  # 'near'
    # the weights are not used: identical missions but for the weights recorded
    a, b = (dict(r.to_dict(), weights=None) for r in results)
    assert a == b and np.array_equal(results[0].trace.robots, results[1].trace.robots)


def test_a_searching_greedy_robot_takes_the_sensed_part_it_reaches_soonest():
    d = base_data()
    d["robots"][0].update(position=[50.0, 50.0], detection_range=30.0)
    # the nearer part is behind the robot: equation 3 with an angle weight prefers the one ahead
    d["parts"] = [
        {"id": "ahead", "position": [70.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"},
        {"id": "behind", "position": [40.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"},
    ]
    s = scenario_from_data(d, "two")
    angle_only = np.array([0, 0, 1.0, 0, 0, 0, 0])
    first = {}
    for alloc in ("immune", "greedy"):
        res = run_mission(s, angle_only, allocator=alloc, trace=True)
        assert res.completed
        first[alloc] = int(events(res, K.EV_FOUND)[0][3])
    assert first == {"immune": 0, "greedy": 1}
    assert math.isclose(events(run_mission(s, angle_only, allocator="greedy", trace=True), K.EV_FOUND)[0][4], 10.0)


def test_greedy_busy_robots_never_leave_their_task_even_with_conflicts_on():
    ev = evaluate([load_named_scenario("paper50-05")], INTUITIVE, trials=3, seed=4, allocator="greedy")
    names = list(K.COUNTER_NAMES)
    c = ev.counters[0].sum(axis=(0, 1))
    for k in ("bids", "claims", "drops", "aid_calls", "conflicts_in_process", "conflicts_in_bound", "conflicts_aiding"):
        assert c[names.index(k)] == 0, k
    assert ev.allocator == "greedy"


def test_greedy_runs_on_the_paper_suite_and_its_missions_are_its_own():
    from rescuebots.scenarios.library import load_suite

    suite = load_suite("paper50")
    g = evaluate(suite, INTUITIVE, trials=2, seed=3, allocator="greedy")
    i = evaluate(suite, INTUITIVE, trials=2, seed=3)
    assert g.completed.mean() > 0.5
    assert not np.array_equal(g.scores, i.scores)
    # the same trial alone equals the trial inside the batch (a policy changes no stream's identity)
    one = run_mission(suite.scenarios[7], INTUITIVE, seed=3, trial=1, allocator="greedy")
    assert one.score == g.scores[0, 1, 7]
