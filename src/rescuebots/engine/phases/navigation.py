"""Navigation and the geometry of moving (MODEL.md 2 and 3; ours where the paper is silent).

Straight at the target while the line is clear of known debris (inflated by the body's
clearance); otherwise down a breadth-first distance field over the known debris (known to the
team, or to the robot itself with ``communication.knowledge: own``: each map is a row of
``nav.known`` and ``nav.blocked``) on a grid of
``nav_cell`` cells (inflated by the largest body radius plus half a cell), looking up to
:data:`LOOKAHEAD` cells ahead. Fields are cached per target and rebuilt when the map or the
target's cell changes (built lazily, as far as the robots ask: :func:`rescuebots.model.grid.field_ready`).
On a grid of one cell (few obstacles) the debris is looked at directly, without the obstacles'
grid (:mod:`.spatial`). Moves never touch debris at any point (swept: :func:`blocked_move`), nor, with
``world.robot_collisions`` on, another robot or a pushed part (:func:`bodies_hit`): a blocked move slides up to 70 degrees either way
(:data:`SLIDE_C`, :data:`SLIDE_S`), else waits; bumping into debris reveals it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import C_FIELDS, DELIVERED, MOVING, MSG_MAP, PUSH, SC_CUR, SC_T, hyp, map_of, post_at
from rescuebots.model.geometry import (
    point_obstacle_distance,
    point_segment_distance,
    segment_obstacle_distance,
)
from rescuebots.engine.phases.spatial import bin_points, block, cell_index
from rescuebots.model.grid import cell_of, field_ready, mark_obstacle

#: Lookahead of field descent (cells).
LOOKAHEAD = 5
#: Slide directions tried when a move is blocked: 0, +-0.6 and +-1.2 rad off the heading.
SLIDE_C = np.cos(np.array([0.0, 0.6, -0.6, 1.2, -1.2]))
SLIDE_S = np.sin(np.array([0.0, 0.6, -0.6, 1.2, -1.2]))


@njit(cache=True, error_model="numpy")
def bboxes(obs: np.ndarray) -> np.ndarray:
    """Bounding boxes (n, 4) [x0, y0, x1, y1] of packed obstacles, for quick rejection."""
    bb = np.empty((obs.shape[0], 4))
    for k in range(obs.shape[0]):
        if obs[k, 0] == 0:
            bb[k, 0] = obs[k, 1] - obs[k, 3]
            bb[k, 1] = obs[k, 2] - obs[k, 3]
            bb[k, 2] = obs[k, 1] + obs[k, 3]
            bb[k, 3] = obs[k, 2] + obs[k, 3]
        else:
            bb[k, 0] = obs[k, 1]
            bb[k, 1] = obs[k, 2]
            bb[k, 2] = obs[k, 3]
            bb[k, 3] = obs[k, 4]
    return bb


@njit(cache=True, inline="always")
def far(x: float, y: float, margin: float, bb: np.ndarray, k: int) -> bool:
    """True when (x, y) is farther than ``margin`` from obstacle k's bounding box (so from it)."""
    return x < bb[k, 0] - margin or x > bb[k, 2] + margin or y < bb[k, 1] - margin or y > bb[k, 3] + margin


@njit(cache=True, error_model="numpy")
def los(x0: float, y0: float, x1: float, y1: float, clear: float, c, nav, m: int) -> bool:
    """Whether the segment keeps ``clear`` away from every obstacle known on debris map ``m``.

    Only the obstacles binned in cells the segment's ``clear``-wide band crosses are looked at (row
    by row of the obstacles' grid), so a long line costs its length, not the number of obstacles.
    """
    obs = c.obs
    bb = c.bb
    known = nav.known  # (read by row m: a row taken out would be an array argument, counted at every call)
    start = c.ostart
    items = c.oitems
    cell = c.ocell
    nx = c.onx
    ny = c.ony
    lx = min(x0, x1) - clear
    hx = max(x0, x1) + clear
    ly = min(y0, y1) - clear
    hy = max(y0, y1) + clear
    seg = (x0, y0, x1, y1)
    box = (lx, hx, ly, hy)
    dy = y1 - y0
    clear_line = True
    if nx * ny == 1:  # one cell (few obstacles): all of them, without the grid's indirection
        for k in range(obs.shape[0]):
            if _blocks_line(k, seg, clear, box, obs, bb, known, m):
                return False
        return True
    for gy in range(cell_index(ly, cell, ny), cell_index(hy, cell, ny) + 1):
        # the part of the segment within clear of this row of cells
        a = gy * cell - clear
        b = (gy + 1) * cell + clear
        tlo = 0.0
        thi = 1.0
        if abs(dy) > 1e-12:
            ta = (a - y0) / dy
            tb = (b - y0) / dy
            tlo = max(0.0, min(ta, tb))
            thi = min(1.0, max(ta, tb))
        if tlo > thi:
            continue
        xa = x0 + tlo * (x1 - x0)
        xb = x0 + thi * (x1 - x0)
        for gx in range(cell_index(min(xa, xb) - clear, cell, nx), cell_index(max(xa, xb) + clear, cell, nx) + 1):
            g = gy * nx + gx
            for e in range(start[g], start[g + 1]):
                if _blocks_line(items[e], seg, clear, box, obs, bb, known, m):
                    clear_line = False
                    break
            if not clear_line:
                break
        if not clear_line:
            break
    return clear_line


