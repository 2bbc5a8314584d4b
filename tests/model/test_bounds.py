"""Whatever validates, runs; whatever cannot run is refused by validation.

Every bound of the scenario schema is found by walking the exported JSON Schema (so a bound added
later is tested too): a file one step beyond it is refused, with one line naming the field, by
``scenarios validate`` and by ``run``. The bounds that span fields (grid cells, capabilities, the
goal and reachability) have hand-made files of their own.
"""

from __future__ import annotations

import json

import pytest

from rescuebots.cli.main import main
from rescuebots.errors import RescueError
from rescuebots.model.io import scenario_from_data
from rescuebots.model.scenario import MAX_CAPABILITIES
from reliability.attacks import beyond, bounds, full_data
from tests.helpers import base_data


CASES = [(p, kw, lim, kind) for p, kw, lim, kind in bounds()]


def test_the_walk_finds_the_bounds_the_engine_needs():
    found = {(p, kw) for p, kw, _, _ in CASES}
    for need in [(("limits", "penalty"), "maximum"), (("limits", "step_limit"), "maximum"), (("protocol", "recall_interval"), "maximum"),
                 (("protocol", "aid_interval"), "maximum"), (("faults", "window", 0), "maximum"), (("faults", "duration"), "maximum"),
                 (("robots",), "maxItems"), (("parts",), "maxItems"), (("robots", 0, "capabilities"), "maxItems"),
                 (("protocol", "nav_cell"), "maximum"), (("dynamic_obstacles", 0, "speed"), "maximum")]:
        assert need in found, need
    assert len(CASES) > 60


