"""The scenario format: validation errors name the file, the field path and the problem."""

from __future__ import annotations

import json

import pytest

from rescuebots.errors import RescueError
from rescuebots.model.io import dump_scenario, load_scenario, parse_text, scenario_from_data, scenario_schema
from tests.helpers import base_data


def refused(data, source="bad.yaml"):
    with pytest.raises(RescueError) as e:
        scenario_from_data(data, source)
    msg = str(e.value)
    assert "\n" not in msg
    assert msg.startswith(source + ": ")
    return msg


def test_minimal_scenario_gets_documented_defaults():
    s = scenario_from_data(base_data(), "x")
    assert s.limits.step_limit == 5000 and s.limits.penalty == 50000
    assert s.communication.loss == 0.0 and s.communication.range is None
    assert s.world.width == 100 and s.robots[0].cost == 1.0  # one capability: cost 1
    assert s.limits.difficulty_threshold == 0.5


def test_unknown_key_is_refused():
    d = base_data()
    d["robots"][0]["colour"] = "red"
    assert "robots[0].colour: unknown key" in refused(d)


def test_nan_and_infinity_are_refused():
    d = base_data()
    d["robots"][0]["capacity"] = float("nan")
    assert "robots[0].capacity: must be a finite number" in refused(d)
    d = base_data()
    d["parts"][0]["weight"] = float("inf")
    assert "parts[0].weight" in refused(d)


def test_wrong_type_is_refused():
    d = base_data()
    d["robots"][0]["capacity"] = "2"
    assert "robots[0].capacity: input should be a valid number" in refused(d)
    d = base_data()
    d["robots"][0]["capabilities"] = "push"
    assert "robots[0].capabilities" in refused(d)


def test_out_of_range_value_is_refused():
    d = base_data()
    d["robots"][0]["capacity"] = -1.0
    assert "robots[0].capacity: input should be greater than 0" in refused(d)


def test_duplicate_ids_are_refused():
    d = base_data()
    d["robots"].append(dict(d["robots"][0], position=[25.0, 40.0]))
    assert "robots[1].id: duplicate id 'a'" in refused(d)


def test_edge_to_unknown_part_is_refused():
    assert "edges[0][1]: unknown part 'nope'" in refused(base_data(edges=[["p", "nope"]]))


def test_robot_or_part_outside_the_world_is_refused():
    d = base_data()
    d["robots"][0]["position"] = [100.0, 50.0]
    assert "robots[0].position: robot 'a'" in refused(d) and "outside the world" in refused(d)
    d = base_data()
    d["parts"][0]["position"] = [30.0, -3.0]
    assert "parts[0].position" in refused(d)


def test_body_inside_an_obstacle_is_refused():
    d = base_data(obstacles=[{"id": "slab", "shape": "rect", "min": [28.0, 45.0], "max": [32.0, 55.0]}])
    assert "parts[0].position: part 'p'" in refused(d) and "overlaps static obstacle 'slab'" in refused(d)
    d = base_data(obstacles=[{"id": "rock", "shape": "circle", "position": [20.0, 52.0], "radius": 2.0}])
    assert "robots[0].position" in refused(d)


def test_a_moving_obstacle_that_starts_on_a_robot_or_a_part_is_refused():
    dog = {"id": "dog", "position": [21.0, 50.0], "radius": 1.5, "speed": 0.5, "heading": 0.0, "motion": "bounce"}
    msg = refused(base_data(dynamic_obstacles=[dog]))
    assert "dynamic_obstacles[0].position: moving obstacle 'dog'" in msg and "overlaps robot 'a' at the start" in msg
    msg = refused(base_data(dynamic_obstacles=[dict(dog, position=[31.0, 51.0])]))
    assert "overlaps part 'p' at the start" in msg
    scenario_from_data(base_data(dynamic_obstacles=[dict(dog, position=[50.0, 20.0])]), "test")  # clear of both: accepted


def test_overlapping_bodies_are_refused_and_touching_ones_accepted():
    """Robots and parts are discs that never overlap (MODEL.md 2): closer than the sum of the radii,
    as the engine's body test has it; touching is allowed."""
    d = base_data()
    d["robots"].append(dict(d["robots"][0], id="b", position=[20.6, 50.0]))
    msg = refused(d)
    assert "robots[1].position: robot 'b' at [20.6, 50] overlaps robot 'a'" in msg and "at least 1 apart" in msg
    d["robots"][1]["position"] = [21.0, 50.0]  # touching: 1.0 apart, radii 0.5 + 0.5
    scenario_from_data(d, "test")
    d = base_data()
    d["robots"][0]["position"] = [29.0, 50.0]  # a robot standing on the part
    assert "parts[0].position: part 'p' at [30, 50] overlaps robot 'a'" in refused(d)
    d = base_data()
    d["parts"].append(dict(d["parts"][0], id="q", position=[31.5, 50.0]))  # two parts never overlap, lying or pushed
    assert "parts[1].position: part 'q' at [31.5, 50] overlaps part 'p'" in refused(d)


