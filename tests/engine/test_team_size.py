"""Teams of any size (issue: the engine in phases, item 5): recipients beyond 64 robots, and the
grids that find who is near agreeing with a look at everyone."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.scenario import MAX_ROBOTS
from rescuebots.model.weights import load_weights
from tests.engine.test_behaviour import events

W = load_weights("intuitive")
N = 70  # beyond one 64-bit word of recipients


def line_of_robots(comm: dict, step_limit: int = 3000):
    """Robots 10 units apart on a line; the part by robot 0 needs 'grip', which only the last one has."""
    robots = [{"id": f"r{k}", "position": [10.0 + 10.0 * k, 25.0], "speed": 0.001 if 0 < k < N - 1 else 1.0,
               "capabilities": ["grip" if k == N - 1 else "push"], "capacity": 2.0, "detection_range": 5.0 if k == 0 else 0.0}
              for k in range(N)]
    d = {"name": "line", "world": {"width": 10.0 * N + 20.0, "height": 50.0}, "goal": {"position": [30.0, 40.0], "radius": 4.0},
         "robots": robots,
         "parts": [{"id": "p", "position": [12.0, 29.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "grip"}],
         "communication": comm, "limits": {"step_limit": step_limit}}
    return scenario_from_data(d, "line")


def test_the_team_cap_is_a_thousand_robots():
    assert MAX_ROBOTS >= 1000


def test_a_robot_beyond_the_64th_hears_the_call_bids_wins_and_delivers():
    res = run_mission(line_of_robots({"loss": 0.0}), W, trace=True)
    assert res.completed
    assert {int(e[2]) for e in events(res, K.EV_BID)} == {N - 1}
    assert [int(e[2]) for e in events(res, K.EV_CLAIM)] == [N - 1]
    assert int(events(res, K.EV_DELIVER)[0][2]) == N - 1


def test_within_a_range_a_call_reaches_the_neighbours_only_and_relayed_it_reaches_the_line():
    alone = run_mission(line_of_robots({"loss": 0.0, "range": 15.0}, step_limit=600), W, trace=True)
    assert not alone.completed
    calls = alone.counters["calls"]
    assert calls >= 1 and alone.counters["messages_sent"] == calls  # robot 1 only
    relayed = run_mission(line_of_robots({"loss": 0.0, "range": 15.0, "relay": True}), W, trace=True)
    assert relayed.completed and int(events(relayed, K.EV_DELIVER)[0][2]) == N - 1


def _recipients(pos: np.ndarray, state: np.ndarray, sender: int, rng: float, relay: bool) -> int:
    """How many robots a message reaches, by looking at every pair (the definition)."""
    ok = state != K.FAILED
    d = np.hypot(pos[:, 0][:, None] - pos[:, 0][None, :], pos[:, 1][:, None] - pos[:, 1][None, :]) <= rng
    if not relay:
        near = d[sender] & ok
        near[sender] = False
        return int(near.sum())
    reach = np.zeros(len(pos), dtype=bool)
    reach[sender] = True
    grown = True
    while grown:
        new = ok & ~reach & (d[:, reach].any(axis=1))
        grown = bool(new.any())
        reach |= new
    reach[sender] = False
    return int(reach.sum())


@pytest.mark.parametrize("relay", [False, True])
def test_the_addressing_grid_gives_the_recipients_a_look_at_everyone_gives(relay):
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from scaling import mission

    from rescuebots.model.io import to_data

    d = to_data(mission(100, 300))
    d["communication"] = {"loss": 0.0, "range": 25.0, "relay": relay}
    s = scenario_from_data(d, "scale-100")
    res = run_mission(s, W, seed=2, trace=True)
    tr = res.trace.robots
    expected = 0
    for kind in (K.EV_CALL, K.EV_BID, K.EV_CLAIM):
        for e in events(res, kind):
            t, sender = int(e[0]), int(e[2])
            expected += _recipients(tr[t, :, :2], tr[t, :, 3], sender, 25.0, relay)
    assert res.counters["messages_sent"] > 100
    assert res.counters["messages_sent"] == expected


def test_a_thousand_robots_and_two_thousand_parts_run_and_repeat():
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from scaling import mission

    s = mission(1000, 40)
    a = run_mission(s, W, seed=5)
    b = run_mission(s, W, seed=5)
    assert a.steps == 40 and a.to_dict() == b.to_dict()
    assert math.isfinite(a.score)
