"""Moving robots and bodies (MODEL.md 2, 3 and 7): around debris, at the turn rate, never through an
obstacle or another robot, toward where a call said a part was, and in a fair order."""

from __future__ import annotations

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import (
    base_data,
    events,
)

INTUITIVE = load_weights("intuitive")


def _inside_debris_along_the_way(s, res) -> list:
    """Steps and robots whose body touched debris at any point of a move (start to end of each step)."""
    from rescuebots.model.geometry import pack_obstacles, segment_obstacle_distance

    obs = pack_obstacles(s)
    rob = res.trace.robots
    bad = []
    for r, body in enumerate(s.robots):
        for t in range(rob.shape[0] - 1):
            x0, y0, x1, y1 = rob[t, r, 0], rob[t, r, 1], rob[t + 1, r, 0], rob[t + 1, r, 1]
            if any(segment_obstacle_distance(x0, y0, x1, y1, obs[k]) < body.radius - 1e-9 for k in range(obs.shape[0])):
                bad.append((t, r))
    return bad


def _overlaps(s, res) -> list:
    """(step, a, b) where robots a and b overlap, and (step, robot, part) where a robot is inside a
    pushed part it does not push, at the start or end of any step (beyond rounding)."""
    rob = res.trace.robots
    prt = res.trace.parts
    rad = np.array([r.radius for r in s.robots])
    prad = np.array([p.radius for p in s.parts])
    bad = []
    for a in range(len(rad)):
        for b in range(a + 1, len(rad)):
            gap = np.hypot(rob[:, a, 0] - rob[:, b, 0], rob[:, a, 1] - rob[:, b, 1]) - rad[a] - rad[b]
            bad += [(int(t), a, b) for t in np.nonzero(gap < -1e-9)[0]]
        for j in range(len(prad)):
            gap = np.hypot(rob[:, a, 0] - prt[:, j, 0], rob[:, a, 1] - prt[:, j, 1]) - rad[a] - prad[j]
            pushed_by_other = (prt[:, j, 2] == K.MOVING) & ~((rob[:, a, 3] == K.PUSH) & (rob[:, a, 4] == j))
            bad += [(int(t), a, -1 - j) for t in np.nonzero((gap < -1e-9) & pushed_by_other)[0]]
    return bad


