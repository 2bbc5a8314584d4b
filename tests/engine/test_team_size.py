"""Teams of any size (issue: the engine in phases, item 5): recipients beyond 64 robots, and the
grids that find who is near agreeing with a look at everyone."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from numba import njit

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.engine.phases.common import MOVING
from rescuebots.engine.phases.navigation import bin_bodies, bodies_hit, crossing
from rescuebots.model.io import scenario_from_data
from rescuebots.model.scenario import MAX_ROBOTS
from rescuebots.model.weights import load_weights
from tests.helpers import events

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
    # pooled knowledge: map updates and delivery announcements leave no event in the trace, so the
    # recipients are counted from the calls, bids and claims alone
    d["communication"] = {"loss": 0.0, "range": 25.0, "relay": relay, "knowledge": "team"}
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


@njit
def _cells(m):
    """Cells of the obstacles', the parts', the addressing and the robots' (bodies) grid of mission state ``m``."""
    return m.c.onx * m.c.ony, m.c.pnx * m.c.pny, m.cm.grid[0] * m.cm.grid[1], m.c.rnx * m.c.rny


def test_the_grids_change_no_answer_a_look_at_everything_gives():
    """200 robots, 400 parts, 100 debris boxes, range 25: every grid is in use (obstacles, parts,
    addressing, robots' bodies); the same mission with every grid one cell is, step for step, the same."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from scaling import mission

    from rescuebots.engine.check import result_digest
    from rescuebots.engine.stepping import SteppedMission

    s = mission(200, 250)
    gridded = SteppedMission(s, W, seed=4, trace=True)
    assert min(_cells(gridded.state)) > 1
    flat = SteppedMission(s, W, seed=4, trace=True, grids=False)
    assert _cells(flat.state) == (1, 1, 1, 1)
    for m in (gridded, flat):
        while not m.done:
            m.step(50)
    a, b = gridded.result(), flat.result()
    assert a.counters["messages_sent"] > 100 and a.counters["conflicts_in_bound"] + a.counters["calls"] > 0
    assert result_digest(a) == result_digest(b)


@njit
def _bodies_hit(m, q: np.ndarray) -> np.ndarray:
    """``bodies_hit`` for each row [x0, y0, x1, y1, rad, me, own] of ``q`` in mission state ``m``, the
    bodies binned first as a phase that moves them bins them."""
    if m.c.rnx * m.c.rny > 1:
        bin_bodies(m.c, m.rb, m.pt)
    out = np.zeros(q.shape[0], dtype=np.bool_)
    for i in range(q.shape[0]):
        out[i] = bodies_hit(q[i, 0], q[i, 1], q[i, 2], q[i, 3], q[i, 4], int(q[i, 5]), int(q[i, 6]), m.c, m.rb, m.pt)
    return out


@njit
def _moving(m) -> np.ndarray:
    """The parts moving, and where: rows [part, x, y]."""
    rows = []
    for j in range(m.c.P):
        if m.pt.status[j] == MOVING:
            rows.append((float(j), m.pt.px[j], m.pt.py[j]))
    out = np.zeros((len(rows), 3))
    for i in range(len(rows)):
        out[i, 0], out[i, 1], out[i, 2] = rows[i]
    return out


def test_bodies_found_on_the_grid_are_those_a_look_at_every_robot_and_part_finds():
    """200 robots, parts being pushed: moves of a robot or a part beside each moving part and beside
    robots, asked of the robots' and the parts' bodies binned on the grid and of every body."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from scaling import mission

    from rescuebots.engine.stepping import SteppedMission
    from rescuebots.engine.state import without_grids

    gridded = SteppedMission(mission(200, 400), W, seed=4)
    gridded.step(150)
    moving = _moving(gridded.state)
    assert len(moving) >= 5, "parts are being pushed"
    flat = gridded.copy()
    without_grids(flat.state)
    assert _cells(gridded.state)[3] > 1 and _cells(flat.state)[3] == 1
    rng = np.random.default_rng(8)
    q = []
    for j, x, y in moving:
        for _ in range(40):
            a, d, ln = rng.uniform(0, 2 * math.pi), rng.uniform(0.0, 4.0), rng.uniform(0.0, 1.5)
            x0, y0 = x + d * math.cos(a), y + d * math.sin(a)
            b = rng.uniform(0, 2 * math.pi)
            me = int(rng.integers(-1, 200))
            own = int(j) if rng.random() < 0.3 else int(rng.integers(-1, 400))
            q.append([x0, y0, x0 + ln * math.cos(b), y0 + ln * math.sin(b), rng.uniform(0.3, 1.2), me, own])
    q = np.array(q)
    a, b = _bodies_hit(gridded.state, q), _bodies_hit(flat.state, q)
    assert 0.05 < a.mean() < 0.95, "the moves ask of near bodies, some met and some not"
    assert np.array_equal(a, b)


@njit
def _obstacle_cell(m):
    return m.c.ocell


@njit
def _crossings(m, q: np.ndarray) -> np.ndarray:
    """``crossing`` for each row [x0, y0, x1, y1, rad, rng] of ``q`` in mission state ``m``."""
    out = np.empty(q.shape[0])
    for i in range(q.shape[0]):
        out[i] = crossing(q[i, 0], q[i, 1], q[i, 2], q[i, 3], q[i, 4], q[i, 5], m.c, m.dyn)
    return out


def test_obstacles_in_the_way_counted_on_the_grid_are_those_a_look_at_everything_counts():
    """The cost's b term (obstacles within range on the line to a part), with the obstacles' grid
    and without, and by the definition, for lines and ranges that cross many cells."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from scaling import mission

    from rescuebots.engine.stepping import SteppedMission
    from rescuebots.model.geometry import pack_obstacles, point_obstacle_distance, segment_obstacle_distance

    s = mission(200, 10)
    gridded = SteppedMission(s, W, seed=1)
    flat = SteppedMission(s, W, seed=1, grids=False)
    assert _cells(gridded.state)[0] > 1
    obs = pack_obstacles(s)
    side = s.world.width
    g = np.random.default_rng(3)
    q = np.column_stack([g.uniform(0, side, (400, 4)), g.uniform(0.3, 4.0, 400), g.uniform(5.0, 120.0, 400)])
    # lines that start next to a box, so that most of them meet some
    for i in range(0, 400, 2):
        k = g.integers(len(obs))
        q[i, 0], q[i, 1] = obs[k, 1] - 2.0, obs[k, 2] - 2.0
        q[i, 2], q[i, 3] = obs[k, 3] + g.uniform(0, 60), obs[k, 4] + g.uniform(0, 60)
    hits = [[k for k, ob in enumerate(obs) if point_obstacle_distance(x0, y0, ob) <= rng
             and segment_obstacle_distance(x0, y0, x1, y1, ob) < rad] for x0, y0, x1, y1, rad, rng in q]
    expected = np.array([float(len(h)) for h in hits])
    # boxes binned in more than one cell must be counted once
    cell = _obstacle_cell(gridded.state)
    spans = {k for k, ob in enumerate(obs) if int(ob[1] / cell) != int(ob[3] / cell) or int(ob[2] / cell) != int(ob[4] / cell)}
    assert (expected > 0).sum() > 100 and sum(1 for h in hits if spans & set(h)) >= 5
    assert np.array_equal(_crossings(gridded.state, q), expected)
    assert np.array_equal(_crossings(flat.state, q), expected)
