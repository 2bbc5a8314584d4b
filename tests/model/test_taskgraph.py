"""Priorities flow through the task graph by equation 1 and are conserved."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rescuebots.model.taskgraph import TaskGraph


def test_cart_example_by_hand():
    # a chain a - b - c: delivering b splits its priority between a and c
    g = TaskGraph(3, [(0, 1), (1, 2)], initial=1.0)
    assert g.deliver(1) == 0.0
    assert g.priority.tolist() == [1.5, 0.0, 1.5]
    # a is now a leaf with no remaining neighbour... c remains: a's neighbour b is gone
    assert g.deliver(0) == 1.5  # a sink: no remaining neighbour
    assert g.priority[2] == 1.5
    assert g.deliver(2) == 1.5
    assert math.isclose(g.total, 3.0)


def test_star_centre_spreads_evenly():
    g = TaskGraph(5, [(0, k) for k in range(1, 5)], initial=2.0)
    g.deliver(0)
    assert np.allclose(g.priority[1:], 2.5)


def test_delivering_twice_is_an_error():
    g = TaskGraph(2, [(0, 1)])
    g.deliver(0)
    with pytest.raises(ValueError):
        g.deliver(0)


@st.composite
def graphs(draw):
    n = draw(st.integers(1, 14))
    pairs = [(a, b) for a in range(n) for b in range(a + 1, n)]
    edges = draw(st.lists(st.sampled_from(pairs), unique=True, max_size=len(pairs))) if pairs else []
    order = draw(st.permutations(list(range(n))))
    p = draw(st.floats(0.01, 100.0))
    return n, edges, order, p


@settings(max_examples=300, deadline=None)
@given(graphs())
def test_priority_is_conserved_under_any_delivery_order(case):
    n, edges, order, p = case
    g = TaskGraph(n, edges, initial=p)
    for j in order:
        before = g.priority.copy()
        remaining_nbrs = [k for k in g.neighbours(j) if g.remaining[k]]
        sunk = g.deliver(j)
        assert math.isclose(g.total, n * p, rel_tol=1e-9)
        if remaining_nbrs:
            assert sunk == 0.0
            for k in remaining_nbrs:
                assert math.isclose(g.priority[k], before[k] + before[j] / len(remaining_nbrs), rel_tol=1e-12)
        else:
            assert sunk == before[j]
        assert np.all(g.priority >= 0)
    assert not g.remaining.any()
    assert math.isclose(g.sunk, n * p, rel_tol=1e-9)
