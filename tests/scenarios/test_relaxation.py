"""The relaxation in which a robot pushes one part at a time: its MILP optimum against exhaustive
search on tiny instances, its premises on traced missions, and the optimum at or below every
policy's steps on every mission of the small family and the smoke suite, in both regimes."""

from __future__ import annotations

import itertools
import json
import math
import shutil

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine import kernel as K
from rescuebots.engine.api import ALLOCATORS, evaluate, run_mission
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.bound import mission_bound, suite_bounds
from rescuebots.scenarios.library import DATA, load_named_scenario, load_suite
from rescuebots.scenarios.regimes import get_regime
from rescuebots.scenarios.relaxation import (SMALL, Relaxation, TooLarge, best_bounds, coalitions, exhaustive, relaxation,
                                             relaxed_bound, sequential_makespan, solve)


def _tiny(rng: np.random.Generator, name: str) -> Relaxation:
    """A random relaxed problem of one to three robots and one or two parts, short enough for exhaustive search."""
    R, P = int(rng.integers(1, 4)), int(rng.integers(1, 3))
    cap = rng.uniform(0.4, 2.0, R)
    weight = np.array([rng.uniform(0.3, cap.sum()) for _ in range(P)])  # some coalition moves every part
    able = rng.random((R, P)) < 0.8
    for j in range(P):  # the whole team is able where the able few are not enough
        if cap[able[:, j]].sum() < weight[j]:
            able[:, j] = True
    contact = np.where(able, rng.integers(1, 8, (R, P)).astype(float), math.inf)
    return Relaxation(name=name, speed=rng.choice([0.5, 0.8, 1.0, 1.3], R), capacity=cap, contact=contact,
                      first_move=np.array([float(contact[able[:, j], j].min()) for j in range(P)]), weight=weight,
                      load=weight * rng.uniform(1.0, 2.5, P), distance=rng.uniform(0.0, 7.0, P))


def test_the_milp_optimum_equals_exhaustive_search_on_tiny_instances():
    rng = np.random.default_rng(21)
    for i in range(60):
        p = _tiny(rng, f"tiny-{i}")
        opt, pushes, horizon, _, _ = solve(p)
        assert opt == exhaustive(p), p
        assert opt <= horizon == sequential_makespan(p)
        # the schedule it returns is one of the relaxed problem: one coalition per part and one part
        # per robot in a step, nobody before their contact step, each part pushed its whole distance
        used: dict[int, set] = {}
        for j, ps in enumerate(pushes):
            assert len({t for t, _ in ps}) == len(ps)
            assert sum(p.push_speed(j, c) for _, c in ps) >= p.need(j)
            for t, c in ps:
                assert t >= p.first_move[j] and all(p.contact[r, j] <= t for r in c)
                for r in c:
                    assert r not in used.setdefault(t, set())
                    used[t].add(r)
        assert opt == max(t for ps in pushes for t, _ in ps)


def test_left_out_coalitions_are_dominated_by_a_smaller_one():
    rng = np.random.default_rng(5)
    for i in range(40):
        p = _tiny(rng, f"tiny-{i}")
        for j in range(p.n_parts):
            kept = {c for c, _, _ in coalitions(p, j)}
            able = [r for r in range(p.n_robots) if not math.isinf(p.contact[r, j])]
            for k in range(1, len(able) + 1):
                for c in itertools.combinations(able, k):
                    v = p.push_speed(j, c)
                    if v > 0 and c not in kept:
                        assert any(set(s) < set(c) and p.push_speed(j, s) >= v for s in kept)


def test_a_lone_pusher_of_two_parts_pushes_them_one_after_the_other():
    """The rule the first bound drops: two parts, one robot able; the relaxation is the two pushes in
    a row, the first bound only the longer of them."""
    p = Relaxation(name="two", speed=np.array([1.0]), capacity=np.array([1.0]), contact=np.array([[1.0, 1.0]]),
                   first_move=np.array([1.0, 1.0]), weight=np.array([0.5, 0.5]), load=np.array([1.0, 1.0]),
                   distance=np.array([10.0, 6.0]))
    assert solve(p)[0] == exhaustive(p) == 16


