"""The navigation grid: sensed debris rasterised onto cells, and breadth-first distance fields.

The engine steers around debris it has sensed with these; the generator uses the same code to
check that every robot and part of a scenario it makes can reach the goal. A grid covers the world
with square cells of side ``cell``; cell ``(i, j)`` (row ``i`` along y, column ``j`` along x) has
its centre at ``((j + 0.5) * cell, (i + 0.5) * cell)``. A cell is blocked when its centre lies
within ``inflate`` of an obstacle (``inflate`` = the body's clearance plus half a cell).

Fields are 8-connected breadth-first step counts from a target cell (-1: unreachable). A whole
one (:func:`bfs_field`) costs O(cells); the engine builds them lazily (:func:`field_ready`): only
as far from the target as a robot asks, and, rebuilt after debris was sensed, only beyond the
distances that debris cannot have changed. The distances it reads are, every time, those of whole
fields built at the same moments. Steering descends them (see
:mod:`rescuebots.engine.phases.navigation`).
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
def mark_obstacle(blocked: np.ndarray, ob: np.ndarray, cell: float, inflate: float, fields: np.ndarray, trust: np.ndarray,
                  pending: np.ndarray) -> None:
    """Block the cells of ``blocked`` (ny, nx) whose centres lie within ``inflate`` of obstacle ``ob``.

    Fields built before stay exact for every cell whose distance is at most the smallest distance
    of a newly blocked cell (a shortest path from such a cell runs through strictly smaller
    distances only, so it meets none of them). ``trust[f]`` is lowered to that bound for each
    field row ``f`` of ``fields`` (nf, ny * nx) over the cells the field has reached; a newly
    blocked cell it has not reached yet sets ``pending[f]`` (see :func:`field_ready`). Pass empty
    arrays when there are no fields.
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
                    if trust[f] < 0:
                        continue  # never built
                    v = fields[f, c]
                    if v >= 0 and v < trust[f]:
                        trust[f] = v
                    elif v == UNREACHED:
                        pending[f] = True


#: Field values besides distances: a cell free when the field was built, not reached (yet), and a
#: cell blocked when it was built (the field's own copy of the map it is built on).
UNREACHED, WALL = -1, -2


@njit(cache=True)
def bfs_init(blocked: np.ndarray, target: int, field: np.ndarray) -> None:
    """Start a field toward ``target`` on the map ``blocked`` (ny, nx): level 0 is the target (free
    even if blocked); every other cell :data:`UNREACHED` or :data:`WALL`."""
    ny, nx = blocked.shape
    for i in range(ny):
        for j in range(nx):
            field[i * nx + j] = WALL if blocked[i, j] else UNREACHED
    field[target] = 0


@njit(cache=True)
def bfs_keep(blocked: np.ndarray, target: int, field: np.ndarray, keep: int) -> int:
    """Restart a field toward ``target`` on the map ``blocked`` (ny, nx) now, keeping the distances
    up to ``keep`` (those no cell blocked since can have changed: below the trust); returns the
    complete level, ``keep`` (at least 0: the target)."""
    ny, nx = blocked.shape
    for i in range(ny):
        for j in range(nx):
            k = i * nx + j
            v = field[k]
            if k == target:
                continue
            if blocked[i, j]:
                field[k] = WALL
            elif v < 0 or v > keep:
                field[k] = UNREACHED
    return max(keep, 0)


@njit(cache=True)
def bfs_grow(field: np.ndarray, ny: int, nx: int, target: int, level: int, stop: int, blocked: np.ndarray, trust: int,
             queue: np.ndarray):
    """Grow a field, level by level, from its complete level ``level``, on the map it was built on
    (its own :data:`WALL` cells), until cell ``stop`` is reached (-1: never), the level reaches
    ``trust``, or no cell is left to reach. 8-connected; a diagonal step may not cut the corner
    between two cells of which one is a wall.

    A cell reached that ``blocked`` (the map now) blocks was blocked after the field was built:
    ``trust`` is lowered to its distance (see :func:`mark_obstacle`).

    Returns:
        ``(level, done, trust)``: the last complete level (every cell up to it reached, none
        beyond), whether every reachable cell is reached, and the trust.
    """
    now = blocked.reshape(ny * nx)  # (a view)
    # the frontier: the cells of the last complete level (within `level` cells of the target)
    ti = target // nx
    tj = target - ti * nx
    n = 0
    for i in range(max(0, ti - level), min(ny - 1, ti + level) + 1):
        for j in range(max(0, tj - level), min(nx - 1, tj + level) + 1):
            if field[i * nx + j] == level:
                queue[n] = i * nx + j
                n += 1
    head = 0
    tail = n
    while head < tail:
        if (stop >= 0 and field[stop] >= 0) or level >= trust:
            return level, False, trust
        end = tail
        nd = level + 1
        while head < end:
            c = queue[head]
            head += 1
            i = c // nx
            j = c - i * nx
            right = j + 1 < nx
            left = j > 0
            up = i + 1 < ny
            down = i > 0
            # a diagonal step may not cut the corner of a wall
            r_ = right and field[c + 1] != WALL
            l_ = left and field[c - 1] != WALL
            u_ = up and field[c + nx] != WALL
            d_ = down and field[c - nx] != WALL
            for e, ok in ((c + 1, right), (c - 1, left), (c + nx, up), (c - nx, down),
                          (c + nx + 1, u_ and r_), (c + nx - 1, u_ and l_), (c - nx + 1, d_ and r_), (c - nx - 1, d_ and l_)):
                if ok and field[e] == UNREACHED:
                    field[e] = nd
                    queue[tail] = e
                    tail += 1
                    if now[e] and nd < trust:
                        trust = nd  # blocked since the field was built
        if tail > end:
            level = nd
    return level, True, trust