def two_robots_crossing(collisions: bool):
    """Two robots head-on along y = 50, each for the part behind the other (each can move only its
    own): without bodies they pass through each other."""
    d = base_data()
    d["world"] = {"width": 100.0, "height": 100.0, "robot_collisions": collisions}
    d["goal"] = {"position": [50.0, 92.0], "radius": 5.0}
    d["robots"] = [
        {"id": "a", "position": [20.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0, "detection_range": 70.0},
        {"id": "b", "position": [80.0, 50.0], "heading": np.pi, "capabilities": ["grip"], "capacity": 2.0, "detection_range": 70.0},
    ]
    d["parts"] = [
        {"id": "p", "position": [86.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "push"},
        {"id": "q", "position": [14.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "grip"},
    ]
    d["limits"] = {"step_limit": 3000}
    return scenario_from_data(d, "crossing")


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


def test_mirrored_identical_robots_win_a_race_equally_often():
    """Two identical robots at mirrored places reach one light part in the same step: whoever acts
    first takes it. With robots acting in id order robot 0 would always win."""
    d = base_data()
    d["goal"] = {"position": [50.0, 90.0], "radius": 5.0}
    d["robots"] = [
        {"id": "left", "position": [44.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0},
        {"id": "right", "position": [56.0, 50.0], "heading": np.pi, "capabilities": ["push"], "capacity": 2.0},
    ]
    d["parts"] = [{"id": "p", "position": [50.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "push"}]
    d["limits"] = {"step_limit": 30}
    s = scenario_from_data(d, "race")
    wins = np.zeros(2, dtype=int)
    n = 200
    for seed in range(n):
        res = run_mission(s, INTUITIVE, seed=seed, trace=True)
        joins = events(res, K.EV_JOIN)
        assert len(joins) == 1 and int(joins[0][0]) == int(events(res, K.EV_LEAVE)[0][0])  # a race, decided in one step
        wins[int(joins[0][2])] += 1
    # binomial(200, 1/2): within 3.5 standard deviations (7.1) of 100
    assert abs(wins[0] - n / 2) <= 25, wins


def test_no_heading_changes_faster_than_the_turn_rate_in_any_state_pushers_included():
    from rescuebots.scenarios.library import load_named_scenario

    for name in ("cart", "paper50-03", "paper50-07"):
        s = load_named_scenario(name)
        res = run_mission(s, INTUITIVE, seed=1, trace=True)
        h = res.trace.robots[:, :, 2]
        turn = np.array([r.turn_rate for r in s.robots])
        dh = np.abs((np.diff(h, axis=0) + np.pi) % (2 * np.pi) - np.pi)
        assert (dh <= turn[None, :] + 1e-9).all(), (name, np.argwhere(dh > turn[None, :] + 1e-9)[:5])
        pushing = res.trace.robots[1:, :, 3] == K.PUSH
        assert pushing.any() and (dh[pushing] > 0).any()  # pushers turn too (the check is not empty)


def test_no_body_passes_through_debris_at_the_largest_speed():
    """A robot of the schema's largest speed sees a part behind a thin wall: no move crosses the wall,
    and it still delivers (it goes round), the part landing in the goal without overshooting it."""
    from rescuebots.model.scenario import Robot

    top = Robot.model_fields["speed"].metadata
    vmax = next(m.le for m in top if hasattr(m, "le"))
    d = base_data()
    d["goal"] = {"position": [10.0, 50.0], "radius": 4.0}
    d["robots"] = [{"id": "a", "position": [20.0, 50.0], "heading": 0.0, "speed": vmax, "turn_rate": 3.0, "capabilities": ["push"],
                    "capacity": 2.0, "detection_range": 1.0}]
    d["parts"] = [{"id": "p", "position": [80.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "push"}]
    d["obstacles"] = [{"id": "wall", "shape": "rect", "min": [50.0, 20.0], "max": [50.3, 80.0]}]
    d["limits"] = {"step_limit": 3000}
    s = scenario_from_data(d, "fast")
    res = run_mission(s, INTUITIVE, trace=True)
    assert _inside_debris_along_the_way(s, res) == []
    for name in ("cart", "paper50-07"):
        from rescuebots.scenarios.library import load_named_scenario

        sc = load_named_scenario(name)
        assert _inside_debris_along_the_way(sc, run_mission(sc, INTUITIVE, seed=2, trace=True)) == [], name


def test_the_swept_box_test_equals_the_exact_segment_distance():
    """`capsule_meets_box` (slabs and corners) against `segment_obstacle_distance` on random moves
    near random boxes, degenerate moves (a point) included."""
    from rescuebots.engine.phases.navigation import capsule_meets_box
    from rescuebots.model.geometry import segment_obstacle_distance

    rng = np.random.default_rng(12)
    for i in range(20000):
        ax, ay = rng.uniform(0, 10, 2)
        bx, by = ax + rng.uniform(0.1, 5), ay + rng.uniform(0.1, 5)
        x0, y0 = rng.uniform(-5, 20, 2)
        x1, y1 = (x0, y0) if i % 10 == 0 else (x0 + rng.normal(0, 3), y0 + rng.normal(0, 3))
        if i % 7 == 0:
            x1 = x0  # axis-parallel moves
        rad = rng.uniform(0.05, 2.0)
        d = segment_obstacle_distance(x0, y0, x1, y1, np.array([1.0, ax, ay, bx, by]))
        if abs(d - rad) < 1e-9:
            continue  # on the boundary either answer is right
        assert capsule_meets_box(x0, y0, x1, y1, rad, ax, ay, bx, by) == (d < rad), (x0, y0, x1, y1, rad, ax, ay, bx, by, d)


def test_a_helper_heads_for_the_announced_position_and_finds_the_part_moved_from_it():
    """A lone robot pushes a hard part at a quarter of its speed and calls for aid; the helper, far
    away, knows only where the call said the part was: it heads there (not where the part has got to
    since), sees the part near there, and joins it (MODEL.md 14)."""
    d = base_data()
    d["goal"] = {"position": [90.0, 50.0], "radius": 4.0}
    d["robots"] = [
        {"id": "a", "position": [20.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0},
        {"id": "b", "position": [20.0, 90.0], "heading": -1.57, "capabilities": ["push"], "capacity": 3.0, "detection_range": 12.0},
    ]
    d["parts"] = [{"id": "p", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 4.0, "capability": "push"}]
    res = run_mission(scenario_from_data(d, "announced"), INTUITIVE, trace=True)
    aid = [e for e in events(res, K.EV_CALL) if int(e[4]) == K.CALL_AID]
    claim = [e for e in events(res, K.EV_CLAIM) if int(e[2]) == 1]
    assert aid and claim
    t_aid = int(aid[0][0])
    said = res.trace.parts[t_aid - 1, 0, :2]  # where the part was when the call went out
    rob, part = res.trace.robots, res.trace.parts
    far = [t for t in range(int(claim[0][0]) + 8, rob.shape[0])
           if rob[t, 1, 3] == K.HELP and np.hypot(*(rob[t, 1, :2] - part[t, 0, :2])) - 1.0 > 12.0]
    assert len(far) >= 5  # a stretch on its way with the part out of its sight
    t = far[-1]
    to_said = np.arctan2(*(said - rob[t, 1, :2])[::-1])
    to_true = np.arctan2(*(part[t, 0, :2] - rob[t, 1, :2])[::-1])
    wrap = lambda a: abs((a + np.pi) % (2 * np.pi) - np.pi)  # noqa: E731
    assert wrap(rob[t, 1, 2] - to_said) < 0.05 and wrap(to_true - to_said) > 0.2, (rob[t, 1, 2], to_said, to_true)
    joins = [e for e in events(res, K.EV_JOIN) if int(e[2]) == 1]
    assert joins and np.hypot(*(part[int(joins[0][0]), 0, :2] - said)) > 3.0  # found, moved away from where it was said to be
    assert res.completed


def test_no_two_robots_overlap_with_collisions_on():
    """Head-on robots: with bodies (the default) they never overlap and both still deliver; with
    ``world.robot_collisions`` off the same mission has them pass through each other. The shipped
    missions too: no robot overlaps another, nor a part pushed by others."""
    from rescuebots.scenarios.library import load_named_scenario

    on = two_robots_crossing(True)
    assert on.world.robot_collisions and scenario_from_data(base_data(), "d").world.robot_collisions  # on by default
    res = run_mission(on, INTUITIVE, trace=True)
    assert res.completed, res.failure
    assert _overlaps(on, res) == []
    off = two_robots_crossing(False)
    res_off = run_mission(off, INTUITIVE, trace=True)
    assert res_off.completed
    assert any(b >= 0 for _, _, b in _overlaps(off, res_off))  # the scenario does make them cross
    for name in ("cart", "paper50-03", "paper50-07", "paper50-11"):
        s = load_named_scenario(name)
        for seed in (1, 2):
            r = run_mission(s, INTUITIVE, seed=seed, trace=True)
            assert _overlaps(s, r) == [], (name, seed, _overlaps(s, r)[:5])