def test_overlapping_robots_are_accepted_only_when_robots_pass_through_one_another():
    d = base_data(world={"robot_collisions": False})
    d["robots"].append(dict(d["robots"][0], id="b", position=[20.2, 50.0]))
    scenario_from_data(d, "test")  # the idealised run: robots are not bodies to one another
    d["robots"][1]["position"] = [29.5, 50.0]
    assert "parts[0].position: part 'p'" in refused(d) and "overlaps robot 'b'" in refused(d)  # still never on a part


def test_overlaps_among_thousands_of_bodies_are_found_fast():
    import time

    d = base_data(world={"width": 1000.0, "height": 1000.0}, goal={"position": [500.0, 500.0], "radius": 5.0},
                  protocol={"nav_cell": 10.0})
    d["robots"] = [dict(d["robots"][0], id=f"r{i}", position=[5.0 + 2.0 * (i % 400), 5.0 + 2.0 * (i // 400)]) for i in range(500)]
    d["parts"] = [dict(d["parts"][0], id=f"p{i}", position=[5.0 + 2.5 * (i % 390), 20.0 + 2.5 * (i // 390)]) for i in range(2000)]
    t0 = time.perf_counter()
    scenario_from_data(d, "test")  # 2500 bodies, touching none
    d["parts"][1999]["position"] = [105.4, 32.5]  # 0.4 from part p1990 (row 5, column 40)
    msg = refused(d)
    assert "parts[1999].position: part 'p1999' at [105.4, 32.5] overlaps part 'p1990'" in msg, msg
    assert time.perf_counter() - t0 < 10.0


def test_a_penalty_below_the_step_limit_is_refused():
    msg = refused(base_data(limits={"step_limit": 5000, "penalty": 4999}))
    assert "limits.penalty: penalty 4999 is below step_limit 5000" in msg and "at least 5000" in msg
    s = scenario_from_data(base_data(limits={"step_limit": 300, "penalty": 300}), "test")  # equal: a failure never scores better
    assert s.limits.penalty == s.limits.step_limit


def test_a_goal_smaller_than_a_part_is_refused():
    d = base_data(goal={"position": [80.0, 50.0], "radius": 0.05})
    d["parts"].append(dict(d["parts"][0], id="big", position=[40.0, 50.0], radius=1.5))
    msg = refused(d)
    assert "goal.radius: goal radius 0.05 is smaller than part 'big' (radius 1.5)" in msg and "at least 1.5" in msg
    d["goal"]["radius"] = 1.5  # the largest part fits exactly
    scenario_from_data(d, "test")


#: A robot 2.3 units from a lone debris circle, its navigation cell in the debris' inflated margin
#: (inflation: the largest body radius 1 plus half a cell), and a part likewise 2.3 from another.
MARGIN = {
    "obstacles": [{"id": "rock", "shape": "circle", "position": [16.74, 46.74], "radius": 5.0},
                  {"id": "stone", "shape": "circle", "position": [51.45, 31.45], "radius": 4.0}],
    "robots": [{"id": "a", "position": [21.9, 51.9], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0}],
    "parts": [{"id": "p", "position": [55.9, 35.9], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"}],
}


def test_a_body_in_the_inflated_margin_of_debris_backs_out_as_in_the_engine():
    """MODEL.md 2: a body standing in the inflated margin of debris treats its own cell as free and
    backs out; validation follows the engine's rule (a blocked own cell with a neighbour that reaches
    the goal), and the scenario it accepts runs to completion."""
    from rescuebots.engine.api import run_mission
    from rescuebots.model.geometry import point_obstacle_distance, pack_obstacles
    from rescuebots.model.grid import blocked_grid, cell_of, unreachable
    from rescuebots.model.weights import load_weights

    s = scenario_from_data(base_data(**MARGIN), "margin")
    obs = pack_obstacles(s)
    assert abs(point_obstacle_distance(21.9, 51.9, obs[0]) - 2.3) < 0.01 and abs(point_obstacle_distance(55.9, 35.9, obs[1]) - 2.3) < 0.01
    blocked = blocked_grid(obs, 100.0, 100.0, 2.0, 1.0 + 1.0)
    for body in (s.robots[0], s.parts[0]):  # each stands in a blocked cell
        assert blocked.reshape(-1)[cell_of(*body.position, 2.0, *blocked.shape)]
    assert unreachable(s) is None
    assert unreachable(s, back_out=False) == ("robots", 0)  # the old rule refused it
    alone = scenario_from_data(base_data(**dict(MARGIN, robots=[dict(MARGIN["robots"][0], position=[30.0, 70.0])])), "part")
    assert unreachable(alone, back_out=False) == ("parts", 0) and unreachable(alone) is None
    res = run_mission(s, load_weights("intuitive"), seed=1)
    assert res.completed and res.steps < 1000


def test_a_body_in_the_margin_of_debris_that_walls_it_in_is_still_refused():
    walls = [{"id": "w1", "shape": "rect", "min": [60.0, 60.0], "max": [61.0, 70.0]},
             {"id": "w2", "shape": "rect", "min": [69.0, 60.0], "max": [70.0, 70.0]},
             {"id": "w3", "shape": "rect", "min": [60.0, 69.0], "max": [70.0, 70.0]},
             {"id": "w4", "shape": "rect", "min": [60.0, 60.0], "max": [70.0, 61.0]}]
    d = base_data(obstacles=walls)
    d["robots"].append(dict(d["robots"][0], id="b", position=[61.8, 65.0]))  # 0.8 from the inner face: in the margin, walled in
    assert "robots[1].position: robot 'b' cannot reach the goal" in refused(d)


def test_capability_no_robot_has_is_refused():
    d = base_data()
    d["parts"][0]["capability"] = "grip"
    assert "parts[0].capability: no robot has capability 'grip'" in refused(d)


def test_part_heavier_than_all_capable_robots_is_refused():
    d = base_data()
    d["parts"][0]["weight"] = 2.5
    assert "parts[0].weight: weight 2.5 exceeds the capacity" in refused(d)


def test_bad_obstacle_shape_and_rect_corners():
    assert "obstacles[0]: shape must be" in refused(base_data(obstacles=[{"id": "o", "shape": "hex", "position": [5.0, 5.0], "radius": 1.0}]))
    assert "obstacles[0]: min must be below" in refused(base_data(obstacles=[{"id": "o", "shape": "rect", "min": [9.0, 9.0], "max": [5.0, 5.0]}]))


def test_duplicate_yaml_and_json_keys_are_refused():
    with pytest.raises(RescueError, match="x.yaml: duplicate key 'name' at line 2"):
        parse_text("name: a\nname: b\n", "x.yaml")
    with pytest.raises(RescueError, match="x.json: duplicate key 'name'"):
        parse_text('{"name": "a", "name": "b"}', "x.json")
    with pytest.raises(RescueError, match="x.json: NaN is not a number"):
        parse_text('{"a": NaN}', "x.json")


def test_syntax_errors_are_one_line(tmp_path):
    f = tmp_path / "broken.yaml"
    f.write_text("name: [unclosed\n")
    with pytest.raises(RescueError) as e:
        load_scenario(f)
    assert str(e.value).startswith(str(f) + ": not valid YAML") and "\n" not in str(e.value)
    with pytest.raises(RescueError, match="no such file"):
        load_scenario(tmp_path / "missing.yaml")


def test_hand_written_scenario_round_trips_through_yaml_and_json(tmp_path):
    text = """
name: hand-written
description: a scenario written by hand
world: {width: 60, height: 40}
goal: {position: [30, 20], radius: 4}
obstacles:
  - {id: rock, shape: circle, position: [10, 30], radius: 3}
  - {id: wall, shape: rect, min: [40, 5], max: [42, 25]}
dynamic_obstacles:
  - {id: dog, position: [50, 30], radius: 1, speed: 0.4, heading: 1.0, motion: random_walk, turn_sd: 0.2}
robots:
  - {id: r1, position: [5, 5], capabilities: [push, grip], capacity: 2.5, detection_range: 8}
  - {id: r2, position: [55, 35], heading: 3.1, speed: 1.2, turn_rate: 0.4, radius: 0.6, capabilities: [lift], capacity: 4, operating_cost: 2.5}
parts:
  - {id: wheel, position: [15, 10], radius: 1.2, weight: 2, effort: 1.5, capability: push}
  - {id: shaft, position: [50, 12], weight: 3.5, capability: lift}
edges: [[wheel, shaft]]
priority: 2.0
communication: {loss: 0.05, range: 30, relay: true}
limits: {step_limit: 3000, penalty: 40000, difficulty_threshold: 0.4}
faults: {probability: 0.1, window: [10, 200], duration: 50}
"""
    src = tmp_path / "hand.yaml"
    src.write_text(text)
    s = load_scenario(src)
    for suffix in (".yaml", ".json"):
        out = tmp_path / f"copy{suffix}"
        out.write_text(dump_scenario(s, "json" if suffix == ".json" else "yaml"))
        back = load_scenario(out)
        assert back == s
        assert dump_scenario(back, "yaml") == dump_scenario(s, "yaml")
    assert s.robots[0].cost == 2.0 and s.robots[1].cost == 2.5
    assert s.communication.relay and s.faults.duration == 50


def test_schema_is_exported():
    schema = scenario_schema()
    json.dumps(schema)
    assert schema["title"] == "rescuebots scenario"
    assert {"robots", "parts", "goal"} <= set(schema["required"])
    assert "Robot" in schema["$defs"]