@pytest.mark.parametrize("path,kw,limit,kind", CASES, ids=[f"{'.'.join(map(str, p))}:{kw}" for p, kw, _, _ in CASES])
def test_one_step_beyond_every_bound_is_refused(tmp_path, capsys, path, kw, limit, kind):
    d = full_data()
    if not beyond(d, path, kw, limit, kind):
        pytest.skip(reason=f"no place for {'.'.join(map(str, path))} in the test scenario")
    f = tmp_path / "beyond.json"
    f.write_text(json.dumps(d))
    with pytest.raises(RescueError) as e:
        scenario_from_data(json.loads(f.read_text()), str(f))
    assert e.value.field and e.value.field.split(".")[0].split("[")[0] == path[0], (e.value.field, path)
    for argv in (["scenarios", "validate", str(f)], ["run", str(f)]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and str(f) in err and "Traceback" not in err


def test_the_test_scenario_itself_is_valid_and_runs(capsys):
    s = scenario_from_data(full_data(), "full")
    assert len(s.parts) == 2
    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights

    assert run_mission(s, load_weights("intuitive"), seed=1).steps > 0


HAND_MADE = {
    "too many navigation cells": ({"world": {"width": 10000.0, "height": 10000.0}, "protocol": {"nav_cell": 4.0}}, "protocol.nav_cell"),
    "fields too large for the parts": ({"world": {"width": 4000.0, "height": 4000.0}, "protocol": {"nav_cell": 2.0}}, "protocol.nav_cell"),
    "too many exploration cells": ({"world": {"width": 10000.0, "height": 10000.0}, "protocol": {"nav_cell": 10.0, "explore_cell": 5.0}},
                                   "protocol.explore_cell"),
    "goal inside debris": ({"obstacles": [{"id": "o", "shape": "rect", "min": [75.0, 45.0], "max": [90.0, 55.0]}]}, "goal.position"),
    "part walled in": ({"obstacles": [{"id": "w1", "shape": "rect", "min": [26.0, 40.0], "max": [27.0, 60.0]},
                                      {"id": "w2", "shape": "rect", "min": [33.0, 40.0], "max": [34.0, 60.0]},
                                      {"id": "w3", "shape": "rect", "min": [26.0, 59.0], "max": [34.0, 60.0]},
                                      {"id": "w4", "shape": "rect", "min": [26.0, 40.0], "max": [34.0, 41.0]}]}, "parts[0].position"),
    "goal too small to enter between debris": ({"goal": {"position": [80.0, 50.0], "radius": 0.3},
                                                "parts": [{"id": "p", "position": [30.0, 50.0], "radius": 0.3, "weight": 1.0,
                                                           "capability": "push"}],
                                                "obstacles": [{"id": "a", "shape": "rect", "min": [76.0, 40.0], "max": [79.6, 60.0]},
                                                              {"id": "b", "shape": "rect", "min": [80.4, 40.0], "max": [84.0, 60.0]}]},
                                               "robots[0].position"),
    "goal smaller than a part": ({"goal": {"position": [80.0, 50.0], "radius": 0.05}}, "goal.radius"),
    "penalty below the step limit": ({"limits": {"penalty": 4000}}, "limits.penalty"),
    "robots overlapping": ({"robots": [{"id": "a", "position": [20.0, 50.0], "capabilities": ["push"], "capacity": 2.0},
                                       {"id": "b", "position": [20.5, 50.3], "capabilities": ["push"], "capacity": 2.0}]},
                           "robots[1].position"),
    "a robot on a part": ({"robots": [{"id": "a", "position": [30.5, 50.5], "capabilities": ["push"], "capacity": 2.0}]},
                          "parts[0].position"),
}


@pytest.mark.parametrize("name", sorted(HAND_MADE))
def test_bounds_across_fields_and_unsolvable_scenarios_are_refused(tmp_path, capsys, name):
    over, field = HAND_MADE[name]
    d = base_data(**over)
    if name == "fields too large for the parts":
        d["parts"] = [dict(d["parts"][0], id=f"p{i}", position=[30.0 + i % 10, 20.0 + 3 * (i // 10)]) for i in range(30)]
        d["robots"][0]["capacity"] = 2.0
    f = tmp_path / "s.yaml"
    f.write_text(json.dumps(d))
    with pytest.raises(RescueError) as e:
        scenario_from_data(d, str(f))
    assert e.value.field == field, (e.value.field, str(e.value))
    assert main(["scenarios", "validate", str(f)]) == 2
    assert main(["run", str(f)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err


def test_distinct_capabilities_over_the_team_and_over_a_suite_are_bounded(tmp_path, capsys):
    d = base_data()
    d["robots"] = [dict(d["robots"][0], id=f"r{i}", position=[10.0 + i, 10.0], capabilities=["push", f"c{i}"]) for i in range(MAX_CAPABILITIES)]
    with pytest.raises(RescueError, match="distinct capabilities"):
        scenario_from_data(d, "team")
    suite = tmp_path / "suite"
    suite.mkdir()
    for k in range(3):
        e = base_data(name=f"s{k}")
        e["robots"][0]["capabilities"] = ["push"] + [f"k{k}x{i}" for i in range(30)]
        (suite / f"s{k}.yaml").write_text(json.dumps(e))
    assert main(["scenarios", "validate", str(suite)]) == 0  # each file is fine alone
    capsys.readouterr()
    assert main(["evaluate", "--suite", str(suite), "--trials", "1"]) == 2
    assert "distinct capabilities together" in capsys.readouterr().err


def test_a_trace_that_cannot_fit_in_memory_is_refused_before_it_starts(tmp_path, capsys):
    d = base_data(limits={"step_limit": 1_000_000, "penalty": 10_000_000})
    d["robots"] = [dict(d["robots"][0], id=f"r{i}", position=[5.0 + i, 10.0]) for i in range(60)]  # touching, not overlapping
    d["parts"] = [dict(d["parts"][0], id=f"p{i}", position=[5.0 + i, 30.0], radius=0.5) for i in range(60)]
    f = tmp_path / "long.json"
    f.write_text(json.dumps(d))
    assert main(["run", str(f), "--trace", str(tmp_path / "t.jsonl")]) == 2
    err = capsys.readouterr().err
    assert "limits.step_limit" in err and "GiB" in err and not (tmp_path / "t.jsonl").exists()