@njit(cache=True, error_model="numpy", inline="always")
def _blocks_line(k: int, seg: tuple[float, float, float, float], clear: float, box: tuple[float, float, float, float],
                 obs: np.ndarray, bb: np.ndarray, known: np.ndarray, m: int) -> bool:
    """Whether obstacle ``k``, known on map ``m`` (of ``known``, (maps, obstacles)), comes within ``clear`` of the
    segment ``seg`` (x0, y0, x1, y1; its box ``box``, (lx, hx, ly, hy), first)."""
    x0, y0, x1, y1 = seg
    lx, hx, ly, hy = box
    if not known[m, k] or hx < bb[k, 0] or lx > bb[k, 2] or hy < bb[k, 1] or ly > bb[k, 3]:
        return False
    return segment_obstacle_distance(x0, y0, x1, y1, obs[k]) < clear


@njit(cache=True, error_model="numpy")
def crossing(x0: float, y0: float, x1: float, y1: float, rad: float, rng: float, c, dyn) -> float:
    """The cost function's ``b``: obstacles (static and moving) within range ``rng`` of (x0, y0)
    that a body of radius ``rad`` would hit on the straight line to (x1, y1).

    The static ones are looked up on the obstacles' grid, in the cells within ``rng``; an obstacle
    binned in several of them is counted in the first (lowest row, then column) only.
    """
    obs = c.obs
    bb = c.bb
    b = 0.0
    if c.onx * c.ony == 1:  # one cell (few obstacles): all of them
        for k in range(obs.shape[0]):
            if _in_the_way(k, x0, y0, x1, y1, rad, rng, obs, bb):
                b += 1.0
    else:
        cell = c.ocell
        nx = c.onx
        ny = c.ony
        start = c.ostart
        items = c.oitems
        gx0, gx1, gy0, gy1 = block(x0, y0, rng, cell, nx, ny)
        for gy in range(gy0, gy1 + 1):
            for gx in range(gx0, gx1 + 1):
                g = gy * nx + gx
                for e in range(start[g], start[g + 1]):
                    k = items[e]
                    first = gx == max(gx0, cell_index(bb[k, 0], cell, nx)) and gy == max(gy0, cell_index(bb[k, 1], cell, ny))
                    if first and _in_the_way(k, x0, y0, x1, y1, rad, rng, obs, bb):
                        b += 1.0
    dx = dyn.dx
    dy = dyn.dy
    dr = c.dr
    for k in range(dx.shape[0]):
        if hyp(dx[k] - x0, dy[k] - y0) - dr[k] <= rng and point_segment_distance(dx[k], dy[k], x0, y0, x1, y1) < rad + dr[k]:
            b += 1.0
    return b


@njit(cache=True, error_model="numpy", inline="always")
def _in_the_way(k: int, x0: float, y0: float, x1: float, y1: float, rad: float, rng: float, obs: np.ndarray, bb: np.ndarray) -> bool:
    """Whether static obstacle ``k`` is within ``rng`` of (x0, y0) and a body of radius ``rad`` would hit it on the line to (x1, y1)."""
    if far(x0, y0, rng, bb, k) or point_obstacle_distance(x0, y0, obs[k]) > rng:
        return False
    return segment_obstacle_distance(x0, y0, x1, y1, obs[k]) < rad


