"""The compiled mission engine: one mission (:func:`simulate`) and a parallel batch (:func:`run_batch`).

Everything here is numba nopython code over struct-of-arrays state (see :mod:`.pack`). One call
of :func:`run_batch` runs many missions (weight sets x scenarios x trials) in parallel over
missions with ``prange``; each mission draws only from its own streams (:mod:`.rng`), so its
result never depends on the batch, the thread count or the process.

The model (MODEL.md sections 2 to 10). Where the paper is silent the choice is ours and named:

Robot states (:data:`STATE_NAMES`): ``search``; ``approach`` (on its way to a part it found);
``help`` (on its way to a part after winning a bid for a call, a dropped part or an aid call);
``wait`` (at a part too heavy for the robots there, waiting for helpers); ``push``; ``failed``.

One step, in order:

0. Faults: a robot fails or recovers at its seeded step (ours, optional).
1. Messages sent in the previous step are delivered. A *call* (a part that its finder cannot move,
   a robot waiting for helpers, a dropped part, an aid call, an in-bound competition) is answered
   by each capable, free robot with a *bid*: its equation-3 cost. With conflicts on, a busy robot
   bids too when the called part costs it less than its own by equation 2 (in-process and aiding
   decisions). Bids are resolved two steps after the call: a bidder wins when the capacity of the
   bids better than its own (lower cost, ties to the lower id) is below what the part needs, so
   the cheapest robots that together suffice win; the others are suppressed. A winner broadcasts
   a claim and goes (``help``); a busy winner first drops its part where it lies and announces it.
2. Robots act in id order: sense debris within range (the team pools its debris map, ours) and
   parts within range; a searching robot goes for the part it finds that costs it least
   (equation 3), or broadcasts a part it is not capable of (once per ``recall_interval``); with
   conflicts on, a busy robot that senses a part cheaper by equation 2 than its own calls for it
   and bids (in-bound decision). Robots on their way arrive, attach (first capable arrivals win;
   a robot not needed goes back to searching) or move. The lowest-id robot waiting at a part
   repeats its call every ``recall_interval`` steps.
3. Parts with enough capacity move toward the goal at the slowest pusher's speed times
   ``min(1, capacity / (weight * effort))``; below the difficulty threshold (that ratio below
   ``difficulty_threshold``) and with conflicts on, the lowest-id pusher calls for aid at most
   every ``aid_interval`` steps. A part whose centre enters the goal is delivered and the task
   graph's priorities flow (equation 1).
4. Dynamic obstacles move (bounce or random walk), reflected by walls, debris, robots and parts.

Search (ours): each robot keeps its own coverage map of ``explore_cell`` cells; it heads straight
for a random point (outside known debris) in the least visited of eight randomly drawn cells (a
cell hidden behind known debris counts :data:`HIDDEN_PENALTY` visits more), sliding along debris
in its way, and picks anew on arrival or timeout. (Searching does not plan paths: a field per
waypoint would cost more than the rest of the mission.) A robot that heard of a free part it can move, and is free, searches there first.

Navigation (ours): straight at the target while the line is clear of known debris (inflated by the
body's clearance); otherwise down a breadth-first distance field over the known debris on a grid
of ``nav_cell`` cells (inflated by the largest body radius plus half a cell), looking up to five
cells ahead. Fields are cached per target and rebuilt when the map or the target's cell changes.
Moves never enter debris (a blocked move slides up to 70 degrees either way, else waits) and
bumping into debris reveals it, so a U-shaped wall is learnt and then walked around. Robots do
not collide with one another; a pusher rides at its part's centre and the cluster's clearance is
the larger of the part's and the pushers' radii.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from rescuebots.engine.pack import (
    D_H, D_RAD, D_SD, D_SPEED, D_WALK, D_X, D_Y, F_EXPCELL, F_FPROB, F_GR, F_GX, F_GY, F_H, F_INFLATE, F_LOSS,
    F_NAVCELL, F_NORM, F_P0, F_RANGE, F_THR, F_W, I_AID, I_AOFF, I_DOFF, I_FDUR, I_FW0, I_FW1, I_ND, I_NO, I_NP,
    I_NR, I_OOFF, I_PENALTY, I_POFF, I_RECALL, I_RELAY, I_ROFF, I_STEPS, P_EFF, P_RAD, P_W, P_X, P_Y, R_CAP,
    R_COST, R_H, R_RAD, R_RANGE, R_SPEED, R_TURN, R_X, R_Y,
)
from rescuebots.engine.rng import STREAM_FAULTS, STREAM_MOVING, STREAM_SEARCH, link_draw_at, link_key, mission_key, normal, stream, uniform, uniform_at
from rescuebots.model.cost import cost
from rescuebots.model.geometry import point_obstacle_distance, point_segment_distance, segment_obstacle_distance
from rescuebots.model.grid import EXACT, bfs_field, cell_of, mark_obstacle
from rescuebots.model.taskgraph import deliver

# Robot states.
SEARCH, APPROACH, HELP, WAIT, PUSH, FAILED = 0, 1, 2, 3, 4, 5
NSTATE = 6
STATE_NAMES = ("search", "approach", "help", "wait", "push", "failed")
# Part status.
LYING, MOVING, DELIVERED = 0, 1, 2
# Message kinds and call subtypes.
MSG_CALL, MSG_BID, MSG_CLAIM = 0, 1, 2
CALL_FOUND, CALL_WAIT, CALL_AID, CALL_DROP, CALL_INBOUND = 0, 1, 2, 3, 4
CALL_NAMES = ("found", "wait", "aid", "drop", "inbound")
# Event kinds (trace): columns step, kind, robot, part, value, value2.
(EV_FOUND, EV_CALL, EV_BID, EV_CLAIM, EV_DROP, EV_JOIN, EV_PUSH, EV_DELIVER, EV_PRIORITY, EV_CONFLICT, EV_FAIL, EV_RECOVER, EV_SUPPRESS,
 EV_LEAVE, EV_LOST) = range(15)
EVENT_NAMES = ("found", "call", "bid", "claim", "drop", "join", "push", "deliver", "priority", "conflict", "fail", "recover", "suppress",
               "leave", "lost")
# Conflict kinds (value of EV_CONFLICT).
CONF_INPROCESS, CONF_INBOUND, CONF_AID = 0, 1, 2
CONFLICT_NAMES = ("in-process", "in-bound", "aiding")
# Counters.
(C_SENT, C_LOST, C_CALLS, C_BIDS, C_CLAIMS, C_DROPS, C_AIDS, C_DELIVERIES, C_INPROCESS, C_INBOUND, C_AIDING,
 C_OVERFLOW, C_FIELDS) = range(13)
NCOUNT = 13
COUNTER_NAMES = ("messages_sent", "messages_lost", "calls", "bids", "claims", "drops", "aid_calls", "deliveries",
                 "conflicts_in_process", "conflicts_in_bound", "conflicts_aiding", "message_overflow", "fields_built")

# Message record columns.
M_KIND, M_SUB, M_FROM, M_PART, M_COST, M_CAP, M_ROUND = 0, 1, 2, 3, 4, 5, 6
NMF = 7

#: Contact distance beyond the two radii at which a robot has reached a part (units).
CONTACT = 0.5
#: A robot on its way that has not got closer for this many steps gives the part up.
GIVE_UP = 300
#: Extra visits counted for a search cell whose centre is hidden behind known debris.
HIDDEN_PENALTY = 3
#: Lookahead of field descent (cells).
LOOKAHEAD = 5


@njit(cache=True, inline="always")
def _wrap(a: float) -> float:
    while a > math.pi:
        a -= 2.0 * math.pi
    while a < -math.pi:
        a += 2.0 * math.pi
    return a


#: Slide directions tried when a move is blocked: 0, +-0.6 and +-1.2 rad off the heading.
SLIDE_C = np.cos(np.array([0.0, 0.6, -0.6, 1.2, -1.2]))
SLIDE_S = np.sin(np.array([0.0, 0.6, -0.6, 1.2, -1.2]))


@njit(cache=True, inline="always")
def _hyp(a: float, b: float) -> float:
    """sqrt(a^2 + b^2) without hypot's overflow care (values here are world-sized): faster."""
    return math.sqrt(a * a + b * b)


