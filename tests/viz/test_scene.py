"""What the viewer derives from a trace: who heard which message, which parts each robot knows of,
each robot's states over time, why a failed mission failed, and where two missions part."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from rescuebots.scenarios.regimes import get_regime
from rescuebots.viz.scene import (
    deadlocked_since,
    divergence,
    hearing,
    knowledge,
    scene,
    state_runs,
)

W = load_weights("intuitive")


def _with(name: str, **settings) -> object:
    s = load_named_scenario(name)
    update = {}
    for group, values in settings.items():
        update[group] = getattr(s, group).model_copy(update=values)
    return s.model_copy(update=update)


CASES = {
    "global": dict(communication={"knowledge": "team"}),
    "range": dict(communication={"knowledge": "team", "range": 25.0, "loss": 0.2}),
    "relay": dict(communication={"knowledge": "team", "range": 20.0, "relay": True}),
    "stop faults, relay": dict(communication={"knowledge": "team", "range": 20.0, "relay": True},
                               faults={"count": 3, "kind": "stop", "window": [5, 150], "duration": 80}),
    "mute faults, relay": dict(communication={"knowledge": "team", "range": 20.0, "relay": True},
                               faults={"count": 3, "kind": "mute", "window": [5, 150], "duration": 80}),
}


@pytest.mark.parametrize("allocator", ["immune", "greedy"])
@pytest.mark.parametrize("case", list(CASES))
def test_the_recipients_derived_from_the_trace_are_the_engines(case, allocator):
    # With the team's knowledge every message is a logged call, bid or claim (no map updates or delivery
    # announcements), so the recipients derived from positions, states, range, relay and faults must sum
    # to the engine's count of messages sent (one per recipient before loss), and the losses match.
    for name in ("cart", "paper50-03"):
        s = _with(name, **CASES[case])
        for seed in range(2):
            r = run_mission(s, W, seed=seed, trace=True, allocator=allocator)
            to, heard = hearing(r.trace, s, allocator)
            assert to, "no message at all: the case tests nothing"
            assert sum(map(len, to.values())) == r.counters["messages_sent"], (name, seed)
            lost = int(np.sum(r.trace.events[:, 1] == K.EV_LOST))
            assert sum(len(to[i]) - len(heard[i]) for i in to) >= lost == r.counters["messages_lost"]
            assert all(set(heard[i]) <= set(to[i]) for i in to)


def test_what_a_robot_knows_of_comes_from_what_it_found_heard_went_for_or_kept_in_mind():
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    _, heard = hearing(r.trace, s, "immune")
    knows = knowledge(r.trace, s, heard)
    ev = r.trace.events
    targets = r.trace.robots[:, :, 4].astype(int)
    assert sum(map(len, knows)) > len(s.robots)  # most robots know of several parts
    for rb, rows in enumerate(knows):
        assert len({row[0] for row in rows}) == len(rows)  # a part once, at its first step
        since = {row[0]: row[1] for row in rows}
        for part, step, how, i in rows:
            if how == "found":
                assert ev[i, 1] == K.EV_FOUND and ev[i, 2] == rb and ev[i, 3] == part and ev[i, 0] == step
            elif how == "heard":
                assert rb in heard[i] and ev[i, 3] == part and ev[i, 0] + 1 == step and ev[i, 2] != rb
            elif how == "went for":
                assert targets[step, rb] == part and not np.any(targets[:step, rb] == part)
            else:  # kept in mind before any event or target said so: its first belief of the part
                assert how == "in mind"
                b = r.trace.beliefs
                mine = b[(b[:, 1] == rb) & (b[:, 2] == part) & (b[:, 3] != K.KNOW_NAMES.index("nothing"))]
                assert mine.size and mine[0, 0] == step
        for t in range(0, r.steps + 1, 7):  # whatever it goes for, it knows of
            j = targets[t, rb]
            assert j < 0 or since[j] <= t


def test_state_runs_give_back_every_robots_state_at_every_step():
    s = load_named_scenario("cart")
    r = run_mission(s, W, seed=1, trace=True)
    runs = state_runs(r.trace)
    states = r.trace.robots[:, :, 3].astype(int)
    for rb, flat in enumerate(runs):
        back = np.empty(r.steps + 1, dtype=int)
        starts, vals = flat[0::2], flat[1::2]
        for q, (a, v) in enumerate(zip(starts, vals)):
            back[a: starts[q + 1] if q + 1 < len(starts) else None] = v
        assert np.array_equal(back, states[:, rb])
    assert sum(len(f) for f in runs) < states.size  # coded, not copied


def test_a_deadlock_is_dated_and_lasts_to_the_end():
    s = get_regime("paper").apply(load_named_scenario("paper50-11"))
    r = run_mission(s, W, seed=0, trace=True)
    assert r.failure == "deadlock"
    since = deadlocked_since(r.trace, s)
    assert since is not None and 0 < since < r.steps
    st = r.trace.robots[:, :, 3].astype(int)
    waiting = st[since] == K.WAIT
    assert waiting.any() and np.all(st[since:, waiting] == K.WAIT)  # the paper's robots wait for ever
    sc = scene(r, s, 300)
    assert sc["failure"]["cause"] == "deadlock" and sc["failure"]["since"] == since
    assert f"from step {since} on" in sc["failure"]["text"] and len(sc["frames"]) == 300
    done = run_mission(load_named_scenario("paper50-03"), W, seed=0, trace=True)
    assert done.completed and scene(done, load_named_scenario("paper50-03"), 50)["failure"] is None


def test_divergence_is_the_first_step_robots_differ():
    s = load_named_scenario("paper50-11")
    a = run_mission(get_regime("paper").apply(s), W, seed=0, trace=True)
    b = run_mission(s, W, seed=0, trace=True)
    d = divergence(a.trace, b.trace)
    assert d is not None and 0 < d <= min(a.steps, b.steps)
    cols = [0, 1, 3]
    assert np.array_equal(a.trace.robots[:d][:, :, cols], b.trace.robots[:d][:, :, cols])
    assert not np.array_equal(a.trace.robots[d][:, cols], b.trace.robots[d][:, cols])
    assert divergence(b.trace, run_mission(s, W, seed=0, trace=True).trace) is None
    g = run_mission(s, W, seed=0, trace=True, allocator="greedy")
    assert divergence(b.trace, g.trace) is not None


def test_a_scene_drawn_at_given_steps_keeps_them_and_its_end():
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    sc = scene(r, s, 2000, steps=np.array([0, 5, 100, 1000, 2000]), label="allocator=immune")
    assert [f["step"] for f in sc["frames"]] == [0, 5, 100, r.steps]
    assert sc["label"] == "allocator=immune"
    assert sc["edges"] == [[0, j] for j in range(1, 6)]
    assert sc["priority_max"] == pytest.approx(float(r.trace.parts[:, 0, 3].max()))
