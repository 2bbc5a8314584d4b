"""Invariants on traced missions of shipped scenarios: bounds, debris, deliveries, priorities."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite
from tests.helpers import check_invariants

CASES = ["cart", "smoke-00", "smoke-01", "smoke-02", "smoke-03", "paper50-00", "paper50-03", "paper50-08", "paper50-12"]


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("conflicts", [True, False])
def test_invariants_on_shipped_scenarios(name, conflicts):
    s = load_named_scenario(name)
    for w in ("intuitive", "paper-ga"):
        res = run_mission(s, load_weights(w), conflicts=conflicts, seed=3, trace=True)
        check_invariants(s, res)
        assert sum(res.state_steps[r.id][k] for r in s.robots for k in K.STATE_NAMES) == res.steps * len(s.robots)


def test_most_of_paper50_completes_with_the_paper_weights():
    from rescuebots.engine.api import evaluate

    ev = evaluate(load_suite("paper50"), load_weights("intuitive"), trials=2, seed=0)
    assert ev.scores.shape == (1, 2, 50)
    assert ev.completed.mean() > 0.8
    assert np.all((ev.scores == ev.steps) | (ev.scores == 50000))
