"""Invariants on traced missions of shipped scenarios: bounds, debris, deliveries, priorities."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.geometry import pack_obstacles, point_obstacle_distance
from rescuebots.model.taskgraph import TaskGraph
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite

CASES = ["cart", "smoke-00", "smoke-01", "smoke-02", "smoke-03", "paper50-00", "paper50-03", "paper50-08", "paper50-12"]


def check_invariants(s, res):
    """Assert the model's invariants on a traced mission; returns nothing."""
    tr = res.trace
    W, H = s.world.width, s.world.height
    obs = pack_obstacles(s)
    rad = np.array([r.radius for r in s.robots])
    prad = np.array([p.radius for p in s.parts])
    X, Y = tr.robots[:, :, 0], tr.robots[:, :, 1]
    assert np.all(X >= rad - 1e-9) and np.all(X <= W - rad + 1e-9)
    assert np.all(Y >= rad - 1e-9) and np.all(Y <= H - rad + 1e-9)
    for t in range(tr.robots.shape[0]):
        for k in range(obs.shape[0]):
            for r in range(len(s.robots)):
                assert point_obstacle_distance(X[t, r], Y[t, r], obs[k]) >= rad[r] - 1e-9, (t, r, k)
            for j in range(len(s.parts)):
                assert point_obstacle_distance(tr.parts[t, j, 0], tr.parts[t, j, 1], obs[k]) >= prad[j] - 1e-9, (t, j, k)
    # each part delivered at most once, and never moves after
    deliveries = [int(e[3]) for e in tr.events if int(e[1]) == K.EV_DELIVER]
    assert len(deliveries) == len(set(deliveries))
    for j, p in enumerate(s.parts):
        st = tr.parts[:, j, 2]
        if res.delivered[p.id] is None:
            assert not np.any(st == K.DELIVERED)
            continue
        t = res.delivered[p.id]
        assert np.all(st[t:] == K.DELIVERED) and not np.any(st[:t] == K.DELIVERED)
        assert np.all(tr.parts[t:, j, :2] == tr.parts[t, j, :2])
        gx, gy = s.goal.position
        assert math.hypot(tr.parts[t, j, 0] - gx, tr.parts[t, j, 1] - gy) < s.goal.radius
    # a part moves only when capable robots with enough capacity push it
    caps = np.array([r.capacity for r in s.robots])
    for j, p in enumerate(s.parts):
        moved = np.where(np.any(np.abs(np.diff(tr.parts[:, j, :2], axis=0)) > 0, axis=1))[0] + 1
        for t in moved:
            if t == res.delivered[p.id]:  # the pushers are released at the end of the delivery step
                cap = [e[4] for e in tr.events if int(e[1]) == K.EV_DELIVER and int(e[3]) == j][0]
                assert cap >= p.weight - 1e-9
                continue
            pushers = (tr.robots[t, :, 3] == K.PUSH) & (tr.robots[t, :, 4] == j)
            assert caps[pushers].sum() >= p.weight - 1e-9, (p.id, t)
            assert all(p.capability in s.robots[r].capabilities for r in np.where(pushers)[0])
    # priorities follow equation 1 in delivery order and are conserved
    g = TaskGraph.from_scenario(s)
    order = sorted((d, j) for j, d in enumerate(res.delivered.values()) if d is not None)
    for i, (d, j) in enumerate(order):
        g.deliver(j)  # parts delivered in one step are taken in index order, as the engine does
        if i + 1 < len(order) and order[i + 1][0] == d:
            continue
        alive = g.remaining
        assert np.allclose(tr.parts[d, alive, 3], g.priority[alive], rtol=1e-12, atol=1e-12)
        assert math.isclose(g.total, len(s.parts) * s.priority, rel_tol=1e-9)
    # scores lie in [steps, penalty]
    assert res.score == (res.steps if res.completed else s.limits.penalty)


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
