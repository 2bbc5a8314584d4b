"""The navigation grid: sensed debris rasterised onto cells, and breadth-first distance fields.

The engine steers around debris it has sensed with these; the generator uses the same code to
check that every robot and part of a scenario it makes can reach the goal. A grid covers the world
with square cells of side ``cell``; cell ``(i, j)`` (row ``i`` along y, column ``j`` along x) has
its centre at ``((j + 0.5) * cell, (i + 0.5) * cell)``. A cell is blocked when its centre lies
within ``inflate`` of an obstacle (``inflate`` = the body's clearance plus half a cell).

Fields are 8-connected breadth-first step counts from a target cell (-1: unreachable), computed
in O(cells). Steering descends them (see :mod:`rescuebots.engine.kernel`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.model.geometry import point_obstacle_distance


def grid_shape(width: float, height: float, cell: float) -> tuple[int, int]:
    """Rows and columns of the grid over a ``width`` x ``height`` world."""
    return max(1, int(math.ceil(height / cell))), max(1, int(math.ceil(width / cell)))


@njit(cache=True)
def cell_of(x: float, y: float, cell: float, ny: int, nx: int) -> int:
    """Flat index ``i * nx + j`` of the cell holding point ``(x, y)`` (clamped to the grid)."""
    j = min(max(int(x / cell), 0), nx - 1)
    i = min(max(int(y / cell), 0), ny - 1)
    return i * nx + j


@njit(cache=True)
def mark_obstacle(blocked: np.ndarray, ob: np.ndarray, cell: float, inflate: float) -> None:
    """Block the cells of ``blocked`` (ny, nx) whose centres lie within ``inflate`` of obstacle ``ob``."""
    ny, nx = blocked.shape
    if ob[0] == 0:
        x0, y0, x1, y1 = ob[1] - ob[3], ob[2] - ob[3], ob[1] + ob[3], ob[2] + ob[3]
    else:
        x0, y0, x1, y1 = ob[1], ob[2], ob[3], ob[4]
    j0 = max(0, int((x0 - inflate) / cell) - 1)
    j1 = min(nx - 1, int((x1 + inflate) / cell) + 1)
    i0 = max(0, int((y0 - inflate) / cell) - 1)
    i1 = min(ny - 1, int((y1 + inflate) / cell) + 1)
    for i in range(i0, i1 + 1):
        cy = (i + 0.5) * cell
        for j in range(j0, j1 + 1):
            if point_obstacle_distance((j + 0.5) * cell, cy, ob) < inflate:
                blocked[i, j] = True


@njit(cache=True)
def bfs_field(blocked: np.ndarray, target: int, field: np.ndarray, queue: np.ndarray) -> None:
    """8-connected breadth-first distances (in steps) to ``target`` over free cells.

    Args:
        blocked: bool (ny, nx); the target cell counts as free even if blocked.
        target: Flat index of the target cell.
        field: int32 (ny * nx,), filled with the distance of each cell, -1 where unreachable.
        queue: int64 (ny * nx,), scratch space.
    """
    ny, nx = blocked.shape
    field[:] = -1
    field[target] = 0
    head = 0
    tail = 1
    queue[0] = target
    while head < tail:
        c = queue[head]
        head += 1
        ci = c // nx
        cj = c - ci * nx
        nd = field[c] + 1
        for di in range(-1, 2):
            i = ci + di
            if i < 0 or i >= ny:
                continue
            for dj in range(-1, 2):
                j = cj + dj
                if j < 0 or j >= nx or (di == 0 and dj == 0):
                    continue
                n = i * nx + j
                if field[n] >= 0 or blocked[i, j]:
                    continue
                if di != 0 and dj != 0 and (blocked[ci, j] or blocked[i, cj]):
                    continue  # no corner cutting between two blocked cells
                field[n] = nd
                queue[tail] = n
                tail += 1


def blocked_grid(obs: np.ndarray, width: float, height: float, cell: float, inflate: float) -> np.ndarray:
    """All obstacles of ``obs`` (n, 5) rasterised: bool array (ny, nx)."""
    ny, nx = grid_shape(width, height, cell)
    blocked = np.zeros((ny, nx), dtype=np.bool_)
    for k in range(obs.shape[0]):
        mark_obstacle(blocked, obs[k], cell, inflate)
    return blocked