@njit(cache=True, error_model="numpy", inline="always")
def _swept(k: int, x0: float, y0: float, x1: float, y1: float, rad: float, obs: np.ndarray, bb: np.ndarray) -> bool:
    """Whether a disc of radius ``rad`` moving from (x0, y0) to (x1, y1) touches static obstacle ``k``
    at any point of the move (its bounding box first)."""
    if max(x0, x1) < bb[k, 0] - rad or min(x0, x1) > bb[k, 2] + rad or max(y0, y1) < bb[k, 1] - rad or min(y0, y1) > bb[k, 3] + rad:
        return False
    ob = obs[k]
    if ob[0] == 0:  # a circle
        return point_segment_distance(ob[1], ob[2], x0, y0, x1, y1) < rad + ob[3]
    return capsule_meets_box(x0, y0, x1, y1, rad, ob[1], ob[2], ob[3], ob[4])


@njit(cache=True, error_model="numpy")
def capsule_meets_box(x0: float, y0: float, x1: float, y1: float, rad: float, ax: float, ay: float, bx: float, by: float) -> bool:
    """Whether the segment (x0, y0)-(x1, y1) comes closer than ``rad`` to the box [ax, bx] x [ay, by]:
    whether it meets the box grown by ``rad`` with rounded corners. The segment is clipped to the
    grown box (slabs); a clipped piece that reaches the box's cross (within [ax, bx] or [ay, by])
    meets it; any other lies in one corner square and is tested against that corner."""
    vx = x1 - x0
    vy = y1 - y0
    t0, t1 = _clip(x0, vx, ax - rad, bx + rad, 0.0, 1.0)
    t0, t1 = _clip(y0, vy, ay - rad, by + rad, t0, t1)
    if t0 > t1:
        return False
    u0, u1 = _clip(x0, vx, ax, bx, t0, t1)
    if u0 <= u1:
        return True
    u0, u1 = _clip(y0, vy, ay, by, t0, t1)
    if u0 <= u1:
        return True
    px = x0 + t0 * vx
    py = y0 + t0 * vy
    cx = ax if px < ax else bx
    cy = ay if py < ay else by
    return point_segment_distance(cx, cy, px, py, x0 + t1 * vx, y0 + t1 * vy) < rad


@njit(cache=True, error_model="numpy")
def _clip(p0: float, v: float, lo: float, hi: float, t0: float, t1: float):
    """The part [t0, t1] of the parameter range where p0 + t v lies in [lo, hi] (empty: t0 > t1)."""
    if v == 0.0:
        if p0 < lo or p0 > hi:
            return 1.0, 0.0
        return t0, t1
    a = (lo - p0) / v
    b = (hi - p0) / v
    if a > b:
        a, b = b, a
    return max(t0, a), min(t1, b)


@njit(cache=True, error_model="numpy", inline="always")
def debris_hit(x0: float, y0: float, x1: float, y1: float, rad: float, c) -> int:
    """The lowest index of the static obstacles a disc of radius ``rad`` touches on its way from
    (x0, y0) to (x1, y1) (a point when they are equal), or -1 (looked up on the obstacles' grid)."""
    obs = c.obs
    bb = c.bb
    hit = -1
    if c.onx * c.ony == 1:  # one cell (few obstacles): all of them, in index order
        for k in range(obs.shape[0]):
            if _swept(k, x0, y0, x1, y1, rad, obs, bb):
                return k
        return hit
    start = c.ostart
    items = c.oitems
    cell = c.ocell
    nx = c.onx
    ny = c.ony
    gx0, gx1, gy0, gy1 = block(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * hyp(x1 - x0, y1 - y0) + rad, cell, nx, ny)
    for gy in range(gy0, gy1 + 1):
        for gx in range(gx0, gx1 + 1):
            g = gy * nx + gx
            for e in range(start[g], start[g + 1]):
                k = items[e]
                if hit >= 0 and k > hit:
                    break  # a cell's items are in index order
                if _swept(k, x0, y0, x1, y1, rad, obs, bb):
                    hit = k
    return hit


