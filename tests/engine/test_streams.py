"""Common random numbers across settings (MODEL.md 16): a mission's luck depends on its seed, its
scenario's name and its trial, never on a description or on the setting a study varies."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.engine.check import result_digest
from rescuebots.engine.rng import link_draw, mission_key
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario

W = load_weights("intuitive")


def traced(s, seed=3, trial=1):
    return run_mission(s, W, seed=seed, trial=trial, trace=True)


def with_(s, **changes):
    """A copy of scenario ``s`` with nested changes, validated again: ``with_(s, communication={"loss": 0.1})``."""
    from rescuebots.model.io import scenario_from_data, to_data

    d = to_data(s) | {"name": s.name}
    for k, v in changes.items():
        d[k] = (d.get(k) or {}) | v if isinstance(v, dict) else v
    return scenario_from_data(d, "changed")


@pytest.mark.parametrize("name", ["cart", "paper50-03", "smoke-01"])
def test_another_description_gives_the_identical_mission(name):
    s = load_named_scenario(name)
    assert result_digest(traced(s)) == result_digest(traced(with_(s, description="an entirely different description")))


def test_a_step_limit_raised_past_the_mission_end_leaves_it_identical():
    s = load_named_scenario("cart")
    a = traced(s)
    assert a.completed
    b = traced(with_(s, limits={"step_limit": a.steps + 1}))
    c = traced(with_(s, limits={"step_limit": 4 * a.steps, "penalty": 99_999}))
    assert result_digest(a) == result_digest(b) == result_digest(c)


def test_loss_draws_take_nothing_from_the_other_streams():
    # a loss rate so small that no message is lost draws for every message, and changes nothing
    s = with_(load_named_scenario("paper50-05"), communication={"loss": 0.0})
    a = traced(s)
    b = traced(with_(s, communication={"loss": 1e-12}))
    assert b.counters["messages_lost"] == 0 and b.counters["messages_sent"] > 0
    assert result_digest(a) == result_digest(b)


def test_a_range_covering_the_world_with_relay_changes_nothing():
    s = load_named_scenario("paper50-05")
    a = traced(s)
    b = traced(with_(s, communication={"range": 10_000.0, "relay": True}))
    assert result_digest(a) == result_digest(b)


def lost(res):
    """The lost messages of a traced mission, as (step, sender, recipient, part)."""
    ev = res.trace.events
    rows = ev[ev[:, 1] == K.EV_LOST]
    return {(int(e[0]), int(e[4]), int(e[2]), int(e[3])) for e in rows}


def first_difference(a, b):
    """The first step at which two traced missions differ: in a position or in an event other than a
    lost message (every message sent is an event, so up to there both sent the same messages)."""
    n = min(a.trace.robots.shape[0], b.trace.robots.shape[0])
    ea = a.trace.events[a.trace.events[:, 1] != K.EV_LOST]
    eb = b.trace.events[b.trace.events[:, 1] != K.EV_LOST]
    m = min(len(ea), len(eb))
    diff = np.where(np.any(ea[:m] != eb[:m], axis=1))[0]
    first_event = int(min(ea[diff[0], 0], eb[diff[0], 0])) if len(diff) else (int(ea[m, 0]) if len(ea) > m else int(eb[m, 0]) if len(eb) > m else n)
    for t in range(min(n, first_event)):
        if not (np.array_equal(a.trace.robots[t], b.trace.robots[t]) and np.array_equal(a.trace.parts[t], b.trace.parts[t])):
            return t
    return min(n, first_event)


def test_two_loss_levels_lose_nested_sets_of_messages():
    # Up to the step at which two missions first differ they sent the same messages, and the loss
    # of each was decided by the same draw: every message lost at the lower rate was lost at the
    # higher one too. (They differ soon after the higher rate loses one the lower keeps, so the
    # rates are close, to leave a long common stretch to check.)
    checked = 0
    for name in ("paper50-00", "paper50-05", "paper50-11", "paper50-20", "cart"):
        s = load_named_scenario(name)
        for seed in (1, 2, 3):
            low = traced(with_(s, communication={"loss": 0.05}), seed=seed)
            high = traced(with_(s, communication={"loss": 0.06}), seed=seed)
            t = first_difference(low, high)
            low_before = {m for m in lost(low) if m[0] < t}
            high_before = {m for m in lost(high) if m[0] < t}
            assert low_before <= high_before, (name, seed)
            checked += len(low_before)
    assert checked >= 20, f"only {checked} lost messages before the missions diverged: the check is too thin"


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**63 - 1), st.integers(1, 5000), st.integers(0, 62), st.integers(0, 62),
       st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_link_draws_are_a_pure_function_so_loss_levels_nest(seed, step, a, b, p, q):
    root = np.uint64(mission_key(np.uint64(seed), np.uint64(12345), np.uint64(0)))
    u = link_draw(root, step, a, b)
    assert u == link_draw(root, step, a, b) and 0.0 <= u < 1.0
    lo, hi = min(p, q), max(p, q)
    assert (u < lo) <= (u < hi)


def test_link_draws_are_uniform_and_independent_of_each_other():
    root = np.uint64(mission_key(np.uint64(7), np.uint64(1), np.uint64(2)))
    u = np.array([link_draw(root, t, a, b) for t in range(1, 101) for a in range(8) for b in range(8)])
    assert abs(u.mean() - 0.5) < 0.02 and abs((u < 0.1).mean() - 0.1) < 0.015
    assert abs(np.corrcoef(u[:-1], u[1:])[0, 1]) < 0.05
