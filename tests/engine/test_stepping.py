"""A stepped mission equals the uninterrupted one; a copy replays the same future."""

from __future__ import annotations

import numba
import numpy as np
import pytest

from rescuebots.engine import mission as M
from rescuebots.engine.allocators import registry
from rescuebots.engine.api import run_mission
from rescuebots.engine.check import result_digest
from rescuebots.engine.state import new_mission
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario

W = load_weights("paper-ga")


@pytest.mark.parametrize("name", ["cart", "paper50-11", "smoke-02"])
@pytest.mark.parametrize("k", [1, 37])
def test_a_mission_stepped_k_at_a_time_equals_the_uninterrupted_one(name, k):
    s = load_named_scenario(name)
    whole = run_mission(s, W, seed=5, trial=2, trace=True)
    m = SteppedMission(s, W, seed=5, trial=2, trace=True)
    calls = 0
    while not m.done:
        assert m.step(k) >= 1
        calls += 1
    assert calls == -(-whole.steps // k)
    assert result_digest(m.result()) == result_digest(whole)
    got = m.result().trace  # and what the robots knew, recorded alike
    assert np.array_equal(got.beliefs, whole.trace.beliefs) and np.array_equal(got.map_known, whole.trace.map_known)


def test_a_copy_replays_the_same_future_and_is_independent():
    s = load_named_scenario("paper50-05")
    a = SteppedMission(s, W, seed=1, trace=True)
    a.step(120)
    b = a.copy()
    a.step(100_000)
    assert b.t == 120 and not b.done
    b.step(100_000)
    assert result_digest(a.result()) == result_digest(b.result()) == result_digest(run_mission(s, W, seed=1, trace=True))
    assert np.array_equal(a.result().trace.beliefs, b.result().trace.beliefs)


def test_stepping_uses_the_one_compiled_signature_of_the_batch():
    """A state made and copied through Python keeps the type compiled code gives it: stepped from
    Python, new or copied, it meets one compiled step (a state that changed type through Python
    would compile the step again). Read from the step's own entry point: with a warm cache the
    batch's inner functions are never compiled in this process, so their dispatchers list nothing."""
    s = load_named_scenario("cart")
    run_mission(s, W)
    a = SteppedMission(s, W)
    a.step(5)
    b = a.copy()
    b.step(5)
    step = M.advance_for(registry.group_key())
    sigs = sorted(set(step.signatures), key=str)  # (a cold compile may list one signature twice)
    assert len(sigs) == 1, f"the state changed type through Python: a second compilation ({_differences(sigs[0], sigs[-1])})"
    made = {sig.return_type for sig in new_mission.nopython_signatures}
    assert made == {numba.typeof(a.state)} and numba.typeof(b.state) == sigs[0][0] == numba.typeof(a.state)


def _differences(a, b):
    """Where two signatures of ``advance`` differ (field paths of the state, or argument numbers)."""
    out = []

    def walk(x, y, path):
        if x == y:
            return
        if hasattr(x, "fields") and hasattr(y, "fields"):
            for name, tx, ty in zip(x.fields, x.types, y.types):
                walk(tx, ty, f"{path}.{name}")
        else:
            out.append(f"{path}: {x} vs {y}")

    for i, (x, y) in enumerate(zip(a, b)):
        walk(x, y, f"arg{i}")
    return "; ".join(out)
