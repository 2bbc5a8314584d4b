"""A stepped mission equals the uninterrupted one; a copy replays the same future."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import mission as M
from rescuebots.engine.api import run_mission
from rescuebots.engine.check import result_digest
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
    s = load_named_scenario("cart")
    run_mission(s, W)
    SteppedMission(s, W).step(5)
    sigs = sorted(set(M.advance.signatures), key=str)  # (a cold compile may list one signature twice)
    assert len(sigs) == 1, f"the state changed type through Python: a second compilation ({_differences(sigs[0], sigs[-1])})"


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


def test_every_leave_reason_the_engine_logs_has_a_name():
    """A leave event's reason is a number the engine writes in several places (a robot given up on
    its way, out of patience, not needed, ordered to search by a driver of the learning environment):
    every number written has a name, and a trace's readable records give it (an order to search
    once raised IndexError)."""
    import re
    from pathlib import Path

    import numpy as np

    from rescuebots.engine import kernel as K
    from rescuebots.engine.api import LEAVE_REASONS, Trace

    src = Path(K.__file__).parent
    text = "\n".join(f.read_text() for f in sorted(src.rglob("*.py")))
    written = {int(float(v)) for v in re.findall(r"_give_up\([^)]*?,\s*([0-9.]+)\s*,\s*c\s*,", text)}
    written |= {int(float(v)) for v in re.findall(r"EV_LEAVE,[^)]*?,\s*([0-9.]+)\s*,\s*0\.0\)", text)}
    assert {0, 1, 2, 3, 4} <= written and max(written) < len(LEAVE_REASONS)
    s = load_named_scenario("cart")
    ev = np.array([[7.0, K.EV_LEAVE, 0, 0, float(k), 0.0] for k in sorted(written)])
    tr = Trace(robots=np.zeros((1, 1, 5)), parts=np.zeros((1, 1, 4)), dynamic=np.zeros((1, 0, 2)), events=ev)
    assert [r["reason"] for r in tr.event_records(s)] == [LEAVE_REASONS[k] for k in sorted(written)]
    assert LEAVE_REASONS[4] == "ordered to search"
