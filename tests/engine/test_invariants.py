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


SCALES = (0.5, 0.125)  # powers of two: w * x and (s * w) * x round alike, so equal must mean bit-equal


def _same_mission(a, b, scale: float) -> None:
    """Two traced missions are the same mission: every position, state and event, costs scaled by ``scale``."""
    assert (a.steps, a.score, a.completed, a.delivered) == (b.steps, b.score, b.completed, b.delivered)
    assert a.counters == b.counters and a.state_steps == b.state_steps
    for x, y in ((a.trace.robots, b.trace.robots), (a.trace.parts, b.trace.parts), (a.trace.dynamic, b.trace.dynamic)):
        assert np.array_equal(x, y)
    ea, eb = a.trace.events, b.trace.events
    assert ea.shape == eb.shape and np.array_equal(ea[:, :4], eb[:, :4])
    # an event's values are either not costs (equal) or costs (scaled with the weights)
    assert np.all((ea[:, 4:] == eb[:, 4:]) | (ea[:, 4:] * scale == eb[:, 4:]))


@pytest.mark.parametrize("name", ["cart", "smoke-00", "paper50-03", "paper50-12"])
@pytest.mark.parametrize("conflicts", [True, False])
def test_only_the_direction_of_the_weights_matters(name, conflicts):
    """Scaling all seven weights by a positive constant leaves every mission identical (MODEL.md 7:
    every use of the cost compares two costs, of one robot for two parts or of two bidders for one
    part, and the cost is linear in the weights), so a weight set has six degrees of freedom: its
    direction. A negative scale reverses every preference: not the same missions (the check can fail)."""
    from rescuebots.scenarios.regimes import get_regime

    for regime in ("extended", "paper"):
        s = get_regime(regime).apply(load_named_scenario(name))
        for wname in ("intuitive", "paper-ga"):
            w = load_weights(wname)
            base = run_mission(s, w, conflicts=conflicts, seed=11, trial=1, trace=True)
            for scale in SCALES:
                _same_mission(base, run_mission(s, scale * w, conflicts=conflicts, seed=11, trial=1, trace=True), scale)


def test_scaled_weights_score_a_suite_alike_and_reversed_ones_do_not():
    """The batch engine agrees: on all of paper50, in both regimes, ``w``, ``w / 2``, ``w / 8`` and
    ``0.3 w`` give the same steps, completions and counters for every mission; ``-w`` does not.
    (A scale that is not a power of two rounds costs differently, so two costs within a rounding
    error of each other could swap; on these missions none does.)"""
    from rescuebots.engine.api import evaluate
    from rescuebots.scenarios.regimes import get_regime

    for regime in ("extended", "paper"):
        suite = get_regime(regime).apply_all(load_suite("paper50").scenarios)
        w = load_weights("intuitive")
        ev = evaluate(suite, np.stack([w, 0.5 * w, 0.125 * w, 0.3 * w, -w]), trials=2, seed=5)
        for k in (1, 2, 3):
            assert np.array_equal(ev.steps[0], ev.steps[k]) and np.array_equal(ev.completed[0], ev.completed[k])
            assert np.array_equal(ev.counters[0], ev.counters[k])
        assert not np.array_equal(ev.steps[0], ev.steps[4])