@njit(cache=True, inline="always")
def _angle(hx: float, hy: float, dx: float, dy: float) -> float:
    """Angle in [0, pi] between the unit heading (hx, hy) and the direction (dx, dy)."""
    L = math.sqrt(dx * dx + dy * dy)
    if L <= 0.0:
        return 0.0
    c = (hx * dx + hy * dy) / L
    return math.acos(min(1.0, max(-1.0, c)))


@njit(cache=True, inline="always")
def _put(row: np.ndarray, kind: int, sub: int, sender: int, part: int, cost: float, cap: float, rnd: int) -> None:
    """Fill one message record (columns M_KIND .. M_ROUND)."""
    row[M_KIND] = kind
    row[M_SUB] = sub
    row[M_FROM] = sender
    row[M_PART] = part
    row[M_COST] = cost
    row[M_CAP] = cap
    row[M_ROUND] = rnd


@njit(cache=True)
def _ev(ev: np.ndarray, n: int, step: int, kind: int, a: int, b: int, v1: float, v2: float) -> np.ndarray:
    if n >= ev.shape[0]:
        bigger = np.empty((ev.shape[0] * 2, 6))
        bigger[: ev.shape[0]] = ev
        ev = bigger
    ev[n, 0] = step
    ev[n, 1] = kind
    ev[n, 2] = a
    ev[n, 3] = b
    ev[n, 4] = v1
    ev[n, 5] = v2
    return ev


@njit(cache=True, error_model="numpy")
def _bboxes(obs: np.ndarray) -> np.ndarray:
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
def _far(x: float, y: float, margin: float, bb: np.ndarray, k: int) -> bool:
    """True when (x, y) is farther than ``margin`` from obstacle k's bounding box (so from it)."""
    return x < bb[k, 0] - margin or x > bb[k, 2] + margin or y < bb[k, 1] - margin or y > bb[k, 3] + margin


@njit(cache=True, error_model="numpy", inline="always")
def _los(x0: float, y0: float, x1: float, y1: float, clear: float, obs: np.ndarray, known: np.ndarray, bb: np.ndarray) -> bool:
    """Whether the segment keeps ``clear`` away from every known obstacle."""
    lx = min(x0, x1) - clear
    hx = max(x0, x1) + clear
    ly = min(y0, y1) - clear
    hy = max(y0, y1) + clear
    for k in range(obs.shape[0]):
        if not known[k] or hx < bb[k, 0] or lx > bb[k, 2] or hy < bb[k, 1] or ly > bb[k, 3]:
            continue
        if segment_obstacle_distance(x0, y0, x1, y1, obs[k]) < clear:
            return False
    return True


@njit(cache=True, error_model="numpy")
def _crossing(x0: float, y0: float, x1: float, y1: float, rad: float, rng: float, obs: np.ndarray, bb: np.ndarray,
              dx: np.ndarray, dy: np.ndarray, dr: np.ndarray) -> float:
    """The cost function's ``b``: obstacles (static and moving) within range ``rng`` of (x0, y0)
    that a body of radius ``rad`` would hit on the straight line to (x1, y1)."""
    b = 0.0
    for k in range(obs.shape[0]):
        if _far(x0, y0, rng, bb, k) or point_obstacle_distance(x0, y0, obs[k]) > rng:
            continue
        if segment_obstacle_distance(x0, y0, x1, y1, obs[k]) < rad:
            b += 1.0
    for k in range(dx.shape[0]):
        if _hyp(dx[k] - x0, dy[k] - y0) - dr[k] <= rng and point_segment_distance(dx[k], dy[k], x0, y0, x1, y1) < rad + dr[k]:
            b += 1.0
    return b


@njit(cache=True, error_model="numpy", inline="always")
def _blocked_at(x: float, y: float, rad: float, W: float, H: float, obs: np.ndarray, bb: np.ndarray, dx: np.ndarray,
                dy: np.ndarray, dr: np.ndarray) -> int:
    """-1 if a disc at (x, y) is free; k >= 0 the static obstacle hit; -2 a wall or a moving obstacle."""
    if x < rad or x > W - rad or y < rad or y > H - rad:
        return -2
    for k in range(obs.shape[0]):
        if not _far(x, y, rad, bb, k) and point_obstacle_distance(x, y, obs[k]) < rad:
            return k
    for k in range(dx.shape[0]):
        ex = x - dx[k]
        ey = y - dy[k]
        rr = rad + dr[k]
        if ex * ex + ey * ey < rr * rr:
            return -2
    return -1


