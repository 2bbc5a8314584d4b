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
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from rescuebots.model.geometry import point_obstacle_distance

if TYPE_CHECKING:
    from rescuebots.model.scenario import Scenario


def grid_shape(width: float, height: float, cell: float) -> tuple[int, int]:
    """Rows and columns of the grid over a ``width`` x ``height`` world."""
    return max(1, int(math.ceil(height / cell))), max(1, int(math.ceil(width / cell)))


@njit(cache=True)
def cell_of(x: float, y: float, cell: float, ny: int, nx: int) -> int:
    """Flat index ``i * nx + j`` of the cell holding point ``(x, y)`` (clamped to the grid)."""
    j = min(max(int(x / cell), 0), nx - 1)
    i = min(max(int(y / cell), 0), ny - 1)
    return i * nx + j


#: ``trust`` value of a field that nothing has changed since it was built.
EXACT = 1 << 40


@njit(cache=True)
def mark_obstacle(blocked: np.ndarray, ob: np.ndarray, cell: float, inflate: float, fields: np.ndarray, trust: np.ndarray) -> None:
    """Block the cells of ``blocked`` (ny, nx) whose centres lie within ``inflate`` of obstacle ``ob``.

    Fields built before stay exact for every cell whose distance is at most the smallest distance
    of a newly blocked cell (a shortest path from such a cell runs through strictly smaller
    distances only, so it meets none of them). ``trust[f]`` is lowered to that bound for each
    field row ``f`` of ``fields`` (nf, ny * nx); pass empty arrays when there are no fields.
    """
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
            if not blocked[i, j] and point_obstacle_distance((j + 0.5) * cell, cy, ob) < inflate:
                blocked[i, j] = True
                c = i * nx + j
                for f in range(trust.shape[0]):
                    v = fields[f, c]
                    if v >= 0 and v < trust[f]:
                        trust[f] = v


@njit(cache=True)
def bfs_field(blocked: np.ndarray, target: int, field: np.ndarray, queue: np.ndarray) -> None:
    """8-connected breadth-first distances (in steps) to ``target`` over free cells.

    Diagonal moves may not cut the corner between two cells of which one is blocked.

    Args:
        blocked: bool (ny, nx); the target cell counts as free even if blocked.
        target: Flat index of the target cell.
        field: int32 (ny * nx,), filled with the distance of each cell, -1 where unreachable.
        queue: int64 (ny * nx,), scratch space.
    """
    ny, nx = blocked.shape
    w2 = nx + 2
    # padded copy: -2 blocked or border, -1 free and not reached yet
    d = np.full((ny + 2) * w2, -2, dtype=np.int32)
    for i in range(ny):
        row = (i + 1) * w2 + 1
        for j in range(nx):
            if not blocked[i, j]:
                d[row + j] = -1
    ti = target // nx
    t0 = (ti + 1) * w2 + (target - ti * nx) + 1
    d[t0] = 0
    queue[0] = t0
    head = 0
    tail = 1
    while head < tail:
        c = queue[head]
        head += 1
        nd = d[c] + 1
        e = c + 1
        if d[e] == -1:
            d[e] = nd
            queue[tail] = e
            tail += 1
        e = c - 1
        if d[e] == -1:
            d[e] = nd
            queue[tail] = e
            tail += 1
        e = c + w2
        if d[e] == -1:
            d[e] = nd
            queue[tail] = e
            tail += 1
        e = c - w2
        if d[e] == -1:
            d[e] = nd
            queue[tail] = e
            tail += 1
        # diagonals, without cutting a blocked corner
        right = d[c + 1] != -2
        left = d[c - 1] != -2
        up = d[c + w2] != -2
        down = d[c - w2] != -2
        if up and right and d[c + w2 + 1] == -1:
            d[c + w2 + 1] = nd
            queue[tail] = c + w2 + 1
            tail += 1
        if up and left and d[c + w2 - 1] == -1:
            d[c + w2 - 1] = nd
            queue[tail] = c + w2 - 1
            tail += 1
        if down and right and d[c - w2 + 1] == -1:
            d[c - w2 + 1] = nd
            queue[tail] = c - w2 + 1
            tail += 1
        if down and left and d[c - w2 - 1] == -1:
            d[c - w2 - 1] = nd
            queue[tail] = c - w2 - 1
            tail += 1
    for i in range(ny):
        row = (i + 1) * w2 + 1
        for j in range(nx):
            v = d[row + j]
            field[i * nx + j] = v if v >= 0 else -1


def blocked_grid(obs: np.ndarray, width: float, height: float, cell: float, inflate: float) -> np.ndarray:
    """All obstacles of ``obs`` (n, 5) rasterised: bool array (ny, nx)."""
    ny, nx = grid_shape(width, height, cell)
    blocked = np.zeros((ny, nx), dtype=np.bool_)
    nofields = np.zeros((0, ny * nx), dtype=np.int32)
    notrust = np.zeros(0, dtype=np.int64)
    for k in range(obs.shape[0]):
        mark_obstacle(blocked, obs[k], cell, inflate, nofields, notrust)
    return blocked


def unreachable(s: "Scenario") -> tuple[str, int] | None:
    """The first robot or part of ``s`` that cannot reach the goal through the static debris.

    Reachability is on the navigation grid the engine itself uses (cell ``protocol.nav_cell``,
    debris inflated by the largest body radius plus half a cell), with the whole map known: a body
    cut off here is cut off in every mission. The validator refuses such a scenario, and the
    generator never makes one.

    Returns:
        ``("robots", i)`` or ``("parts", j)``, or None when every body can reach the goal.
    """
    from rescuebots.model.geometry import pack_obstacles

    obs = pack_obstacles(s)
    clearance = max([r.radius for r in s.robots] + [p.radius for p in s.parts])
    cell = s.protocol.nav_cell
    blocked = blocked_grid(obs, s.world.width, s.world.height, cell, clearance + 0.5 * cell)
    ny, nx = blocked.shape
    fieldv = np.empty(ny * nx, dtype=np.int32)
    bfs_field(blocked, cell_of(s.goal.position[0], s.goal.position[1], cell, ny, nx), fieldv, np.empty(ny * nx, dtype=np.int64))
    for group, bodies in (("robots", s.robots), ("parts", s.parts)):
        for i, body in enumerate(bodies):
            if fieldv[cell_of(body.position[0], body.position[1], cell, ny, nx)] < 0:
                return group, i
    return None