@njit(cache=True, error_model="numpy", inline="always")
def blocked_move(x0: float, y0: float, x1: float, y1: float, rad: float, brad: float, me: int, own: int, c, rb, pt, dyn) -> int:
    """Whether a disc of radius ``rad`` can move from (x0, y0) to (x1, y1): swept, not only its end
    checked (MODEL.md 2: nothing passes through debris at any point of a move, at any speed), and,
    at radius ``brad``, clear of the other bodies (:func:`bodies_hit`, whose ``me`` and ``own`` these are).
    Returns -1 (free), the lowest index of the static obstacles it touches (:func:`debris_hit`), or
    -2 (a wall, a moving obstacle or another body). The world is convex, so the walls are checked at the end point."""
    if x1 < rad or x1 > c.W - rad or y1 < rad or y1 > c.H - rad:
        return -2
    hit = debris_hit(x0, y0, x1, y1, rad, c)
    if hit == -1 and c.D > 0:
        dx = dyn.dx
        dy = dyn.dy
        dr = c.dr
        reach = hyp(x1 - x0, y1 - y0) + rad
        for k in range(dx.shape[0]):
            ex = dx[k] - x1
            ey = dy[k] - y1
            rr = reach + dr[k]
            if ex * ex + ey * ey < rr * rr and point_segment_distance(dx[k], dy[k], x0, y0, x1, y1) < rad + dr[k]:
                hit = -2
                break
    if hit == -1 and bodies_hit(x0, y0, x1, y1, brad, me, own, c, rb, pt):
        hit = -2
    return hit


@njit(cache=True, error_model="numpy")
def _meets(qx: float, qy: float, rs: float, x0: float, y0: float, x1: float, y1: float, reach: float) -> bool:
    """Whether a move (x0, y0)-(x1, y1) (``reach``: its length plus the mover's radius) brings the
    mover within ``rs`` (the two radii) of a body at (qx, qy) at any point. A mover already closer
    than ``rs`` (bodies placed overlapping) may only move away, never closer."""
    ex = qx - x1
    ey = qy - y1
    rr = reach + rs
    if ex * ex + ey * ey >= rr * rr:
        return False
    fx = qx - x0
    fy = qy - y0
    d0 = fx * fx + fy * fy
    if d0 < rs * rs:
        return ex * ex + ey * ey < d0
    return point_segment_distance(qx, qy, x0, y0, x1, y1) < rs


@njit(cache=True, error_model="numpy")
def bin_bodies(c, rb, pt) -> None:
    """Bin the bodies for :func:`bodies_hit` at the start of a phase that moves them (large teams,
    bodies on): the robots, and the parts not delivered (lying ones too: a part set off during the
    phase is a body where it lies)."""
    bin_points(rb.x, rb.y, c.R, c.rcell, c.rnx, c.rny, rb.rgstart, rb.rgitems, rb.rgfill, rb.state, -1)  # every robot
    bin_points(pt.px, pt.py, c.P, c.rcell, c.rnx, c.rny, pt.bstart, pt.bitems, pt.bfill, pt.status, DELIVERED)


