"""Faults (MODEL.md 3, ours): exactly ``count`` robots fail, and the three kinds do what they say:
a stopped robot stops, a mute one sends nothing but keeps working, a halved one moves half as much."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.kernel import EV_FAIL
from rescuebots.errors import RescueError
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite
from tests.helpers import base_data

W = load_weights("intuitive")


def _with_faults(s, **faults):
    return s.model_copy(update={"faults": s.faults.model_copy(update=faults)})


def test_exactly_count_robots_fail_each_once_inside_the_window():
    s = load_suite("paper50").scenarios[3]
    n = len(s.robots)
    for k in (0, 1, n // 2, n):
        f = _with_faults(s, count=k, window=[5, 60], duration=None)
        res = run_mission(f, W, seed=9, trial=2, trace=True)
        fails = [e for e in res.trace.events if int(e[1]) == EV_FAIL]
        assert len(fails) == k and len({int(e[2]) for e in fails}) == k
        assert all(5 <= e[0] <= 60 for e in fails)


def test_count_zero_and_the_kind_leave_a_mission_without_failures_unchanged():
    suite = load_suite("smoke").scenarios
    plain = evaluate(suite, W, trials=3, seed=4)
    for kind in ("stop", "mute", "halve"):
        ev = evaluate([_with_faults(s, count=0, kind=kind) for s in suite], W, trials=3, seed=4)
        assert np.array_equal(ev.scores, plain.scores) and np.array_equal(ev.counters, plain.counters), kind


def test_a_mute_team_sends_nothing_and_still_works():
    suite = load_suite("smoke").scenarios
    mute = [_with_faults(s, count=len(s.robots), kind="mute", window=[1, 1]) for s in suite]
    ev = evaluate(mute, W, trials=2, seed=4)
    from rescuebots.engine.kernel import COUNTER_NAMES, MESSAGE_COUNTERS

    sent = sum(ev.counters[..., COUNTER_NAMES.index(k)] for k in MESSAGE_COUNTERS)
    assert sent.sum() == 0
    assert ev.completed.sum() > 0  # robots keep searching and pushing what they can alone
    talk = evaluate(suite, W, trials=2, seed=4)
    assert sum(talk.counters[..., COUNTER_NAMES.index(k)] for k in MESSAGE_COUNTERS).sum() > 0


def test_a_halved_robot_cannot_move_a_part_it_moved_before():
    # one pusher of capacity 2 and a part of weight 1.5: it moves it alone, until its capacity halves to 1
    s = scenario_from_data(base_data(limits={"step_limit": 400}), "t")
    s = s.model_copy(update={"parts": [s.parts[0].model_copy(update={"weight": 1.5})]})
    assert run_mission(s, W, seed=1).completed
    weak = run_mission(_with_faults(s, count=1, kind="halve", window=[1, 1]), W, seed=1)
    assert not weak.completed
    back = run_mission(_with_faults(s, count=1, kind="halve", window=[1, 1], duration=50), W, seed=1)
    assert back.completed and back.steps > run_mission(s, W, seed=1).steps  # capacity restored after 50 steps


def test_a_stopped_robot_stops_for_good():
    s = scenario_from_data(base_data(limits={"step_limit": 400}), "t")
    res = run_mission(_with_faults(s, count=1, kind="stop", window=[2, 2]), W, seed=1, trace=True)
    assert not res.completed
    assert np.all(res.trace.robots[3:, 0, :2] == res.trace.robots[3, 0, :2])


@pytest.mark.parametrize("faults,said", [({"count": 2}, "at most the team"), ({"count": 1, "probability": 0.5}, "either probability or count"),
                                         ({"kind": "explode"}, "faults.kind")])
def test_bad_faults_are_refused_with_one_line_naming_the_field(faults, said):
    with pytest.raises(RescueError) as e:
        scenario_from_data(base_data(faults=faults), "f.yaml")
    assert said in str(e.value) and "faults" in str(e.value) and "\n" not in str(e.value)