@njit(cache=True)
def bfs_field(blocked: np.ndarray, target: int, field: np.ndarray, queue: np.ndarray) -> None:
    """8-connected breadth-first distances (in steps) to ``target`` over free cells, whole.

    Diagonal moves may not cut the corner between two cells of which one is blocked.

    Args:
        blocked: bool (ny, nx); the target cell counts as free even if blocked.
        target: Flat index of the target cell.
        field: int32 (ny * nx,), filled with the distance of each cell, -1 where unreachable.
        queue: int64 (ny * nx,), scratch space.
    """
    ny, nx = blocked.shape
    bfs_init(blocked, target, field)
    bfs_grow(field, ny, nx, target, 0, -1, blocked, EXACT, queue)
    for k in range(ny * nx):
        if field[k] == WALL:
            field[k] = UNREACHED


@njit(cache=True)
def field_ready(blocked: np.ndarray, fields: np.ndarray, trust: np.ndarray, tcs: np.ndarray, levels: np.ndarray,
                done: np.ndarray, pending: np.ndarray, f: int, tc: int, q: int, queue: np.ndarray) -> bool:
    """Make field row ``f`` (toward cell ``tc``) ready to be descended from cell ``q``; True when it
    was (re)built.

    Fields are built lazily: only as far from the target as the cells asked about (a robot a few
    cells from a part needs a few levels of the part's field, not the whole world's). The answers
    are those of whole fields built at the same moments: a field is rebuilt when its target cell
    changed, or when it may no longer be exact at ``q`` (``q``'s distance beyond the trust that
    :func:`mark_obstacle` lowers, or ``q`` unreachable after cells were blocked); it is otherwise
    grown, on the map it was built on, until ``q``'s level is complete. ``levels[f]`` is the last
    complete level, ``done[f]`` whether the field is whole, ``pending[f]`` whether cells were blocked
    that it had not reached (their distances, found as it grows, lower the trust then).
    """
    ny, nx = blocked.shape
    field = fields[f]
    rebuilt = True
    if tcs[f] != tc or trust[f] < 0:
        bfs_init(blocked, tc, field)
        levels[f] = 0
    elif _stale(blocked, field, trust, tcs, levels, done, pending, f, q, queue):
        # rebuilt on the map now: the cells nearer than the trust keep their distances (a cell
        # blocked at distance d can only cut a corner of a step out of a cell at d - 1 or farther),
        # so only those beyond are searched again
        levels[f] = bfs_keep(blocked, tc, field, min(trust[f], levels[f]) - 1)
    else:
        rebuilt = False
    if rebuilt:
        tcs[f] = tc
        done[f] = False
        pending[f] = False
        trust[f] = EXACT
    if field[q] == UNREACHED and not done[f]:
        levels[f], done[f], trust[f] = bfs_grow(field, ny, nx, tcs[f], levels[f], q, blocked, EXACT, queue)
    if field[q] == WALL:
        # descending from a wall cell weighs all its neighbours: each must be reached, or unreachable
        qi = q // nx
        qj = q - qi * nx
        for i in range(max(0, qi - 1), min(ny - 1, qi + 1) + 1):
            for j in range(max(0, qj - 1), min(nx - 1, qj + 1) + 1):
                if field[i * nx + j] == UNREACHED and not done[f]:
                    levels[f], done[f], trust[f] = bfs_grow(field, ny, nx, tcs[f], levels[f], i * nx + j, blocked, EXACT, queue)
    return rebuilt