@njit(cache=True, error_model="numpy")
def bodies_hit(x0: float, y0: float, x1: float, y1: float, rad: float, me: int, own: int, c, rb, pt) -> bool:
    """Whether a disc of radius ``rad`` moving from (x0, y0) to (x1, y1) touches another body at any
    point of the move (MODEL.md 2; the paper: robots transporting parts become obstacles themselves):
    a robot other than ``me`` and not pushing part ``own``, or a pushed part other than ``own``.

    Args:
        me: the robot moving (-1: a part moves).
        own: the part the mover goes for or moves with (-1: none): not a body to it; when the mover is
            that part or one of its pushers, neither are the part's pushers (they move as one).

    Always False with ``world.robot_collisions`` off (``c.collide``).
    """
    if not c.collide:
        return False
    reach = hyp(x1 - x0, y1 - y0) + rad
    state = rb.state
    target = rb.target
    group = own if me < 0 or (state[me] == PUSH and target[me] == own) else -1  # the pushers moving as one with the mover
    x = rb.x
    y = rb.y
    rrad = c.rrad
    if c.rnx * c.rny == 1:  # one cell (small teams): every robot
        for q in range(c.R):
            if q != me and not (group >= 0 and target[q] == group and state[q] == PUSH) and _meets(x[q], y[q], rad + rrad[q], x0, y0, x1, y1, reach):
                return True
    else:
        # the robots binned (this phase) within reach of the move: every robot it can meet, for none
        # has moved farther than c.rreach less its radius since
        cell = c.rcell
        nx = c.rnx
        start = rb.rgstart
        items = rb.rgitems
        gx0, gx1, gy0, gy1 = block(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (reach - rad) + rad + c.rreach, cell, nx, c.rny)
        for gy in range(gy0, gy1 + 1):
            for gx in range(gx0, gx1 + 1):
                g = gy * nx + gx
                for e in range(start[g], start[g + 1]):
                    q = items[e]
                    if q != me and not (group >= 0 and target[q] == group and state[q] == PUSH) and _meets(x[q], y[q], rad + rrad[q], x0, y0, x1, y1, reach):
                        return True
    status = pt.status
    px = pt.px
    py = pt.py
    prad = c.prad
    if c.rnx * c.rny == 1:  # one cell (small teams): every part
        for k in range(c.P):
            if k != own and status[k] == MOVING and _meets(px[k], py[k], rad + prad[k], x0, y0, x1, y1, reach):
                return True
        return False
    # the parts binned as bodies (this phase) within reach of the move: a part moves only with its
    # pushers, by at most c.preach less its radius since
    gx0, gx1, gy0, gy1 = block(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (reach - rad) + rad + c.preach, c.rcell, c.rnx, c.rny)
    start = pt.bstart
    items = pt.bitems
    for gy in range(gy0, gy1 + 1):
        for gx in range(gx0, gx1 + 1):
            g = gy * c.rnx + gx
            for e in range(start[g], start[g + 1]):
                k = items[e]
                if k != own and status[k] == MOVING and _meets(px[k], py[k], rad + prad[k], x0, y0, x1, y1, reach):
                    return True
    return False


@njit(cache=True)
def turn_toward(hx: float, hy: float, ux: float, uy: float, cturn: float, sturn: float):
    """The unit heading (hx, hy) turned toward the unit direction (ux, uy) by at most the turn rate
    whose cosine and sine are ``cturn``, ``sturn`` (MODEL.md 3: the turn-rate limit, in every state)."""
    if hx * ux + hy * uy >= cturn:
        return ux, uy
    sg = 1.0 if hx * uy - hy * ux >= 0.0 else -1.0
    nhx = hx * cturn - sg * hy * sturn
    nhy = sg * hx * sturn + hy * cturn
    nl = np.sqrt(nhx * nhx + nhy * nhy)
    return nhx / nl, nhy / nl


@njit(cache=True, error_model="numpy")
def descend(x: float, y: float, tx: float, ty: float, clear: float, fv: np.ndarray, ny: int, nx: int, cell: float, c,
             nav, m: int):
    """The point to aim at down the distance field ``fv`` from (x, y), up to LOOKAHEAD cells ahead (the
    lines of sight on debris map ``m``).

    Returns:
        ``(sub_x, sub_y)``: a cell centre, or the target itself when the field gives no way.
    """
    cc = cell_of(x, y, cell, ny, nx)
    best = -1
    for step in range(LOOKAHEAD):
        ci = cc // nx
        cj = cc - ci * nx
        here = fv[cc]
        nxt = -1
        nval = 1 << 30
        ndist = np.inf
        for di in range(-1, 2):
            i = ci + di
            if i < 0 or i >= ny:
                continue
            for dj in range(-1, 2):
                j = cj + dj
                if j < 0 or j >= nx or (di == 0 and dj == 0):
                    continue
                n = i * nx + j
                v = fv[n]
                if v < 0:
                    continue
                dd = hyp((j + 0.5) * cell - tx, (i + 0.5) * cell - ty)
                if v < nval or (v == nval and dd < ndist):
                    nval = v
                    ndist = dd
                    nxt = n
        if nxt < 0 or (here >= 0 and nval >= here):
            break
        cc = nxt
        ci = cc // nx
        cj = cc - ci * nx
        if step == 0 or los(x, y, (cj + 0.5) * cell, (ci + 0.5) * cell, clear, c, nav, m):
            best = cc
        else:
            break
    sx = tx
    sy = ty
    if best >= 0:
        bi = best // nx
        bj = best - bi * nx
        sx = (bj + 0.5) * cell
        sy = (bi + 0.5) * cell
    return sx, sy