def test_the_relaxation_is_at_least_the_first_bound_and_tighter_on_the_small_family():
    small = load_suite("small").scenarios
    relaxed = np.array([relaxed_bound(s).steps for s in small])
    first = suite_bounds(small)
    assert np.all(relaxed >= first)
    assert np.sum(relaxed > first) >= 5  # it keeps a rule that binds small teams
    for s in load_suite("smoke").scenarios:
        assert relaxed_bound(s).steps >= mission_bound(s).steps


def test_the_premises_hold_on_traced_missions():
    """A robot attaches to a part no earlier than its contact step (the part may have come toward it)
    and to one part at a time (the trace's one target column), under every policy."""
    for name in ("small-04", "small-11", "small-17", "smoke-01"):
        s = load_named_scenario(name)
        p = relaxation(s)
        for allocator in ALLOCATORS:
            for regime in ("extended", "paper"):
                res = run_mission(get_regime(regime).apply(s), load_weights("intuitive"), seed=4, trial=1, trace=True,
                                  allocator=allocator)
                joins = res.trace.events[res.trace.events[:, 1] == K.EV_JOIN]
                assert joins.size  # the check has attachments to bite on
                for step, _, r, j, _, _ in joins:
                    assert step >= p.contact[int(r), int(j)], (name, allocator, regime)


@pytest.mark.parametrize("suite", ["small", "smoke"])
def test_no_policy_beats_the_relaxation_on_any_mission(suite):
    """Every completed mission of every policy, with and without conflict resolution, in both
    regimes, over several seeds, takes at least its scenario's relaxation optimum."""
    loaded = load_suite(suite).scenarios
    bound, exact = best_bounds(loaded)
    assert np.all(exact)
    w = load_weights("intuitive")
    for regime in ("extended", "paper"):
        scen = get_regime(regime).apply_all(loaded)
        for allocator, conflicts, seed in itertools.product(ALLOCATORS, (True, False), (0, 17, 99)):
            if allocator != "immune" and not conflicts:
                continue  # the baselines make no conflict decisions
            ev = evaluate(scen, w, conflicts=conflicts, trials=4, seed=seed, allocator=allocator)
            done = ev.completed[0]
            assert done.mean() > 0.5
            assert np.all(ev.steps[0][done] >= np.broadcast_to(bound, done.shape)[done]), (regime, allocator, conflicts, seed)


def test_best_bounds_take_the_relaxation_only_on_small_scenarios():
    paper = load_suite("paper50").scenarios[:8]
    bound, exact = best_bounds(paper)
    small = [len(s.robots) <= SMALL[0] and len(s.parts) <= SMALL[1] for s in paper]
    assert list(exact) == small and any(small) and not all(small)
    first = suite_bounds(paper)
    assert np.all(bound[~exact] == first[~exact]) and np.all(bound[exact] >= first[exact])


def test_a_large_scenario_is_refused_in_one_line(capsys):
    with pytest.raises(TooLarge, match="binaries|robots can push"):
        relaxed_bound(load_named_scenario("paper50-03"))
    assert main(["scenarios", "bound", "paper50-03", "--exact"]) == 2
    err = capsys.readouterr().err
    assert "paper50-03" in err and "without --exact" in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_the_relaxation_on_the_command_line(capsys, tmp_path):
    assert main(["scenarios", "bound", "small-04", "--exact"]) == 0
    out = capsys.readouterr().out
    b = relaxed_bound(load_named_scenario("small-04"))
    assert f"a robot pushes one part at a time): no mission ends before {b.steps:,} steps (MILP optimum" in out
    assert main(["scenarios", "bound", "small", "--exact", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["relaxation"]["steps"] for r in rows] == [int(v) for v in best_bounds(load_suite("small").scenarios)[0]]
    folder = tmp_path / "mixed"  # a suite with a scenario too large: the others are solved, that one named
    folder.mkdir()
    shutil.copy(DATA / "small" / "small-04.yaml", folder)
    shutil.copy(DATA / "paper50" / "paper50-03.yaml", folder)
    assert main(["scenarios", "bound", str(folder), "--exact"]) == 0
    out = capsys.readouterr().out
    assert "the exact relaxation: not solved (the exact relaxation needs" in out
    assert "the exact relaxation solved on 1 of 2 scenarios" in out
