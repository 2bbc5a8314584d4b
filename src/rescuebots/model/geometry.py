"""Geometry of the site, shared by the validator (Python) and the engine (compiled).

Static obstacles are packed as rows of a float64 array of shape (n, 5):
``[kind, a, b, c, d]`` with kind 0 a circle (centre ``a, b``, radius ``c``) and kind 1 an
axis-aligned rectangle (corners ``a, b`` and ``c, d``). Each function here is compiled with numba
and callable from Python, so the rules the validator applies are the engine's own.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable

import numpy as np
from numba import njit

if TYPE_CHECKING:
    from rescuebots.model.scenario import Scenario

CIRCLE = 0
RECT = 1


@njit(cache=True, inline="always")
def point_obstacle_distance(x: float, y: float, ob: np.ndarray) -> float:
    """Distance from a point to an obstacle's boundary, negative inside.

    Args:
        x, y: The point (units).
        ob: One packed obstacle row, shape (5,).
    """
    if ob[0] == CIRCLE:
        ex = x - ob[1]
        ey = y - ob[2]
        return math.sqrt(ex * ex + ey * ey) - ob[3]
    dx = max(ob[1] - x, 0.0, x - ob[3])
    dy = max(ob[2] - y, 0.0, y - ob[4])
    if dx > 0.0 or dy > 0.0:
        return math.sqrt(dx * dx + dy * dy)
    return -min(x - ob[1], ob[3] - x, y - ob[2], ob[4] - y)


@njit(cache=True)
def circle_hits_obstacles(x: float, y: float, r: float, obs: np.ndarray) -> bool:
    """Whether a disc of radius ``r`` at ``(x, y)`` overlaps any obstacle of ``obs`` (n, 5)."""
    for k in range(obs.shape[0]):
        if point_obstacle_distance(x, y, obs[k]) < r:
            return True
    return False


@njit(cache=True)
def point_segment_distance(px: float, py: float, x0: float, y0: float, x1: float, y1: float) -> float:
    """Distance from point ``(px, py)`` to the segment ``(x0, y0)-(x1, y1)``."""
    vx = x1 - x0
    vy = y1 - y0
    L2 = vx * vx + vy * vy
    t = 0.0
    if L2 > 0.0:
        t = ((px - x0) * vx + (py - y0) * vy) / L2
        t = min(1.0, max(0.0, t))
    ex = px - (x0 + t * vx)
    ey = py - (y0 + t * vy)
    return math.sqrt(ex * ex + ey * ey)


@njit(cache=True)
def _segments_cross(ax: float, ay: float, bx: float, by: float, cx: float, cy: float, dx: float, dy: float) -> bool:
    d1 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    d2 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax)
    d3 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)
    d4 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx)
    return (d1 * d2 < 0.0) and (d3 * d4 < 0.0)


@njit(cache=True)
def segment_obstacle_distance(x0: float, y0: float, x1: float, y1: float, ob: np.ndarray) -> float:
    """Smallest distance between a segment and an obstacle (0 when they touch or cross).

    Exact for both shapes: for a rectangle, the minimum over the segment's ends against the
    rectangle and the rectangle's corners against the segment, or 0 if the segment enters it.
    """
    if ob[0] == CIRCLE:
        return max(0.0, point_segment_distance(ob[1], ob[2], x0, y0, x1, y1) - ob[3])
    if point_obstacle_distance(x0, y0, ob) <= 0.0 or point_obstacle_distance(x1, y1, ob) <= 0.0:
        return 0.0
    ax, ay, bx, by = ob[1], ob[2], ob[3], ob[4]
    if (
        _segments_cross(x0, y0, x1, y1, ax, ay, bx, ay)
        or _segments_cross(x0, y0, x1, y1, bx, ay, bx, by)
        or _segments_cross(x0, y0, x1, y1, bx, by, ax, by)
        or _segments_cross(x0, y0, x1, y1, ax, by, ax, ay)
    ):
        return 0.0
    d = min(point_obstacle_distance(x0, y0, ob), point_obstacle_distance(x1, y1, ob))
    d = min(d, point_segment_distance(ax, ay, x0, y0, x1, y1))
    d = min(d, point_segment_distance(bx, ay, x0, y0, x1, y1))
    d = min(d, point_segment_distance(bx, by, x0, y0, x1, y1))
    d = min(d, point_segment_distance(ax, by, x0, y0, x1, y1))
    return d


def pack_obstacles(scenario: "Scenario") -> np.ndarray:
    """Pack a scenario's static obstacles.

    Returns:
        float64 array of shape (n_obstacles, 5), rows as described in the module docstring.
    """
    rows = np.zeros((len(scenario.obstacles), 5), dtype=np.float64)
    for k, ob in enumerate(scenario.obstacles):
        if ob.shape == "circle":
            rows[k] = (CIRCLE, ob.position[0], ob.position[1], ob.radius, 0.0)
        else:
            rows[k] = (RECT, ob.min[0], ob.min[1], ob.max[0], ob.max[1])
    return rows


def first_overlap(x: np.ndarray, y: np.ndarray, r: np.ndarray, exempt: np.ndarray | None = None) -> tuple[int, int] | None:
    """The first pair of discs that overlap: ``(i, j)`` with ``i < j`` and the smallest ``j``, then
    the smallest ``i``; None when no two overlap.

    Two discs overlap when their centres are closer than the sum of their radii (squared, as the
    engine's body test :func:`rescuebots.engine.phases.navigation.bodies_hit` compares them):
    discs that only touch do not. ``exempt`` (bool, one per disc) marks discs that may overlap one
    another (not the others). Vectorised in blocks of rows, so a few thousand bodies take a
    fraction of a second whatever their layout.
    """
    n = x.shape[0]
    best: tuple[int, int] | None = None
    rows = max(1, 2_000_000 // max(n, 1))
    cols = np.arange(n)
    for lo in range(0, n - 1, rows):
        hi = min(n - 1, lo + rows)
        i = np.arange(lo, hi)[:, None]
        dx = x[lo:hi, None] - x[None, :]
        dy = y[lo:hi, None] - y[None, :]
        rr = r[lo:hi, None] + r[None, :]
        hit = (dx * dx + dy * dy < rr * rr) & (cols[None, :] > i)
        if exempt is not None:
            hit &= ~(exempt[lo:hi, None] & exempt[None, :])
        if best is not None:
            hit &= cols[None, :] < best[1]  # only an earlier second disc can do better
        if hit.any():
            j = int(np.flatnonzero(hit.any(axis=0))[0])
            best = (lo + int(np.flatnonzero(hit[:, j])[0]), j)
    return best


def check_scenario_geometry(s: "Scenario", error: Callable[[tuple[object, ...], str], Exception]) -> None:
    """Refuse bodies outside the world or overlapping static debris, bodies overlapping one another
    at the start, and moving obstacles that start on a robot or a part.

    Bodies (MODEL.md 2): robots and parts are discs, and two bodies never overlap (closer than the
    sum of their radii; touching is allowed). Two parts never overlap, lying or pushed; a robot
    never stands on a part. Only with ``world.robot_collisions`` off (robots pass through one
    another, an idealised run) may two robots start overlapping; they still may not stand on a part.

    Args:
        s: The scenario (already checked field by field).
        error: Builds the exception to raise from a field path and a message.
    """
    W, H = s.world.width, s.world.height
    obs = pack_obstacles(s)

    def inside(loc: tuple[object, ...], x: float, y: float, r: float, what: str) -> None:
        if not (r <= x <= W - r and r <= y <= H - r):
            raise error(loc, f"{what} at [{x:g}, {y:g}] with radius {r:g} lies outside the world {W:g} x {H:g}")

    gx, gy = s.goal.position
    if not (0 <= gx <= W and 0 <= gy <= H):
        raise error(("goal", "position"), f"goal centre [{gx:g}, {gy:g}] lies outside the world {W:g} x {H:g}")
    for k, ob in enumerate(s.obstacles):
        if ob.shape == "rect" and not (0 <= ob.min[0] and 0 <= ob.min[1] and ob.max[0] <= W and ob.max[1] <= H):
            raise error(("obstacles", k), f"rectangle {ob.id!r} reaches outside the world {W:g} x {H:g}")
    groups = (("robots", s.robots, "robot"), ("parts", s.parts, "part"), ("dynamic_obstacles", s.dynamic_obstacles, "dynamic obstacle"))
    for group, items, what in groups:
        for i, it in enumerate(items):
            x, y = it.position
            inside((group, i, "position"), x, y, it.radius, f"{what} {it.id!r}")
            for k in range(obs.shape[0]):
                if point_obstacle_distance(x, y, obs[k]) < it.radius:
                    raise error(
                        (group, i, "position"),
                        f"{what} {it.id!r} at [{x:g}, {y:g}] overlaps static obstacle {s.obstacles[k].id!r}; move one of them",
                    )
    nr = len(s.robots)
    bodies = [*s.robots, *s.parts]
    pair = first_overlap(np.array([b.position[0] for b in bodies]), np.array([b.position[1] for b in bodies]),
                         np.array([b.radius for b in bodies]), None if s.world.robot_collisions else np.arange(len(bodies)) < nr)
    if pair is not None:
        i, j = pair
        a, b = bodies[i], bodies[j]
        group, what = ("robots", "robot") if j < nr else ("parts", "part")
        other = "robot" if i < nr else "part"
        gap = math.hypot(a.position[0] - b.position[0], a.position[1] - b.position[1])
        raise error((group, j - (0 if j < nr else nr), "position"),
                    f"{what} {b.id!r} at [{b.position[0]:g}, {b.position[1]:g}] overlaps {other} {a.id!r} at [{a.position[0]:g}, "
                    f"{a.position[1]:g}] (centres {gap:.3g} apart, radii {b.radius:g} + {a.radius:g}); bodies may not overlap: "
                    f"move one so that their centres are at least {a.radius + b.radius:g} apart")
    for k, d in enumerate(s.dynamic_obstacles):
        # a body under a moving obstacle at the start would turn it round, and hold it still, for ever
        for group, items, what in groups[:2]:
            for it in items:
                if math.hypot(it.position[0] - d.position[0], it.position[1] - d.position[1]) < it.radius + d.radius:
                    raise error(("dynamic_obstacles", k, "position"), f"moving obstacle {d.id!r} at [{d.position[0]:g}, {d.position[1]:g}] "
                                f"overlaps {what} {it.id!r} at the start; move one of them")
    for j, p in enumerate(s.parts):
        if math.hypot(p.position[0] - gx, p.position[1] - gy) < s.goal.radius:
            raise error(("parts", j, "position"), f"part {p.id!r} starts inside the goal; place it outside the goal circle")
