"""The navigation grid's distance fields: whole ones against a plain breadth-first search, and lazily
built ones (the engine's) against whole ones built at the same moments (model/grid.py)."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest

from rescuebots.model.grid import EXACT, bfs_field, field_ready, mark_obstacle


def reference_bfs(blocked: np.ndarray, target: int) -> np.ndarray:
    """8-connected distances by the definition (the target free even if blocked; no corner cutting)."""
    ny, nx = blocked.shape
    free = ~blocked.copy()
    free.flat[target] = True
    d = np.full(ny * nx, -1, dtype=np.int64)
    d[target] = 0
    todo = deque([target])
    while todo:
        c = todo.popleft()
        i, j = divmod(c, nx)
        for di, dj in ((0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (1, -1), (-1, 1), (-1, -1)):
            a, b = i + di, j + dj
            if not (0 <= a < ny and 0 <= b < nx) or not free[a, b] or d[a * nx + b] >= 0:
                continue
            if di and dj and not (free[i + di, j] and free[i, j + dj]):
                continue
            d[a * nx + b] = d[c] + 1
            todo.append(a * nx + b)
    return d


def random_map(g: np.random.Generator, ny: int, nx: int, share: float) -> np.ndarray:
    return g.random((ny, nx)) < share


@pytest.mark.parametrize("seed", range(6))
def test_a_whole_field_is_the_breadth_first_distance(seed):
    g = np.random.default_rng(seed)
    ny, nx = int(g.integers(1, 40)), int(g.integers(1, 40))
    blocked = random_map(g, ny, nx, [0.0, 0.2, 0.4][seed % 3])
    for target in g.integers(0, ny * nx, 5):
        field = np.empty(ny * nx, dtype=np.int32)
        bfs_field(blocked, int(target), field, np.empty(ny * nx, dtype=np.int64))
        assert np.array_equal(field, reference_bfs(blocked, int(target)))


def _rect(g: np.random.Generator, ny: int, nx: int, cell: float) -> np.ndarray:
    x, y = g.uniform(0, nx * cell), g.uniform(0, ny * cell)
    return np.array([1.0, x, y, x + g.uniform(0.5, 6.0), y + g.uniform(0.5, 6.0)])


@pytest.mark.parametrize("seed", range(12))
def test_lazy_fields_rebuild_when_whole_ones_would_and_agree_with_them_wherever_they_are_read(seed):
    """Random marks and queries on a few fields. Whole fields (the reference) are rebuilt on the rule
    the engine has always used: target cell moved, or the cell asked about unreachable or farther
    than the trust after cells were blocked. The lazy ones must be rebuilt at the same queries, hold
    the whole field's value wherever they have reached, and have reached every cell a descent from
    the cell asked about reads."""
    g = np.random.default_rng(seed)
    ny, nx, cell, inflate = int(g.integers(8, 45)), int(g.integers(8, 45)), 2.0, 1.5
    nf = 3
    blocked = np.zeros((ny, nx), dtype=np.bool_)
    for _ in range(int(g.integers(0, 6))):
        mark_obstacle(blocked, _rect(g, ny, nx, cell), cell, inflate, np.zeros((0, ny * nx), np.int32), np.zeros(0, np.int64),
                      np.zeros(0, np.bool_))
    # the lazy fields (the engine's arrays)
    fields = np.zeros((nf, ny * nx), dtype=np.int32)
    trust = -np.ones(nf, dtype=np.int64)
    tcs = -np.ones(nf, dtype=np.int64)
    levels = np.zeros(nf, dtype=np.int64)
    done = np.zeros(nf, dtype=np.bool_)
    pending = np.zeros(nf, dtype=np.bool_)
    queue = np.empty(ny * nx, dtype=np.int64)
    # the whole fields
    whole = np.zeros((nf, ny * nx), dtype=np.int64)
    wtrust = -np.ones(nf, dtype=np.int64)
    wtc = -np.ones(nf, dtype=np.int64)
    rebuilds = 0
    targets = [int(v) for v in g.integers(0, ny * nx, nf)]
    for step in range(300):
        if g.random() < 0.15:
            before = blocked.copy()
            mark_obstacle(blocked, _rect(g, ny, nx, cell), cell, inflate, fields, trust, pending)
            for c in np.flatnonzero(blocked.ravel() & ~before.ravel()):
                for f in range(nf):
                    if wtrust[f] >= 0 and whole[f, c] >= 0:
                        wtrust[f] = min(wtrust[f], whole[f, c])
            continue
        f = int(g.integers(nf))
        if g.random() < 0.1:
            targets[f] = int(g.integers(ny * nx))
        tc, q = targets[f], int(g.integers(ny * nx))
        here = whole[f, q]
        expect = bool(wtc[f] != tc or wtrust[f] < 0 or (wtrust[f] < EXACT and (here < 0 or here > wtrust[f])))
        if expect:
            whole[f] = reference_bfs(blocked, tc)
            wtrust[f], wtc[f] = EXACT, tc
            rebuilds += 1
        assert field_ready(blocked, fields, trust, tcs, levels, done, pending, f, tc, q, queue) == expect, step
        lazy, full = fields[f].astype(np.int64), whole[f]
        reached = lazy >= 0
        assert np.array_equal(lazy[reached], full[reached])
        # a descent from q reads q's neighbours, and cells no farther than q
        qi, qj = divmod(q, nx)
        near = [a * nx + b for a in range(max(0, qi - 1), min(ny, qi + 2)) for b in range(max(0, qj - 1), min(nx, qj + 2))]
        if full[q] >= 0:
            within = (full >= 0) & (full <= full[q])
            assert np.array_equal(lazy[within], full[within])
        else:
            assert all((lazy[n] >= 0) == (full[n] >= 0) for n in near)
    assert rebuilds >= 5
