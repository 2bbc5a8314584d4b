"""The oracle (MODEL.md 15): what it knows, when it solves, and its matching against scipy's."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.allocators.oracle import linear_sum_assignment
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data

INTUITIVE = load_weights("intuitive")


def test_the_oracle_goes_for_parts_no_robot_has_sensed():
    d = base_data()
    d["robots"][0].update(position=[10.0, 10.0], detection_range=0.0)
    d["parts"][0]["position"] = [60.0, 80.0]
    d["limits"] = {"step_limit": 400}
    s = scenario_from_data(d, "blind")
    assert run_mission(s, INTUITIVE, allocator="oracle").completed
    assert not run_mission(s, INTUITIVE, allocator="greedy").completed  # a sensing policy must find it first


def test_the_oracle_sends_no_message_and_solves_only_when_the_situation_changes():
    ev = evaluate([load_named_scenario("paper50-05")], INTUITIVE, trials=3, seed=4, allocator="oracle")
    names = list(K.COUNTER_NAMES)
    c = ev.counters[0].sum(axis=(0, 1))
    for k in ("messages_sent", "calls", "bids", "claims", "awards", "bytes_sent"):
        assert c[names.index(k)] == 0, k
    solves = c[names.index("matchings_solved")]
    assert 0 < solves < ev.steps.sum() / 4


@pytest.mark.parametrize("shape", [(1, 1), (3, 3), (4, 7), (10, 10), (6, 30), (25, 40)])
def test_the_oracles_matching_equals_scipys_on_random_cost_matrices(shape):
    from scipy.optimize import linear_sum_assignment as scipy_lsap

    rng = np.random.default_rng(sum(shape))
    for _ in range(20):
        for cost in (rng.random(shape) * 100.0, rng.integers(0, 5, shape).astype(float)):  # ties, too
            col = linear_sum_assignment(cost)
            rows, cols = scipy_lsap(cost)
            assert len(set(col.tolist())) == shape[0]  # each row its own column
            assert np.isclose(cost[np.arange(shape[0]), col].sum(), cost[rows, cols].sum())
            if cost.dtype == float and len(np.unique(cost)) == cost.size:
                assert np.array_equal(col, cols)  # a unique optimum: the same assignment
