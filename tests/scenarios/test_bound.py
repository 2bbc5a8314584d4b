"""The lower bound on a mission's steps: its premises on traced missions, its parts against brute
force, and the bound itself at or below every policy's steps on every shipped suite, in both regimes."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from rescuebots.engine.api import ALLOCATORS, evaluate, run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.bound import CONTACT, RESEAT, mission_bound, part_speed_bound, reach_speeds, suite_bounds
from rescuebots.scenarios.library import HELD_OUT, load_named_scenario, load_suite
from rescuebots.scenarios.regimes import get_regime
from tests.helpers import base_data

TRACED = ["cart", "smoke-00", "smoke-02", "paper50-03", "paper50-12", "test50-43"]


def test_the_contact_tolerance_and_the_rim_walk_are_the_engines():
    from rescuebots.engine.phases import transport

    assert (CONTACT, RESEAT) == (transport.CONTACT, transport.RESEAT)


def test_the_part_speed_bound_is_the_best_coalition_by_brute_force():
    rng = np.random.default_rng(4)
    for _ in range(300):
        n = int(rng.integers(1, 6))
        speeds = rng.choice([0.5, 0.8, 1.0, 1.2], size=n)
        caps = rng.uniform(0.2, 2.0, size=n)
        weight = float(rng.uniform(0.2, 4.0))
        load = weight * float(rng.uniform(1.0, 3.0))
        best = 0.0
        for k in range(1, n + 1):
            for c in itertools.combinations(range(n), k):
                cap = caps[list(c)].sum()
                if cap >= weight:
                    best = max(best, speeds[list(c)].min() * min(1.0, cap / load))
        assert part_speed_bound(speeds, caps, weight, load) == pytest.approx(best, abs=1e-12)


def test_the_first_move_is_the_earliest_able_coalition_by_brute_force():
    rng = np.random.default_rng(9)
    for _ in range(100):
        robots = [{"id": f"r{i}", "position": [float(x), float(y)], "speed": float(v), "capabilities": ["push"], "capacity": float(c)}
                  for i, (x, y, v, c) in enumerate(zip(rng.uniform(5, 95, 4), rng.uniform(5, 95, 4), rng.choice([0.5, 1.0, 1.5], 4),
                                                       rng.uniform(0.3, 1.5, 4)))]
        weight = float(rng.uniform(0.3, sum(r["capacity"] for r in robots)))  # validation refuses a part no team moves
        d = base_data(robots=robots)
        d["parts"][0].update(position=[40.0, 40.0], weight=weight)
        s = scenario_from_data(d, "t")
        u = reach_speeds(s)
        arrive = [1 + max(0, math.ceil((math.hypot(r["position"][0] - 40, r["position"][1] - 40) - r.get("radius", 0.5) - 1.0 - CONTACT
                                        - 1e-9) / u[i])) for i, r in enumerate(robots)]
        best = min((max(arrive[i] for i in c) for k in range(1, 5) for c in itertools.combinations(range(4), k)
                    if sum(robots[i]["capacity"] for i in c) >= weight), default=math.inf)
        assert mission_bound(s).first_move["p"] == best


def test_a_straight_push_comes_within_a_step_of_the_bound():
    """The bound is not vacuous: one pusher beside one part on the line to the goal takes the bound
    or one step more (the step in which the part enters the goal counts)."""
    s = scenario_from_data(base_data(), "t")
    b = mission_bound(s)
    r = run_mission(s, load_weights("intuitive"))
    assert r.completed and b.steps <= r.steps <= b.steps + 1


def test_a_part_no_coalition_can_move_has_no_finite_bound():
    assert part_speed_bound(np.array([1.0, 1.0]), np.array([0.5, 0.4]), 1.0, 1.0) == 0.0


@pytest.mark.parametrize("name", TRACED)
@pytest.mark.parametrize("allocator", ALLOCATORS)
def test_the_premises_hold_on_traced_missions(name, allocator):
    """The proof's four facts, on every step of traced missions of every policy in both regimes:
    robots move at most their reach speed (their speed, unless they walk round a part's rim); a part lies where it started until it first moves, and first
    moves no earlier than its bound; it moves at most the part speed bound per step; its delivery
    step is at least its own bound."""
    for regime in ("extended", "paper"):
        s = get_regime(regime).apply(load_named_scenario(name))
        b = mission_bound(s)
        speeds = reach_speeds(s)
        for conflicts in (True, False):
            res = run_mission(s, load_weights("intuitive"), conflicts=conflicts, seed=2, trial=3, trace=True, allocator=allocator)
            rob = res.trace.robots
            step = np.hypot(*np.diff(rob[:, :, :2], axis=0).transpose(2, 0, 1))
            assert np.all(step <= speeds[None, :] + 1e-9)
            parts = res.trace.parts
            for j, p in enumerate(s.parts):
                able = [r for r in s.robots if p.capability in r.capabilities]
                vmax = part_speed_bound(np.array([r.speed for r in able]), np.array([r.capacity for r in able]), p.weight,
                                        p.weight * p.effort)
                moved = np.hypot(*np.diff(parts[:, j, :2], axis=0).T)
                assert np.all(moved <= vmax + 1e-9)
                if np.any(moved > 0):
                    assert int(np.argmax(moved > 0)) + 1 >= b.first_move[p.id]  # row t is the end of step t
                if res.delivered[p.id] is not None:
                    assert res.delivered[p.id] >= b.parts[p.id]
            if res.completed:
                assert res.steps >= b.steps


@pytest.mark.parametrize("suite", ["paper50", *HELD_OUT])
def test_no_policy_beats_the_bound_on_any_mission(suite):
    """Every completed mission of every policy, with and without conflict resolution, in both
    regimes, over several seeds, takes at least its scenario's bound; and the bound is never
    infinite on a shipped suite (each part has a coalition that can move it)."""
    loaded = load_suite(suite).scenarios
    bound = suite_bounds(loaded)
    assert np.all(np.isfinite(bound)) and np.all(bound >= 1)
    w = load_weights("intuitive")
    for regime in ("extended", "paper"):
        scen = get_regime(regime).apply_all(loaded)
        for allocator, conflicts, seed in itertools.product(ALLOCATORS, (True, False), (0, 17)):
            if allocator != "immune" and not conflicts:
                continue  # the baselines make no conflict decisions: one switch setting is all of them
            ev = evaluate(scen, w, conflicts=conflicts, trials=2, seed=seed, allocator=allocator)
            done = ev.completed[0]
            assert done.mean() > 0.5  # the check has missions to bite on (the paper regime deadlocks some)
            assert np.all(ev.steps[0][done] >= np.broadcast_to(bound, done.shape)[done]), (regime, allocator, conflicts, seed)


def test_the_bound_on_the_command_line(capsys):
    import json

    from rescuebots.cli.main import main

    assert main(["scenarios", "bound", "paper50-03"]) == 0
    out = capsys.readouterr().out
    b = mission_bound(load_named_scenario("paper50-03"))
    assert f"paper50-03: no mission ends before {b.steps:,.0f} steps (set by part {b.binding})" in out
    assert all(pid in out for pid in b.parts)
    assert main(["scenarios", "bound", "smoke", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["steps"] for r in rows] == [int(v) for v in suite_bounds(load_suite("smoke").scenarios)]
    assert main(["scenarios", "bound", "no-such-scenario"]) == 2
    err = capsys.readouterr().err
    assert "no-such-scenario" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
