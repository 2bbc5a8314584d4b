"""Uniform grids, so that what is near a robot is found without looking at everything (ours).

Large teams (hundreds of robots, thousands of parts) would otherwise cost each robot a look at
every part, obstacle and robot each step. A grid of square cells at least as wide as the largest
distance asked about holds the items of each cell (``start``, (cells + 1,); ``items``, by cell);
a question about a point then looks at its own cell and the eight next to it. Small counts get a
single cell, and the callers then take their old direct path. The answers are
exactly those of a look at everything: the grids only skip what cannot be near, and callers that
care about order take the candidates in index order.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


#: Below this many items a grid is one cell: looking at everything is then the cheaper way.
GRID_MIN = 64


@njit(cache=True, error_model="numpy")
def grid_shape(W: float, H: float, reach: float, n: int):
    """``(cell, nx, ny)``: cells at least ``reach`` wide over a ``W`` x ``H`` world, no more than about
    4 ``n``; a single cell when ``n`` is below :data:`GRID_MIN`."""
    if n < GRID_MIN:
        return max(W, H, reach, 1e-9), 1, 1
    cell = max(reach, math.sqrt(W * H / max(4 * n, 16)), 1e-9)
    return cell, max(1, int(math.ceil(W / cell))), max(1, int(math.ceil(H / cell)))


@njit(cache=True, error_model="numpy")
def cell_index(v: float, cell: float, n: int) -> int:
    """The cell of coordinate ``v`` along an axis of ``n`` cells (clamped to the grid)."""
    if n == 1:
        return 0  # a one-cell grid (small counts): no division on the hot path
    return min(max(int(v / cell), 0), n - 1)


@njit(cache=True, error_model="numpy", inline="always")
def block(x: float, y: float, reach: float, cell: float, nx: int, ny: int):
    """``(gx0, gx1, gy0, gy1)``: the block of cells within ``reach`` of (x, y), on each axis."""
    return (cell_index(x - reach, cell, nx), cell_index(x + reach, cell, nx),
            cell_index(y - reach, cell, ny), cell_index(y + reach, cell, ny))


@njit(cache=True, error_model="numpy", inline="always")
def around(x: float, y: float, cell: float, nx: int, ny: int):
    """``(gx0, gx1, gy0, gy1)``: the cell of (x, y) and the eight next to it (clamped to the grid),
    inclusive on each axis; with cells at least as wide as the distance asked about, all that can be near."""
    cx = cell_index(x, cell, nx)
    cy = cell_index(y, cell, ny)
    return max(cx - 1, 0), min(cx + 1, nx - 1), max(cy - 1, 0), min(cy + 1, ny - 1)


@njit(cache=True, error_model="numpy")
def bin_points(x: np.ndarray, y: np.ndarray, n: int, cell: float, nx: int, ny: int, start: np.ndarray, items: np.ndarray,
               fill: np.ndarray, tag: np.ndarray, skip: int) -> None:
    """Bin points 0 .. n-1 at (x, y) into the grid, but those ``i`` whose ``tag[i]`` (n,) is ``skip``:
    cell ``k`` holds ``items[start[k]:start[k + 1]]``, in index order. (Every point: a ``skip`` no tag
    has, such as -1 for a state or a status.)

    ``start`` and ``fill`` are scratch of at least nx * ny + 1 elements, ``items`` of at least ``n``.
    """
    nc = nx * ny
    start[: nc + 1] = 0
    for i in range(n):
        if tag[i] == skip:
            continue
        start[cell_index(y[i], cell, ny) * nx + cell_index(x[i], cell, nx) + 1] += 1
    for k in range(nc):
        start[k + 1] += start[k]
    fill[:nc] = start[:nc]
    for i in range(n):
        if tag[i] == skip:
            continue
        k = cell_index(y[i], cell, ny) * nx + cell_index(x[i], cell, nx)
        items[fill[k]] = i
        fill[k] += 1


@njit(cache=True, error_model="numpy")
def bin_boxes(bb: np.ndarray, cell: float, nx: int, ny: int):
    """Bin boxes (n, 4) [x0, y0, x1, y1] into every cell they overlap; returns ``(start, items)``."""
    nc = nx * ny
    start = np.zeros(nc + 1, dtype=np.int64)
    for k in range(bb.shape[0]):
        for gy in range(cell_index(bb[k, 1], cell, ny), cell_index(bb[k, 3], cell, ny) + 1):
            for gx in range(cell_index(bb[k, 0], cell, nx), cell_index(bb[k, 2], cell, nx) + 1):
                start[gy * nx + gx + 1] += 1
    for k in range(nc):
        start[k + 1] += start[k]
    items = np.zeros(max(start[nc], 1), dtype=np.int64)
    fill = start[:nc].copy()
    for k in range(bb.shape[0]):
        for gy in range(cell_index(bb[k, 1], cell, ny), cell_index(bb[k, 3], cell, ny) + 1):
            for gx in range(cell_index(bb[k, 0], cell, nx), cell_index(bb[k, 2], cell, nx) + 1):
                g = gy * nx + gx
                items[fill[g]] = k
                fill[g] += 1
    return start, items


@njit(cache=True, error_model="numpy")
def block_edge(x: float, y: float, gx0: int, gx1: int, gy0: int, gy1: int, cell: float, nx: int, ny: int) -> float:
    """How far (x, y) is from the edge of the block of cells ``gx0..gx1`` x ``gy0..gy1`` (inf where the
    block reaches the world's border): every item outside the block is at least that far."""
    edge = np.inf
    if gx0 > 0:
        edge = min(edge, x - gx0 * cell)
    if gx1 < nx - 1:
        edge = min(edge, (gx1 + 1) * cell - x)
    if gy0 > 0:
        edge = min(edge, y - gy0 * cell)
    if gy1 < ny - 1:
        edge = min(edge, (gy1 + 1) * cell - y)
    return edge


@njit(cache=True, error_model="numpy")
def sort_small(a: np.ndarray, n: int) -> None:
    """Sort ``a[:n]`` in place (insertion sort: the candidate lists are short)."""
    for i in range(1, n):
        v = a[i]
        k = i - 1
        while k >= 0 and a[k] > v:
            a[k + 1] = a[k]
            k -= 1
        a[k + 1] = v
