"""The cost function's two forms against hand-computed values, and the named weight sets."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rescuebots.errors import RescueError
from rescuebots.model.cost import TERMS, eq2, eq3, normalisation
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import NAMED, as_mapping, as_vector, load_weights
from tests.helpers import base_data


def test_term_order_and_named_sets_match_the_paper():
    assert TERMS == ("distance", "velocity", "angle", "effort", "priority", "cost", "obstacles")
    assert as_mapping(load_weights("intuitive")) == {"distance": 1.0, "velocity": -0.25, "angle": 0.03, "effort": 0.2, "priority": -0.5, "cost": 0.03, "obstacles": 0.03}
    assert load_weights("paper-ga").tolist() == [0.42, -0.63, 0.99, -0.72, -0.15, 0.07, -0.44]
    assert load_weights("paper-ga-nocr").tolist() == [-0.77, 0.11, -0.8, 0.99, 0.9, 0.83, -0.2]
    assert set(NAMED) == {"intuitive", "paper-ga", "paper-ga-nocr"}


def test_normalisation_of_a_scenario():
    d = base_data()
    d["robots"].append({"id": "b", "position": [10.0, 10.0], "speed": 2.0, "capabilities": ["push", "grip"], "capacity": 1.0})
    d["parts"][0]["effort"] = 1.5
    s = scenario_from_data(d, "x")
    n = normalisation(s)
    assert n.tolist() == pytest.approx([math.hypot(100, 100), 2.0, math.pi, 1.5, 1.0, 2.0, 4.0])


def test_both_forms_by_hand():
    w = np.array([1.0, -0.25, 0.03, 0.2, -0.5, 0.03, 0.03])
    norm = np.array([100.0, 2.0, math.pi, 2.0, 1.0, 3.0, 4.0])
    d, v, th, e, p, r, b = 50.0, 1.0, math.pi / 2, 1.0, 2.0, 3.0, 2.0
    base = 1.0 * 0.5 + (-0.25) * 0.5 + 0.03 * 0.5 + 0.2 * 0.5 + 0.03 * 1.0
    assert eq3(w, norm, d, v, th, e, r) == pytest.approx(base)
    assert eq2(w, norm, d, v, th, e, p, r, b) == pytest.approx(base + (-0.5) * 2.0 + 0.03 * 0.5)
    # equation 3 ignores priority and obstacles whatever their values
    assert eq3(w, norm, d, v, th, e, r) == eq2(w, norm, d, v, th, e, 0.0, r, 0.0)


def test_weight_files(tmp_path):
    f = tmp_path / "w.yaml"
    f.write_text("distance: 0.5\nvelocity: 0\nangle: 1\neffort: -1\npriority: 0.25\ncost: 0\nobstacles: 0\n")
    assert load_weights(f).tolist() == [0.5, 0.0, 1.0, -1.0, 0.25, 0.0, 0.0]
    g = tmp_path / "w.json"
    g.write_text('{"weights": [1, 2, 3, 4, 5, 6, 7]}')
    assert load_weights(g).tolist() == [1, 2, 3, 4, 5, 6, 7]
    assert as_vector(as_mapping(load_weights(g))).tolist() == [1, 2, 3, 4, 5, 6, 7]


@pytest.mark.parametrize(
    "text, expect",
    [
        ("distance: 1\n", "velocity: weight is missing"),
        ("[1, 2, 3]\n", "needs 7 numbers"),
        ("distance: 1\nvelocity: 0\nangle: 1\neffort: -1\npriority: 0\ncost: 0\nobstacles: 0\nspeed: 2\n", "speed: unknown weight name"),
        ("distance: .nan\nvelocity: 0\nangle: 1\neffort: -1\npriority: 0\ncost: 0\nobstacles: 0\n", "distance: must be a finite number"),
        ("distance: yes\nvelocity: 0\nangle: 1\neffort: -1\npriority: 0\ncost: 0\nobstacles: 0\n", "distance: must be a number"),
    ],
)
def test_bad_weight_files(tmp_path, text, expect):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(RescueError) as e:
        load_weights(f)
    assert expect in str(e.value) and str(e.value).startswith(str(f))


@pytest.mark.parametrize("text, field", [
    ("distance: 1.0e+308\nvelocity: 0\nangle: 1\neffort: -1\npriority: 0\ncost: 0\nobstacles: 0\n", "distance"),
    ("[0, 0, 0, 0, 0, 0, -1000.5]\n", "[6]"),
    ("{weights: {distance: 1, velocity: 0, angle: 1, effort: 1001, priority: 0, cost: 0, obstacles: 0}}\n", "effort"),
])
def test_weights_beyond_the_bound_are_refused(tmp_path, text, field):
    f = tmp_path / "big.yaml"
    f.write_text(text)
    with pytest.raises(RescueError) as e:
        load_weights(f)
    assert str(e.value).startswith(f"{f}: {field}: must be between -1000 and 1000") and "\n" not in str(e.value)
    f.write_text("[1000, -1000, 0, 0, 0, 0, 0]\n")  # on the bound: accepted
    assert load_weights(f).tolist() == [1000, -1000, 0, 0, 0, 0, 0]
    assert all(abs(x) <= 1 for name in NAMED for x in NAMED[name].values())  # the paper's sets, in the optimisers' box


def test_weights_named_in_presets_and_studies_are_bounded_too(tmp_path):
    from rescuebots.experiment.compare.spec import load_compare_preset
    from rescuebots.experiment.study.spec import load_study

    w = tmp_path / "huge.yaml"
    w.write_text("[1.0e+308, 0, 0, 0, 0, 0, 0]\n")
    preset = tmp_path / "p.yaml"
    preset.write_text(f"base: compare-quick\nga_weights: {w}\n")
    with pytest.raises(RescueError) as e:
        load_compare_preset(str(preset))
    assert e.value.field == "ga_weights" and "between -1000 and 1000" in str(e.value)
    study = tmp_path / "s.yaml"
    study.write_text(f"name: s\nbase: {{suite: smoke, weights: {w}}}\nfactors: {{conflicts: [true, false]}}\ntrials: 1\n")
    with pytest.raises(RescueError) as e:
        load_study(str(study))
    assert e.value.field == "base.weights" and "between -1000 and 1000" in str(e.value)


def test_unknown_weight_name():
    with pytest.raises(RescueError, match="unknown weight set"):
        load_weights("best-ever")


def test_the_python_api_bounds_weights_as_the_files_do():
    from rescuebots.engine.api import run_mission
    from rescuebots.scenarios.library import load_suite

    sc = load_suite("smoke").scenarios[0]
    with pytest.raises(ValueError, match=r"\[-1000, 1000\]"):
        run_mission(sc, [1e308] + [0.0] * 6)