@njit(cache=True, error_model="numpy")
def simulate(
    s: int, w: np.ndarray, seed: np.uint64, trial: int, conflicts: bool, trace: bool,
    sf: np.ndarray, si: np.ndarray, skey: np.ndarray, rf: np.ndarray, rcap: np.ndarray, pf: np.ndarray, pcap: np.ndarray,
    obs_all: np.ndarray, df: np.ndarray, aptr: np.ndarray, aidx: np.ndarray,
    out_deliv: np.ndarray, out_state: np.ndarray, out_count: np.ndarray, work: np.ndarray,
):
    """Run one mission of scenario ``s`` of a packed suite.

    Args:
        s: Scenario index in the packed arrays.
        w: The seven weights, shape (7,).
        seed: The experiment's seed (uint64).
        trial: The trial number.
        conflicts: Whether busy robots make the three conflict decisions (MODEL.md section 9).
        trace: Whether to record every step and every event.
        sf, si, skey, rf, rcap, pf, pcap, obs_all, df, aptr, aidx: The packed suite (:mod:`.pack`).
        out_deliv: int32 (n_parts,), filled with each part's delivery step (-1: not delivered).
        out_state: int32 (n_robots, NSTATE), filled with steps spent in each state.
        out_count: int64 (NCOUNT,), filled with the counters of :data:`COUNTER_NAMES`.
        work: int32 scratch of at least :func:`work_size` elements for the distance fields, reused
            across missions (a fresh large allocation per mission costs more than the mission).

    Returns:
        ``(steps, score, completed, tr_robots, tr_parts, tr_dyn, events, n_events)``: the trace
        arrays have shapes (steps + 1, n_robots, 5) [x, y, heading, state, target],
        (steps + 1, n_parts, 4) [x, y, status, priority], (steps + 1, n_dyn, 2) and (n, 6)
        [step, kind, robot, part, value, value2]; without ``trace`` they are not filled.
    """
    # ---- scenario constants -------------------------------------------------------------------
    W = sf[s, F_W]
    H = sf[s, F_H]
    gx = sf[s, F_GX]
    gy = sf[s, F_GY]
    gr = sf[s, F_GR]
    loss = sf[s, F_LOSS]
    crange = sf[s, F_RANGE]
    thr = sf[s, F_THR]
    ncell = sf[s, F_NAVCELL]
    ecell = sf[s, F_EXPCELL]
    P0 = sf[s, F_P0]
    fprob = sf[s, F_FPROB]
    inflate = sf[s, F_INFLATE]
    norm = sf[s, F_NORM:F_NORM + 7].copy()
    limit = si[s, I_STEPS]
    penalty = si[s, I_PENALTY]
    recall = si[s, I_RECALL]
    aid_every = si[s, I_AID]
    relay = si[s, I_RELAY] != 0
    R = si[s, I_NR]
    P = si[s, I_NP]
    ro = si[s, I_ROFF]
    po = si[s, I_POFF]
    obs = obs_all[si[s, I_OOFF]: si[s, I_OOFF] + si[s, I_NO]]
    NO = obs.shape[0]
    bb = _bboxes(obs)
    D = si[s, I_ND]
    do = si[s, I_DOFF]
    ptr = aptr[si[s, I_AOFF]: si[s, I_AOFF] + P + 1]

    # ---- random streams -------------------------------------------------------------------------
    # one stream per purpose (MODEL.md 16); message loss is a counter-based draw (rng.link_draw)
    root = mission_key(seed, skey[s], np.uint64(trial))
    env = np.empty(1, dtype=np.uint64)
    env[0] = stream(root, STREAM_MOVING, 0)
    fstream = np.empty(1, dtype=np.uint64)
    fstream[0] = stream(root, STREAM_FAULTS, 0)
    search = np.empty(R, dtype=np.uint64)
    for r in range(R):
        search[r] = stream(root, STREAM_SEARCH, r)

    # ---- robots ---------------------------------------------------------------------------------
    x = rf[ro:ro + R, R_X].copy()
    y = rf[ro:ro + R, R_Y].copy()
    # headings as unit vectors (no trigonometry per step); turn limits as cos/sin
    hx = np.cos(rf[ro:ro + R, R_H])
    hy = np.sin(rf[ro:ro + R, R_H])
    spd = rf[ro:ro + R, R_SPEED]
    cturn = np.cos(rf[ro:ro + R, R_TURN])
    sturn = np.sin(rf[ro:ro + R, R_TURN])
    rrad = rf[ro:ro + R, R_RAD]
    rcapy = rf[ro:ro + R, R_CAP]
    rcost = rf[ro:ro + R, R_COST]
    rng_ = rf[ro:ro + R, R_RANGE]
    caps = rcap[ro:ro + R]
    state = np.zeros(R, dtype=np.int64)
    target = -np.ones(R, dtype=np.int64)
    wx = x.copy()
    wy = y.copy()
    wp_until = np.zeros(R, dtype=np.int64)  # 0: pick a new waypoint
    best_d = np.full(R, np.inf)
    best_t = np.zeros(R, dtype=np.int64)
    bid_part = -np.ones(R, dtype=np.int64)
    bid_cost = np.zeros(R)
    bid_round = np.zeros(R, dtype=np.int64)
    bid_need = np.zeros(R)
    bid_better = np.zeros(R)
    bid_origin = np.zeros(R, dtype=np.int64)
    fail_at = -np.ones(R, dtype=np.int64)
    recover_at = -np.ones(R, dtype=np.int64)
    if fprob > 0.0:
        for r in range(R):
            if uniform(fstream) < fprob:
                a = si[s, I_FW0]
                b = si[s, I_FW1]
                fail_at[r] = max(1, a + int(uniform(fstream) * (b - a + 1)))
                if si[s, I_FDUR] > 0:
                    recover_at[r] = fail_at[r] + si[s, I_FDUR]
    # Exploration (each robot's own coverage map).
    enx = max(1, int(math.ceil(W / ecell)))
    eny = max(1, int(math.ceil(H / ecell)))
    visits = np.zeros((R, enx * eny), dtype=np.int32)
    ecur = -np.ones(R, dtype=np.int64)
    # Sensing caches: position at the last full look and the margin to anything sensable.
    so_f = np.zeros((R, 3))
    sp_f = np.zeros((R, 3))
    sp_ver = -np.ones(R, dtype=np.int64)
    # What each robot heard of parts.
    heard_free = np.zeros((R, P), dtype=np.bool_)
    heard_any = np.zeros(R, dtype=np.bool_)  # some heard_free[r, :] may be set
    taken_until = np.zeros((R, P), dtype=np.int64)
    announced_at = np.full((R, P), -(1 << 40), dtype=np.int64)

    # ---- parts ----------------------------------------------------------------------------------
    px = pf[po:po + P, P_X].copy()
    py = pf[po:po + P, P_Y].copy()
    prad = pf[po:po + P, P_RAD]
    pw = pf[po:po + P, P_W]
    peff = pf[po:po + P, P_EFF]
    pbit = pcap[po:po + P]
    status = np.zeros(P, dtype=np.int64)
    lying_ver = 0  # bumped whenever a part comes to lie at a new place
    att_cap = np.zeros(P)
    att_n = np.zeros(P, dtype=np.int64)
    aid_open = np.zeros(P, dtype=np.bool_)
    last_call = np.full(P, -(1 << 40), dtype=np.int64)
    last_aid = np.full(P, -(1 << 40), dtype=np.int64)
    prio = np.full(P, P0)
    remaining = np.ones(P, dtype=np.bool_)
    for j in range(P):
        out_deliv[j] = -1
    n_done = 0

    # ---- dynamic obstacles ----------------------------------------------------------------------
    dx = df[do:do + D, D_X].copy()
    dy = df[do:do + D, D_Y].copy()
    dr = df[do:do + D, D_RAD]
    dh = df[do:do + D, D_H].copy()

    # ---- navigation -----------------------------------------------------------------------------
    gny = max(1, int(math.ceil(H / ncell)))
    gnx = max(1, int(math.ceil(W / ncell)))
    blocked = np.zeros((gny, gnx), dtype=np.bool_)
    known = np.zeros(NO, dtype=np.bool_)
    map_ver = 0
    # field rows: part j, the goal (row P)
    NFLD = P + 1
    fields = work[: NFLD * gny * gnx].reshape((NFLD, gny * gnx))
    field_trust = -np.ones(NFLD, dtype=np.int64)  # -1: not built; else distances up to it are exact
    field_tc = -np.ones(NFLD, dtype=np.int64)
    queue = np.empty(gny * gnx, dtype=np.int64)
    # steering cache, rows 0..R-1 robots, R..R+P-1 parts: [target, map version, mode, until], [sub x, sub y, target x, target y]
    nav_i = np.full((R + P, 4), -1, dtype=np.int64)
    nav_f = np.zeros((R + P, 4))

    # ---- messages: two buffers, sent this step / delivered this step ----------------------------
    MCAP = 4 * R + 2 * P + 16
    msg = np.zeros((2, MCAP, NMF))
    mmask = np.zeros((2, MCAP), dtype=np.int64)
    nmsg = np.zeros(2, dtype=np.int64)
    cur = 0  # buffer being delivered; 1 - cur is being filled

    for c in range(out_count.shape[0]):
        out_count[c] = 0
    st_time = np.zeros((R, NSTATE), dtype=np.int32)

    # ---- trace ----------------------------------------------------------------------------------
    TN = limit + 1 if trace else 1
    tr_r = np.zeros((TN, R, 5))
    tr_p = np.zeros((TN, P, 4))
    tr_d = np.zeros((TN, D, 2))
    ev = np.zeros((256 if trace else 1, 6))
    nev = 0
    if trace:
        for r in range(R):
            tr_r[0, r, 0] = x[r]
            tr_r[0, r, 1] = y[r]
            tr_r[0, r, 2] = math.atan2(hy[r], hx[r])
            tr_r[0, r, 4] = -1
        for j in range(P):
            tr_p[0, j, 0] = px[j]
            tr_p[0, j, 1] = py[j]
            tr_p[0, j, 3] = prio[j]
        for k in range(D):
            tr_d[0, k, 0] = dx[k]
            tr_d[0, k, 1] = dy[k]

    t = 0
    while t < limit and n_done < P:
        t += 1
        nb = 1 - cur  # buffer filled this step
        nmsg[nb] = 0

        # ================= 0. faults =================
        if fprob > 0.0:
            for r in range(R):
                if fail_at[r] == t and state[r] != FAILED:
                    if state[r] == WAIT or state[r] == PUSH:
                        j = target[r]
                        att_cap[j] -= rcapy[r]
                        att_n[j] -= 1
                        if att_n[j] == 0:
                            att_cap[j] = 0.0
                    state[r] = FAILED
                    target[r] = -1
                    bid_part[r] = -1
                    if trace:
                        ev = _ev(ev, nev, t, EV_FAIL, r, -1, 0.0, 0.0)
                        nev += 1
                elif recover_at[r] == t and state[r] == FAILED:
                    state[r] = SEARCH
                    wp_until[r] = 0
                    if trace:
                        ev = _ev(ev, nev, t, EV_RECOVER, r, -1, 0.0, 0.0)
                        nev += 1

        # ================= 1. deliver messages =================
        for m in range(nmsg[cur]):
            kind = int(msg[cur, m, M_KIND])
            sender = int(msg[cur, m, M_FROM])
            j = int(msg[cur, m, M_PART])
            mask = mmask[cur, m]
            for r in range(R):
                if ((mask >> r) & 1) == 0 or state[r] == FAILED:
                    continue
                if kind == MSG_CALL:
                    if ((caps[r] >> pbit[j]) & 1) == 0 or target[r] == j or bid_part[r] >= 0 or status[j] == DELIVERED:
                        continue
                    sub = int(msg[cur, m, M_SUB])
                    ddx = px[j] - x[r]
                    ddy = py[j] - y[r]
                    dist = _hyp(ddx, ddy)
                    theta = _angle(hx[r], hy[r], ddx, ddy)
                    go = False
                    origin = CONF_INPROCESS
                    if state[r] == SEARCH:
                        go = True
                    elif conflicts and state[r] != FAILED:
                        o1 = target[r]
                        # equation 2 for the called part and for the current one
                        o1x = px[o1] - x[r]
                        o1y = py[o1] - y[r]
                        b2 = _crossing(x[r], y[r], px[j], py[j], rrad[r], rng_[r], obs, bb, dx, dy, dr)
                        b1 = _crossing(x[r], y[r], px[o1], py[o1], rrad[r], rng_[r], obs, bb, dx, dy, dr)
                        c2 = cost(w, norm, dist, spd[r], theta, peff[j], prio[j], rcost[r], b2, True)
                        c1 = cost(w, norm, _hyp(o1x, o1y), spd[r], _angle(hx[r], hy[r], o1x, o1y),
                                  peff[o1], prio[o1], rcost[r], b1, True)
                        if c2 < c1:
                            go = True
                            origin = CONF_AID if sub == CALL_AID else CONF_INPROCESS
                    if not go:
                        heard_free[r, j] = True
                        heard_any[r] = True
                        continue
                    c3 = cost(w, norm, dist, spd[r], theta, peff[j], 0.0, rcost[r], 0.0, False)
                    bid_part[r] = j
                    bid_cost[r] = c3
                    bid_round[r] = int(msg[cur, m, M_ROUND])
                    bid_need[r] = msg[cur, m, M_CAP]
                    bid_better[r] = 0.0
                    bid_origin[r] = origin
                    heard_free[r, j] = True
                    heard_any[r] = True
                    # broadcast the bid (into the buffer being filled)
                    if nmsg[nb] < MCAP:
                        q = nmsg[nb]
                        _put(msg[nb, q], MSG_BID, 0, r, j, c3, rcapy[r], bid_round[r])
                        nmsg[nb] += 1
                        out_count[C_BIDS] += 1
                        if trace:
                            ev = _ev(ev, nev, t, EV_BID, r, j, c3, msg[cur, m, M_ROUND])
                            nev += 1
                    else:
                        out_count[C_OVERFLOW] += 1
                elif kind == MSG_BID:
                    if bid_part[r] == j and bid_round[r] == int(msg[cur, m, M_ROUND]) and sender != r:
                        c = msg[cur, m, M_COST]
                        if c < bid_cost[r] or (c == bid_cost[r] and sender < r):
                            bid_better[r] += msg[cur, m, M_CAP]
                else:  # MSG_CLAIM
                    taken_until[r, j] = t + recall
                    heard_free[r, j] = False

        # ================= 1b. resolve bids due now =================
        for r in range(R):
            j = bid_part[r]
            if j < 0 or bid_round[r] + 2 > t:
                continue
            bid_part[r] = -1
            if state[r] == FAILED:
                continue
            won = bid_better[r] < bid_need[r] and status[j] != DELIVERED
            if not won:
                if trace:
                    ev = _ev(ev, nev, t, EV_SUPPRESS, r, j, bid_cost[r], 0.0)
                    nev += 1
                continue
            if state[r] != SEARCH:
                if not conflicts or target[r] == j:
                    continue
                # drop the current part where it lies and announce it
                o1 = target[r]
                if state[r] == WAIT or state[r] == PUSH:
                    att_cap[o1] -= rcapy[r]
                    att_n[o1] -= 1
                    if att_n[o1] == 0:
                        att_cap[o1] = 0.0
                out_count[C_DROPS] += 1
                out_count[C_INPROCESS + bid_origin[r]] += 1
                if trace:
                    ev = _ev(ev, nev, t, EV_CONFLICT, r, j, float(bid_origin[r]), float(o1))
                    nev += 1
                    ev = _ev(ev, nev, t, EV_DROP, r, o1, 0.0, 0.0)
                    nev += 1
                if att_n[o1] == 0 and status[o1] != DELIVERED:
                    if status[o1] == MOVING:
                        status[o1] = LYING
                        lying_ver += 1
                    # announce the dropped part as free (a call)
                    if nmsg[nb] < MCAP:
                        q = nmsg[nb]
                        _put(msg[nb, q], MSG_CALL, CALL_DROP, r, o1, 0.0, pw[o1], t)
                        nmsg[nb] += 1
                        out_count[C_CALLS] += 1
                        if trace:
                            ev = _ev(ev, nev, t, EV_CALL, r, o1, float(CALL_DROP), pw[o1])
                            nev += 1
                    else:
                        out_count[C_OVERFLOW] += 1
            state[r] = HELP
            target[r] = j
            best_d[r] = np.inf
            best_t[r] = t
            heard_free[r, j] = False
            if nmsg[nb] < MCAP:
                q = nmsg[nb]
                _put(msg[nb, q], MSG_CLAIM, 0, r, j, bid_cost[r], rcapy[r], bid_round[r])
                nmsg[nb] += 1
                out_count[C_CLAIMS] += 1
                if trace:
                    ev = _ev(ev, nev, t, EV_CLAIM, r, j, bid_cost[r], 0.0)
                    nev += 1
            else:
                out_count[C_OVERFLOW] += 1

        # ================= 2. robots act =================
        for r in range(R):
            st = state[r]
            if st == FAILED:
                continue
            # sense debris (team map) within range. Skipped, with the same outcome, while the robot
            # has moved less than the margin by which all unknown debris was out of range.
            ex = x[r] - so_f[r, 0]
            ey = y[r] - so_f[r, 1]
            if ex * ex + ey * ey >= so_f[r, 2] * so_f[r, 2]:
                margin = np.inf
                for k in range(NO):
                    if known[k]:
                        continue
                    dd = point_obstacle_distance(x[r], y[r], obs[k]) - rng_[r]
                    if dd <= 0.0:
                        known[k] = True
                        mark_obstacle(blocked, obs[k], ncell, inflate, fields, field_trust)
                        map_ver += 1
                    else:
                        margin = min(margin, dd)
                so_f[r, 0] = x[r]
                so_f[r, 1] = y[r]
                so_f[r, 2] = margin
            # sense parts within range. Skipped likewise while no lying part can be in range (parts
            # only come to lie somewhere new when dropped: lying_ver counts that).
            best = -1
            best_c = np.inf
            ex = x[r] - sp_f[r, 0]
            ey = y[r] - sp_f[r, 1]
            sense = sp_ver[r] != lying_ver or ex * ex + ey * ey >= sp_f[r, 2] * sp_f[r, 2]
            if sense:
                sp_f[r, 0] = x[r]
                sp_f[r, 1] = y[r]
                sp_f[r, 2] = np.inf
                sp_ver[r] = lying_ver
            for j in range(P if sense else 0):
                if status[j] != LYING:
                    continue
                ddx = px[j] - x[r]
                ddy = py[j] - y[r]
                rch = rng_[r] + prad[j]
                d2 = ddx * ddx + ddy * ddy
                if d2 > rch * rch:
                    sp_f[r, 2] = min(sp_f[r, 2], math.sqrt(d2) - rch)
                    continue
                sp_f[r, 2] = 0.0
                if j == target[r]:
                    continue
                dist = math.sqrt(d2)
                if ((caps[r] >> pbit[j]) & 1) == 0:
                    # a part it cannot move: broadcast it (rule 2)
                    if t - announced_at[r, j] >= recall and att_n[j] == 0:
                        announced_at[r, j] = t
                        if nmsg[nb] < MCAP:
                            q = nmsg[nb]
                            _put(msg[nb, q], MSG_CALL, CALL_FOUND, r, j, 0.0, pw[j], t)
                            nmsg[nb] += 1
                            out_count[C_CALLS] += 1
                            if trace:
                                ev = _ev(ev, nev, t, EV_FOUND, r, j, 0.0, 0.0)
                                nev += 1
                                ev = _ev(ev, nev, t, EV_CALL, r, j, float(CALL_FOUND), pw[j])
                                nev += 1
                        else:
                            out_count[C_OVERFLOW] += 1
                    continue
                if taken_until[r, j] > t:
                    continue
                theta = _angle(hx[r], hy[r], ddx, ddy)
                if st == SEARCH:
                    c = cost(w, norm, dist, spd[r], theta, peff[j], 0.0, rcost[r], 0.0, False)
                else:
                    if not conflicts or bid_part[r] >= 0 or st == WAIT or t - announced_at[r, j] < recall:
                        continue
                    b = _crossing(x[r], y[r], px[j], py[j], rrad[r], rng_[r], obs, bb, dx, dy, dr)
                    c = cost(w, norm, dist, spd[r], theta, peff[j], prio[j], rcost[r], b, True)
                if c < best_c:
                    best_c = c
                    best = j
            if best >= 0 and st == SEARCH:
                state[r] = APPROACH
                target[r] = best
                best_d[r] = np.inf
                best_t[r] = t
                heard_free[r, best] = False
                st = APPROACH
                if trace:
                    ev = _ev(ev, nev, t, EV_FOUND, r, best, best_c, 0.0)
                    nev += 1
            elif best >= 0:
                # in-bound decision: is the sensed part cheaper (equation 2) than the current one?
                o1 = target[r]
                b1 = _crossing(x[r], y[r], px[o1], py[o1], rrad[r], rng_[r], obs, bb, dx, dy, dr)
                o1x = px[o1] - x[r]
                o1y = py[o1] - y[r]
                c1 = cost(w, norm, _hyp(o1x, o1y), spd[r], _angle(hx[r], hy[r], o1x, o1y), peff[o1], prio[o1], rcost[r], b1, True)
                announced_at[r, best] = t
                if best_c < c1 and nmsg[nb] + 1 < MCAP:
                    # compete for it: call for it and bid at once
                    j = best
                    ddx = px[j] - x[r]
                    ddy = py[j] - y[r]
                    c3 = cost(w, norm, _hyp(ddx, ddy), spd[r], _angle(hx[r], hy[r], ddx, ddy), peff[j], 0.0, rcost[r], 0.0, False)
                    q = nmsg[nb]
                    _put(msg[nb, q], MSG_CALL, CALL_INBOUND, r, j, 0.0, pw[j] - att_cap[j], t)
                    q += 1
                    _put(msg[nb, q], MSG_BID, 0, r, j, c3, rcapy[r], t)
                    nmsg[nb] += 2
                    out_count[C_CALLS] += 1
                    out_count[C_BIDS] += 1
                    bid_part[r] = j
                    bid_cost[r] = c3
                    bid_round[r] = t
                    bid_need[r] = pw[j] - att_cap[j]
                    bid_better[r] = 0.0
                    bid_origin[r] = CONF_INBOUND
                    if trace:
                        ev = _ev(ev, nev, t, EV_CALL, r, j, float(CALL_INBOUND), pw[j] - att_cap[j])
                        nev += 1
                        ev = _ev(ev, nev, t, EV_BID, r, j, c3, float(t))
                        nev += 1

            # ---- movement and arrival ----
            tx = 0.0
            ty = 0.0
            fi = -1
            clear = rrad[r]
            if st == SEARCH:
                # a part heard of and not taken: search there first
                mem = -1
                md = np.inf
                for j in range(P if heard_any[r] else 0):
                    if heard_free[r, j]:
                        if status[j] != LYING or taken_until[r, j] > t:
                            heard_free[r, j] = False
                            continue
                        dd = _hyp(px[j] - x[r], py[j] - y[r])
                        if dd < md:
                            md = dd
                            mem = j
                if mem < 0:
                    heard_any[r] = False
                if mem >= 0:
                    tx = px[mem]
                    ty = py[mem]
                    fi = mem
                    if md - prad[mem] <= rng_[r]:
                        heard_free[r, mem] = False  # it was sensed above and not taken: forget it
                else:
                    ec = cell_of(x[r], y[r], ecell, eny, enx)
                    if ec != ecur[r]:
                        ecur[r] = ec
                        visits[r, ec] += 1
                    if wp_until[r] <= t or _hyp(wx[r] - x[r], wy[r] - y[r]) < max(1.5, spd[r]):
                        bestc = -1
                        bestv = 1 << 30
                        bestdd = np.inf
                        for attempt in range(8):
                            c = int(uniform_at(search, r) * enx * eny)
                            ci = c // enx
                            cj = c - ci * enx
                            ccx = (cj + 0.5) * ecell
                            ccy = (ci + 0.5) * ecell
                            dd = _hyp(ccx - x[r], ccy - y[r])
                            v = visits[r, c]
                            if not _los(x[r], y[r], min(ccx, W - 1.0), min(ccy, H - 1.0), clear, obs, known, bb):
                                v += HIDDEN_PENALTY
                            if v < bestv or (v == bestv and dd < bestdd):
                                bestv = v
                                bestdd = dd
                                bestc = c
                        ci = bestc // enx
                        cj = bestc - ci * enx
                        for attempt in range(4):  # a point of that cell not in known debris
                            wx[r] = min(max((cj + uniform_at(search, r)) * ecell, 1.0), W - 1.0)
                            wy[r] = min(max((ci + uniform_at(search, r)) * ecell, 1.0), H - 1.0)
                            gc = cell_of(wx[r], wy[r], ncell, gny, gnx)
                            if not blocked[gc // gnx, gc - (gc // gnx) * gnx]:
                                break
                        wp_until[r] = t + int(2.0 * _hyp(wx[r] - x[r], wy[r] - y[r]) / spd[r]) + 20
                    tx = wx[r]
                    ty = wy[r]
            elif st == APPROACH or st == HELP:
                j = target[r]
                if status[j] == DELIVERED:
                    state[r] = SEARCH
                    target[r] = -1
                    wp_until[r] = 0
                    continue
                dist = _hyp(px[j] - x[r], py[j] - y[r])
                if dist <= rrad[r] + prad[j] + CONTACT:
                    need = pw[j] * peff[j] if aid_open[j] else pw[j]
                    if att_cap[j] >= need or (status[j] == MOVING and not aid_open[j]):
                        # not needed: the first capable arrivals have it
                        state[r] = SEARCH
                        target[r] = -1
                        wp_until[r] = 0
                        taken_until[r, j] = t + recall
                        if trace:
                            ev = _ev(ev, nev, t, EV_LEAVE, r, j, 0.0, 0.0)
                            nev += 1
                        continue
                    att_cap[j] += rcapy[r]
                    att_n[j] += 1
                    if trace:
                        ev = _ev(ev, nev, t, EV_JOIN, r, j, att_cap[j], 0.0)
                        nev += 1
                    if status[j] == MOVING:
                        state[r] = PUSH
                    elif att_cap[j] >= pw[j]:
                        status[j] = MOVING
                        for q in range(R):
                            if target[q] == j and (state[q] == WAIT or q == r):
                                state[q] = PUSH
                        if trace:
                            ev = _ev(ev, nev, t, EV_PUSH, r, j, att_cap[j], 0.0)
                            nev += 1
                    else:
                        state[r] = WAIT
                        if att_n[j] == 1:
                            last_call[j] = -(1 << 40)  # the first to wait calls at once
                    continue
                if dist < best_d[r] - 0.05:
                    best_d[r] = dist
                    best_t[r] = t
                elif t - best_t[r] > GIVE_UP:
                    state[r] = SEARCH
                    target[r] = -1
                    wp_until[r] = 0
                    taken_until[r, j] = t + recall
                    if trace:
                        ev = _ev(ev, nev, t, EV_LEAVE, r, j, 1.0, 0.0)
                        nev += 1
                    continue
                tx = px[j]
                ty = py[j]
                fi = j
            elif st == WAIT:
                j = target[r]
                # the lowest-id robot waiting calls for helpers, again every recall steps
                lead = True
                for q in range(r):
                    if target[q] == j and state[q] == WAIT:
                        lead = False
                        break
                if lead and t - last_call[j] >= recall:
                    last_call[j] = t
                    if nmsg[nb] < MCAP:
                        q = nmsg[nb]
                        _put(msg[nb, q], MSG_CALL, CALL_WAIT, r, j, 0.0, pw[j] - att_cap[j], t)
                        nmsg[nb] += 1
                        out_count[C_CALLS] += 1
                        if trace:
                            ev = _ev(ev, nev, t, EV_CALL, r, j, float(CALL_WAIT), pw[j] - att_cap[j])
                            nev += 1
                    else:
                        out_count[C_OVERFLOW] += 1
                continue
            else:  # PUSH: the part moves them
                continue

            # steer: straight while the line is clear of known debris, else down the field
            ux = tx - x[r]
            uy = ty - y[r]
            if fi >= 0 and NO > 0:  # (a call with many arrays costs their reference counts: only when needed)
                ux, uy = _steer(r, x[r], y[r], tx, ty, clear, fi, map_ver, t, nav_i, nav_f, obs, known, bb, blocked, fields,
                                field_trust, field_tc, queue, ncell, gny, gnx, out_count)
            # turn (at most turn_rate) and move forward at speed * cos(remaining error)
            L = math.sqrt(ux * ux + uy * uy)
            if L < 1e-12:
                continue
            ux /= L
            uy /= L
            cth = hx[r] * ux + hy[r] * uy
            if cth >= cturn[r]:
                hx[r] = ux
                hy[r] = uy
            else:
                sg = 1.0 if hx[r] * uy - hy[r] * ux >= 0.0 else -1.0
                nhx = hx[r] * cturn[r] - sg * hy[r] * sturn[r]
                nhy = sg * hx[r] * sturn[r] + hy[r] * cturn[r]
                nl = math.sqrt(nhx * nhx + nhy * nhy)
                hx[r] = nhx / nl
                hy[r] = nhy / nl
            ce = hx[r] * ux + hy[r] * uy
            if ce <= 0.0:
                continue
            v = spd[r] * ce
            if st != SEARCH:
                ex = tx - x[r]
                ey = ty - y[r]
                v = min(v, max(math.sqrt(ex * ex + ey * ey) - rrad[r] - prad[target[r]], 0.05))
            for a in range(5):
                mx = hx[r] * SLIDE_C[a] - hy[r] * SLIDE_S[a]
                my = hx[r] * SLIDE_S[a] + hy[r] * SLIDE_C[a]
                nx_ = x[r] + v * mx
                ny_ = y[r] + v * my
                hit = _blocked_at(nx_, ny_, rrad[r], W, H, obs, bb, dx, dy, dr)
                if a > 0:
                    nav_i[r, 1] = -1  # off the straight line: look again next step
                if hit == -1:
                    x[r] = nx_
                    y[r] = ny_
                    break
                if hit >= 0 and not known[hit]:
                    known[hit] = True  # bumped into it
                    mark_obstacle(blocked, obs[hit], ncell, inflate, fields, field_trust)
                    map_ver += 1

        # ================= 3. parts move =================
        for j in range(P):
            if status[j] != MOVING:
                continue
            capsum = 0.0
            vmin = np.inf
            clear = prad[j]
            lead = -1
            for r in range(R):
                if target[r] == j and state[r] == PUSH:
                    capsum += rcapy[r]
                    vmin = min(vmin, spd[r])
                    clear = max(clear, rrad[r])
                    if lead < 0:
                        lead = r
            if lead < 0 or capsum < pw[j]:
                status[j] = LYING
                lying_ver += 1
                for r in range(R):
                    if target[r] == j and state[r] == PUSH:
                        state[r] = WAIT
                continue
            ratio = capsum / (pw[j] * peff[j])
            v = vmin * min(1.0, ratio)
            if ratio >= 1.0:
                aid_open[j] = False
            elif ratio < thr and conflicts and t - last_aid[j] >= aid_every:
                last_aid[j] = t
                aid_open[j] = True
                if nmsg[nb] < MCAP:
                    q = nmsg[nb]
                    _put(msg[nb, q], MSG_CALL, CALL_AID, lead, j, 0.0, pw[j] * peff[j] - capsum, t)
                    nmsg[nb] += 1
                    out_count[C_CALLS] += 1
                    out_count[C_AIDS] += 1
                    if trace:
                        ev = _ev(ev, nev, t, EV_CALL, lead, j, float(CALL_AID), pw[j] * peff[j] - capsum)
                        nev += 1
                else:
                    out_count[C_OVERFLOW] += 1
            ux = gx - px[j]
            uy = gy - py[j]
            if NO > 0:
                ux, uy = _steer(R + j, px[j], py[j], gx, gy, clear, P, map_ver, t, nav_i, nav_f, obs, known, bb, blocked,
                                fields, field_trust, field_tc, queue, ncell, gny, gnx, out_count)
            L = math.sqrt(ux * ux + uy * uy)
            moved = False
            mx = 0.0
            my = 0.0
            if L > 1e-12:
                ux /= L
                uy /= L
                for a in range(5):
                    mx = ux * SLIDE_C[a] - uy * SLIDE_S[a]
                    my = ux * SLIDE_S[a] + uy * SLIDE_C[a]
                    nx_ = px[j] + v * mx
                    ny_ = py[j] + v * my
                    hit = _blocked_at(nx_, ny_, clear, W, H, obs, bb, dx, dy, dr)
                    if a > 0:
                        nav_i[R + j, 1] = -1
                    if hit == -1:
                        px[j] = nx_
                        py[j] = ny_
                        moved = True
                        break
                    if hit >= 0 and not known[hit]:
                        known[hit] = True
                        mark_obstacle(blocked, obs[hit], ncell, inflate, fields, field_trust)
                        map_ver += 1
            for r in range(R):
                if target[r] == j and state[r] == PUSH:
                    x[r] = px[j]
                    y[r] = py[j]
                    if moved:
                        hx[r] = mx
                        hy[r] = my
            if _hyp(px[j] - gx, py[j] - gy) < gr:
                status[j] = DELIVERED
                out_deliv[j] = t
                n_done += 1
                out_count[C_DELIVERIES] += 1
                deliver(prio, remaining, ptr, aidx, j)
                if trace:
                    ev = _ev(ev, nev, t, EV_DELIVER, lead, j, capsum, 0.0)
                    nev += 1
                    for e in range(ptr[j], ptr[j + 1]):
                        q = aidx[e]
                        if remaining[q]:
                            ev = _ev(ev, nev, t, EV_PRIORITY, -1, q, prio[q], float(j))
                            nev += 1
                att_cap[j] = 0.0
                att_n[j] = 0
                for r in range(R):
                    if target[r] == j and state[r] == PUSH:
                        state[r] = SEARCH
                        target[r] = -1
                        wp_until[r] = 0

        # ================= 4. dynamic obstacles =================
        for k in range(D):
            if df[do + k, D_WALK] > 0.0:
                dh[k] = _wrap(dh[k] + df[do + k, D_SD] * normal(env))
            sp = df[do + k, D_SPEED]
            nx_ = dx[k] + sp * math.cos(dh[k])
            ny_ = dy[k] + sp * math.sin(dh[k])
            ok = nx_ >= dr[k] and nx_ <= W - dr[k] and ny_ >= dr[k] and ny_ <= H - dr[k]
            if not ok:
                if nx_ < dr[k] or nx_ > W - dr[k]:
                    dh[k] = _wrap(math.pi - dh[k])
                if ny_ < dr[k] or ny_ > H - dr[k]:
                    dh[k] = _wrap(-dh[k])
                continue
            for q in range(NO):
                if not _far(nx_, ny_, dr[k], bb, q) and point_obstacle_distance(nx_, ny_, obs[q]) < dr[k]:
                    ok = False
                    break
            if ok:
                for r in range(R):
                    ex = nx_ - x[r]
                    ey = ny_ - y[r]
                    if ex * ex + ey * ey < (dr[k] + rrad[r]) * (dr[k] + rrad[r]):
                        ok = False
                        break
            if ok:
                for j in range(P):
                    ex = nx_ - px[j]
                    ey = ny_ - py[j]
                    if status[j] != DELIVERED and ex * ex + ey * ey < (dr[k] + prad[j]) * (dr[k] + prad[j]):
                        ok = False
                        break
            if ok:
                dx[k] = nx_
                dy[k] = ny_
            else:
                dh[k] = _wrap(dh[k] + math.pi)

        # ================= 5. book-keeping =================
        for r in range(R):
            st_time[r, state[r]] += 1
        # send: decide each message's recipients (loss, range, relay)
        lkey = link_key(root, t)
        for m in range(nmsg[nb]):
            sender = int(msg[nb, m, M_FROM])
            mask = np.int64(0)
            if crange == np.inf or not relay:
                for r in range(R):
                    if r == sender or state[r] == FAILED:
                        continue
                    if crange != np.inf and _hyp(x[r] - x[sender], y[r] - y[sender]) > crange:
                        continue
                    mask |= np.int64(1) << r
            else:
                # relay: everyone connected to the sender through robots within range
                reach = np.int64(1) << sender
                grew = True
                while grew:
                    grew = False
                    for r in range(R):
                        if ((reach >> r) & 1) != 0 or state[r] == FAILED:
                            continue
                        for q in range(R):
                            if ((reach >> q) & 1) != 0 and _hyp(x[r] - x[q], y[r] - y[q]) <= crange:
                                reach |= np.int64(1) << r
                                grew = True
                                break
                mask = reach & ~(np.int64(1) << sender)
            if loss > 0.0:
                for r in range(R):
                    if ((mask >> r) & 1) != 0:
                        out_count[C_SENT] += 1
                        if loss >= 1.0 or link_draw_at(lkey, sender, r) < loss:
                            mask &= ~(np.int64(1) << r)
                            out_count[C_LOST] += 1
                            if trace:
                                ev = _ev(ev, nev, t, EV_LOST, r, int(msg[nb, m, M_PART]), float(sender), msg[nb, m, M_KIND])
                                nev += 1
            else:
                for r in range(R):
                    if ((mask >> r) & 1) != 0:
                        out_count[C_SENT] += 1
            mmask[nb, m] = mask
        cur = nb
        if trace:
            for r in range(R):
                tr_r[t, r, 0] = x[r]
                tr_r[t, r, 1] = y[r]
                tr_r[t, r, 2] = math.atan2(hy[r], hx[r])
                tr_r[t, r, 3] = state[r]
                tr_r[t, r, 4] = target[r]
            for j in range(P):
                tr_p[t, j, 0] = px[j]
                tr_p[t, j, 1] = py[j]
                tr_p[t, j, 2] = status[j]
                tr_p[t, j, 3] = prio[j]
            for k in range(D):
                tr_d[t, k, 0] = dx[k]
                tr_d[t, k, 1] = dy[k]

    out_state[:, :] = st_time
    done = n_done == P
    score = t if done else penalty
    return t, score, done, tr_r, tr_p, tr_d, ev, nev


@njit(cache=True, error_model="numpy")
def _descend(x: float, y: float, tx: float, ty: float, clear: float, fv: np.ndarray, ny: int, nx: int, cell: float,
             obs: np.ndarray, known: np.ndarray, bb: np.ndarray):
    """The point to aim at down the distance field ``fv`` from (x, y), up to LOOKAHEAD cells ahead.

    Returns:
        ``(sub_x, sub_y)``: a cell centre, or the target itself when the field gives no way.
    """
    c = cell_of(x, y, cell, ny, nx)
    best = -1
    for step in range(LOOKAHEAD):
        ci = c // nx
        cj = c - ci * nx
        here = fv[c]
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
                dd = _hyp((j + 0.5) * cell - tx, (i + 0.5) * cell - ty)
                if v < nval or (v == nval and dd < ndist):
                    nval = v
                    ndist = dd
                    nxt = n
        if nxt < 0 or (here >= 0 and nval >= here):
            break
        c = nxt
        ci = c // nx
        cj = c - ci * nx
        if step == 0 or _los(x, y, (cj + 0.5) * cell, (ci + 0.5) * cell, clear, obs, known, bb):
            best = c
        else:
            break
    if best < 0:
        return tx, ty
    bi = best // nx
    bj = best - bi * nx
    return (bj + 0.5) * cell, (bi + 0.5) * cell


@njit(cache=True, error_model="numpy", inline="always")
def _steer(i: int, x: float, y: float, tx: float, ty: float, clear: float, fi: int, map_ver: int, t: int,
           nav_i: np.ndarray, nav_f: np.ndarray, obs: np.ndarray, known: np.ndarray, bb: np.ndarray, blocked: np.ndarray,
           fields: np.ndarray, field_trust: np.ndarray, field_tc: np.ndarray, queue: np.ndarray, ncell: float, gny: int,
           gnx: int, out_count: np.ndarray):
    """The direction (dx, dy), not normalised, for body ``i`` (a robot, or R + part) at (x, y) toward (tx, ty) using field row ``fi``.

    Straight while the line is clear of known debris; else down the field. The answer is cached
    (``nav_i``, ``nav_f``): a clear line stays clear while the body follows it, the map is
    unchanged and the target has not moved; a sub-goal from the field holds for a few steps.
    """
    if obs.shape[0] == 0 or fi < 0:
        return tx - x, ty - y
    if nav_i[i, 0] == fi and nav_i[i, 1] == map_ver and abs(nav_f[i, 2] - tx) + abs(nav_f[i, 3] - ty) < 0.5:
        if nav_i[i, 2] == 0:
            return tx - x, ty - y
        ex = nav_f[i, 0] - x
        ey = nav_f[i, 1] - y
        if t < nav_i[i, 3] and ex * ex + ey * ey > 0.25 * ncell * ncell:
            return ex, ey
    nav_i[i, 0] = fi
    nav_i[i, 1] = map_ver
    nav_f[i, 2] = tx
    nav_f[i, 3] = ty
    if _los(x, y, tx, ty, clear, obs, known, bb):
        nav_i[i, 2] = 0
        return tx - x, ty - y
    tc = cell_of(tx, ty, ncell, gny, gnx)
    here = fields[fi, cell_of(x, y, ncell, gny, gnx)]
    if field_tc[fi] != tc or field_trust[fi] < 0 or (field_trust[fi] < EXACT and (here < 0 or here > field_trust[fi])):
        bfs_field(blocked, tc, fields[fi], queue)
        field_trust[fi] = EXACT
        field_tc[fi] = tc
        out_count[C_FIELDS] += 1
    sx, sy = _descend(x, y, tx, ty, clear, fields[fi], gny, gnx, ncell, obs, known, bb)
    nav_i[i, 2] = 1
    nav_i[i, 3] = t + 4
    nav_f[i, 0] = sx
    nav_f[i, 1] = sy
    return sx - x, sy - y


@njit(cache=True)
def work_size(sf: np.ndarray, si: np.ndarray, s: int) -> int:
    """Scratch elements :func:`simulate` needs for scenario ``s``."""
    gny = max(1, int(math.ceil(sf[s, F_H] / sf[s, F_NAVCELL])))
    gnx = max(1, int(math.ceil(sf[s, F_W] / sf[s, F_NAVCELL])))
    return (si[s, I_NP] + 1) * gny * gnx


@njit(cache=True, parallel=True, error_model="numpy")
def run_batch(
    m_scen: np.ndarray, m_weight: np.ndarray, m_trial: np.ndarray, m_conf: np.ndarray, weights: np.ndarray, seed: np.uint64,
    sf: np.ndarray, si: np.ndarray, skey: np.ndarray, rf: np.ndarray, rcap: np.ndarray, pf: np.ndarray, pcap: np.ndarray,
    obs_all: np.ndarray, df: np.ndarray, aptr: np.ndarray, aidx: np.ndarray,
    out_steps: np.ndarray, out_score: np.ndarray, out_done: np.ndarray, out_deliv: np.ndarray, off_p: np.ndarray,
    out_state: np.ndarray, off_r: np.ndarray, out_count: np.ndarray,
) -> None:
    """Run missions in parallel (one per index of ``m_scen``), writing into the ``out_*`` arrays.

    Args:
        m_scen, m_weight, m_trial: int64 (M,): each mission's scenario, weight-set row and trial.
        m_conf: bool (M,): each mission's conflict switch.
        weights: float64 (n_sets, 7).
        seed: The experiment's seed.
        out_steps, out_score: int64 (M,). out_done: bool (M,).
        out_deliv: int32 (sum of parts,), mission ``i``'s parts at ``off_p[i]``.
        out_state: int32 (sum of robots, NSTATE), mission ``i``'s robots at ``off_r[i]``.
        out_count: int64 (M, NCOUNT).
    """
    M = m_scen.shape[0]
    need = 1
    for s in range(sf.shape[0]):
        need = max(need, work_size(sf, si, s))
    # missions go in chunks; each chunk reuses one scratch buffer. Which chunk a mission is in
    # changes nothing in its result.
    size = max(1, min(16, M // 64 + 1))
    nchunk = (M + size - 1) // size
    for c in prange(nchunk):
        work = np.empty(need, dtype=np.int32)
        for i in range(c * size, min(M, (c + 1) * size)):
            s = m_scen[i]
            nP = si[s, I_NP]
            nR = si[s, I_NR]
            res = simulate(
                s, weights[m_weight[i]], seed, m_trial[i], m_conf[i], False,
                sf, si, skey, rf, rcap, pf, pcap, obs_all, df, aptr, aidx,
                out_deliv[off_p[i]: off_p[i] + nP], out_state[off_r[i]: off_r[i] + nR], out_count[i], work,
            )
            out_steps[i] = res[0]
            out_score[i] = res[1]
            out_done[i] = res[2]