@njit(cache=True)
def _stale(blocked: np.ndarray, field: np.ndarray, trust: np.ndarray, tcs: np.ndarray, levels: np.ndarray,
           done: np.ndarray, pending: np.ndarray, f: int, q: int, queue: np.ndarray) -> bool:
    """Whether a whole field built when row ``f`` was would be rebuilt for cell ``q`` now: trust
    lowered (``< EXACT``) and ``q`` unreachable or farther than the trust. Grows the row as far as
    that takes."""
    ny, nx = blocked.shape
    if field[q] == UNREACHED and not done[f]:
        # q is beyond the complete levels (or unreachable): farther than a trust within them, else grow to know
        if trust[f] <= levels[f]:
            return True
        levels[f], done[f], trust[f] = bfs_grow(field, ny, nx, tcs[f], levels[f], q, blocked, trust[f], queue)
        if field[q] == UNREACHED:
            return trust[f] < EXACT  # farther than the trust, or unreachable
    if field[q] < 0:
        # q unreachable (a wall, or not reached by a whole field): stale once any reachable cell was
        # blocked; cells blocked beyond the complete levels are found by growing
        if trust[f] == EXACT and pending[f] and not done[f]:
            levels[f], done[f], trust[f] = bfs_grow(field, ny, nx, tcs[f], levels[f], -1, blocked, trust[f], queue)
        return trust[f] < EXACT
    # q reached: its distance is at most the complete level, and a trust above that level + 1 only
    # rises once cells beyond it are reached, never below q's distance
    return field[q] > trust[f]


def blocked_grid(obs: np.ndarray, width: float, height: float, cell: float, inflate: float) -> np.ndarray:
    """All obstacles of ``obs`` (n, 5) rasterised: bool array (ny, nx)."""
    ny, nx = grid_shape(width, height, cell)
    blocked = np.zeros((ny, nx), dtype=np.bool_)
    nofields = np.zeros((0, ny * nx), dtype=np.int32)
    notrust = np.zeros(0, dtype=np.int64)
    for k in range(obs.shape[0]):
        mark_obstacle(blocked, obs[k], cell, inflate, nofields, notrust, np.zeros(0, dtype=np.bool_))
    return blocked


def unreachable(s: "Scenario", *, back_out: bool = True) -> tuple[str, int] | None:
    """The first robot or part of ``s`` that cannot reach the goal through the static debris.

    Reachability is on the navigation grid the engine itself uses (cell ``protocol.nav_cell``,
    debris inflated by the largest body radius plus half a cell), with the whole map known: a body
    cut off here is cut off in every mission. The validator refuses such a scenario, and the
    generator never makes one.

    A body reaches the goal when its own cell does, or, with ``back_out`` (the validator's rule),
    when its own cell is blocked (it stands in the inflated margin of debris, though clear of the
    debris itself) and one of its eight neighbouring cells reaches the goal: the engine's
    navigation treats such a body's own cell as free and steps out to the best neighbour
    (MODEL.md 2; :func:`field_ready` grows a field to every neighbour of a blocked cell, and
    :func:`rescuebots.engine.phases.navigation.descend` goes down from it to any neighbour the
    field reaches). A free cell cut off from the goal stays cut off. Without ``back_out`` (the
    generator's stricter placement) the body's own cell must reach the goal.

    Returns:
        ``("robots", i)`` or ``("parts", j)``, or None when every body can reach the goal.
    """
    blocked, fieldv, cell = _goal_grid(s, None)
    ny, nx = blocked.shape
    for group, bodies in (("robots", s.robots), ("parts", s.parts)):
        for i, body in enumerate(bodies):
            q = cell_of(body.position[0], body.position[1], cell, ny, nx)
            if fieldv[q] >= 0:
                continue
            qi, qj = divmod(q, nx)
            if back_out and blocked[qi, qj] and (fieldv.reshape(ny, nx)[max(0, qi - 1):qi + 2, max(0, qj - 1):qj + 2] >= 0).any():
                continue
            return group, i
    return None


def _goal_grid(s: "Scenario", clearance: float | None) -> tuple[np.ndarray, np.ndarray, float]:
    """The blocked cells (ny, nx) of the navigation grid over all the static debris of ``s``, the
    distance field to the goal on it (ny * nx,), and the cell size (see :func:`goal_field`)."""
    from rescuebots.model.geometry import pack_obstacles

    obs = pack_obstacles(s)
    if clearance is None:
        clearance = max([r.radius for r in s.robots] + [p.radius for p in s.parts])
    cell = s.protocol.nav_cell
    blocked = blocked_grid(obs, s.world.width, s.world.height, cell, clearance + 0.5 * cell)
    ny, nx = blocked.shape
    fieldv = np.empty(ny * nx, dtype=np.int32)
    bfs_field(blocked, cell_of(s.goal.position[0], s.goal.position[1], cell, ny, nx), fieldv, np.empty(ny * nx, dtype=np.int64))
    return blocked, fieldv, cell


def goal_field(s: "Scenario", clearance: float | None = None) -> tuple[np.ndarray, float, int, int]:
    """The navigation grid's distance field to the goal of ``s`` through its static debris, with
    the whole map known (see :func:`unreachable`).

    Args:
        clearance: The debris inflation less half a cell (default: the largest body radius of ``s``).

    Returns:
        ``(field, cell, ny, nx)``: steps in cells from each cell (ny * nx,), -1 where cut off; look
        a point up with :func:`cell_of`.
    """
    blocked, fieldv, cell = _goal_grid(s, clearance)
    ny, nx = blocked.shape
    return fieldv, cell, ny, nx