@njit(cache=True, error_model="numpy", inline="always")
def steer(i: int, x: float, y: float, tx: float, ty: float, clear: float, fi: int, m: int, t: int, c, nav, count: np.ndarray):
    """The direction (dx, dy), not normalised, for body ``i`` (a robot, or R + part) at (x, y) toward (tx, ty) using field row ``fi``
    on debris map ``m`` (:func:`rescuebots.engine.phases.common.map_of`).

    Straight while the line is clear of known debris; else down the field. The answer is cached
    (``nav.nav_i``, ``nav.nav_f``): a clear line stays clear while the body follows it, the map is
    unchanged and the target has not moved; a sub-goal from the field holds for a few steps.
    """
    obs = c.obs
    nav_i = nav.nav_i
    nav_f = nav.nav_f
    ncell = c.ncell
    # the straight line by default; a cached sub-goal; else look again
    ux = tx - x
    uy = ty - y
    map_ver = nav.mapver[m]
    cached = obs.shape[0] == 0 or fi < 0
    if not cached and nav_i[i, 0] == fi and nav_i[i, 1] == map_ver and abs(nav_f[i, 2] - tx) + abs(nav_f[i, 3] - ty) < 0.5:
        if nav_i[i, 2] == 0:
            cached = True
        else:
            ex = nav_f[i, 0] - x
            ey = nav_f[i, 1] - y
            if t < nav_i[i, 3] and ex * ex + ey * ey > 0.25 * ncell * ncell:
                ux = ex
                uy = ey
                cached = True
    if not cached:
        nav_i[i, 0] = fi
        nav_i[i, 1] = map_ver
        nav_f[i, 2] = tx
        nav_f[i, 3] = ty
        if los(x, y, tx, ty, clear, c, nav, m):
            nav_i[i, 2] = 0
        else:
            sx, sy = _down_field(x, y, tx, ty, clear, fi, m, c, nav, count)
            nav_i[i, 2] = 1
            nav_i[i, 3] = t + 4
            nav_f[i, 0] = sx
            nav_f[i, 1] = sy
            ux = sx - x
            uy = sy - y
    return ux, uy


@njit(cache=True, error_model="numpy")
def _down_field(x: float, y: float, tx: float, ty: float, clear: float, fi: int, m: int, c, nav, count: np.ndarray):
    """The sub-goal down distance field ``fi`` on map ``m`` (rebuilt first when the map or its target cell changed;
    built lazily, as far as this descent needs: :func:`rescuebots.model.grid.field_ready`)."""
    ncell = c.ncell
    tc = cell_of(tx, ty, ncell, c.gny, c.gnx)
    q = cell_of(x, y, ncell, c.gny, c.gnx)
    if field_ready(nav.blocked[m], nav.fields, nav.field_trust, nav.field_tc, nav.field_level, nav.field_done, nav.field_pending,
                   fi, tc, q, nav.queue):
        count[C_FIELDS] += 1
    return descend(x, y, tx, ty, clear, nav.fields[fi], c.gny, c.gnx, ncell, c, nav, m)


@njit(cache=True, error_model="numpy")
def learn_obstacle(k: int, m: int, c, nav) -> None:
    """Obstacle ``k`` is marked on debris map ``m``; the fields built on that map learn what they may
    no longer trust (the team's map: every field row; robot ``m``'s own map: its row)."""
    nav.known[m, k] = True
    lo = m if c.own else 0
    hi = m + 1 if c.own else nav.fields.shape[0]
    mark_obstacle(nav.blocked[m], c.obs[k], c.ncell, c.inflate, nav.fields[lo:hi], nav.field_trust[lo:hi], nav.field_pending[lo:hi])
    nav.mapver[m] += 1


@njit(cache=True, error_model="numpy")
def reveal(k: int, r: int, c, nav, cm, sc: np.ndarray, count: np.ndarray) -> None:
    """Robot ``r`` sensed or bumped into obstacle ``k``: it is marked on the map ``r`` acts on (the
    team's, or its own); with ``knowledge: own`` it tells the others by a map update (MODEL.md 14),
    which goes through the same loss and range as every message."""
    learn_obstacle(k, map_of(r, c), c, nav)
    if c.own:
        post_at(1 - sc[SC_CUR], MSG_MAP, 0, r, k, 0.0, 0.0, sc[SC_T], (0.0, 0.0), c, cm, count)
