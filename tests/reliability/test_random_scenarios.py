"""Invariants under random valid scenarios, from tiny to large (Hypothesis)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rescuebots.engine.api import run_mission
from rescuebots.model.io import scenario_from_data, to_data
from rescuebots.scenarios.generator import SHAPES, GeneratorConfig, generate_scenario
from tests.helpers import check_invariants


@st.composite
def scenarios(draw):
    shape = draw(st.sampled_from(SHAPES))
    lo_team = draw(st.integers(4 if shape == "cart" else 1, 12))  # the cart's bed needs several pushers
    lo_parts = draw(st.integers(1, 12))
    cfg = GeneratorConfig(
        team=(lo_team, lo_team + draw(st.integers(0, 8))),
        parts=(lo_parts, lo_parts + draw(st.integers(0, 6))),
        obstacles=(0, draw(st.integers(0, 16))),
        dynamic=(0, draw(st.integers(0, 4))),
        heavy_share=draw(st.sampled_from([0.0, 0.25, 0.6])),
        concave_share=draw(st.sampled_from([0.0, 0.5])),
        world=(draw(st.sampled_from([60.0, 100.0, 160.0])),) * 2,
        shapes=(shape,),
    )
    s = generate_scenario(draw(st.integers(0, 2**31)), draw(st.integers(0, 1000)), cfg, name="random")
    data = to_data(s) | {"name": "random"}
    data["communication"] = {"loss": draw(st.sampled_from([0.0, 0.01, 0.3, 1.0])),
                             "range": draw(st.sampled_from([None, 15.0, 40.0])), "relay": draw(st.booleans())}
    data["limits"] = {"step_limit": draw(st.integers(1, 1500)), "difficulty_threshold": draw(st.sampled_from([0.2, 0.5, 0.9]))}
    data["faults"] = {"probability": draw(st.sampled_from([0.0, 0.3])), "window": [0, 800], "duration": draw(st.sampled_from([None, 100]))}
    data["protocol"] = {"recall_interval": draw(st.integers(1, 200)), "aid_interval": draw(st.integers(1, 100))}
    return scenario_from_data(data, "random")


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(scenarios(), st.lists(st.floats(-1, 1), min_size=7, max_size=7), st.booleans(), st.integers(0, 2**40))
def test_invariants_hold_on_random_scenarios(s, w, conflicts, seed):
    res = run_mission(s, w, conflicts=conflicts, seed=seed, trace=True)
    check_invariants(s, res)
