"""The mission state: everything one mission needs between two steps, as records of arrays.

A :class:`Mission` groups: the mission's constants (:class:`Scen`: the packed scenario's numbers,
the weights, the switches, the random root), the robots (:class:`Robots`), the allocation
policy's state (:class:`Bids`, the immune protocol's bids), the parts (:class:`Parts`), the moving
obstacles (:class:`Dynamic`), the team's navigation map and caches (:class:`Nav`), the two
message buffers (:class:`Comms`), the scalars that change (``sc``: step, parts delivered, map and
lying-part versions, current buffer; see ``SC_*`` in :mod:`.phases.common`) and the counters
(``count``, ``COUNTER_NAMES``).

Each group is a numba ``structref`` (one pointer; measured, a named tuple of the same arrays is
passed by value, every array of it counted at every call, and the engine ran 23 times slower),
and the phases receive them as borrowed handles (:mod:`.borrowed`; counted structrefs still cost
3.5 times the single-function kernel). A :class:`Log` holds what a traced mission records. The
arrays inside are mutable; a state is copied by copying
its arrays (:func:`copy_mission`), and the random streams live in it, so a copy replays the same
mission. From Python every field reads as an attribute (``m.pt.deliv``).

Units: lengths in world units, time in steps, angles in radians, speeds in units per step.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.core import config as numba_config
from numba.core import types
from numba.experimental import structref

from rescuebots.engine.pack import (
    D_H,
    D_RAD,
    D_SD,
    D_SPEED,
    D_WALK,
    D_X,
    D_Y,
    F_EXPCELL,
    F_FPROB,
    F_GR,
    F_GX,
    F_GY,
    F_H,
    F_INBOUND,
    F_INFLATE,
    F_LOSS,
    F_NAVCELL,
    F_NORM,
    F_P0,
    F_RANGE,
    F_THR,
    F_W,
    I_AID,
    I_AOFF,
    I_BUNDLE,
    I_DOFF,
    I_FDUR,
    I_FW0,
    I_FW1,
    I_ND,
    I_NO,
    I_NP,
    I_NR,
    I_OOFF,
    I_FCOUNT,
    I_COLLIDE,
    I_CONFLICTS,
    I_KNOW,
    I_FKIND,
    I_PATIENCE,
    I_PENALTY,
    I_POFF,
    I_RECALL,
    I_RELAY,
    I_ROFF,
    I_STEPS,
    P_EFF,
    P_RAD,
    P_W,
    P_X,
    P_Y,
    R_CAP,
    R_COST,
    R_H,
    R_RAD,
    R_RANGE,
    R_SPEED,
    R_TURN,
    R_X,
    R_Y,
)
from rescuebots.engine.allocators.cbba import n_slots_for
from rescuebots.engine.phases.common import AUCTION, CBBA, IMMUNE, NMF, ORACLE, NO_ORDER, NSC, NSTATE, SC_CUR, SC_DONE, SC_T
from rescuebots.engine.phases.navigation import bboxes
from rescuebots.engine.phases.record import NKB, record
from rescuebots.engine.phases.coverage import TILE, tiles
from rescuebots.engine.phases.spatial import bin_boxes, grid_shape
from rescuebots.engine.rng import (
    STREAM_FAULTS,
    STREAM_MOVING,
    STREAM_ORDER,
    STREAM_SEARCH,
    mission_key,
    stream,
    uniform,
)


#: The most bids an auctioneer keeps (the cheapest): far more capacity than any part needs.
BOOK = 32


class _Record(types.StructRef):
    """A group of the mission state: its fields keep the types they are built with."""

    def preprocess_fields(self, fields):
        return tuple((name, types.unliteral(typ)) for name, typ in fields)


class Scen(structref.StructRefProxy):
    """The mission's constants: the packed scenario's numbers, the weights (``w`` (R, 7), each robot's), the switches, the random
    root; robots' own numbers (R,), parts' (P,), moving obstacles' (D,); the grid of the static
    obstacles (cells ``ocell`` wide, ``onx`` x ``ony``, each obstacle binned by its bounding box:
    ``ostart``, ``oitems``), the shape of the parts' grid (``pcell``, ``pnx``, ``pny``; see
    :mod:`.phases.spatial`), the largest part radius ``prmax``, whether robots and pushed parts are
    bodies to one another (``collide``: ``world.robot_collisions``), and the robots' grid for it
    (``rcell``, ``rnx``, ``rny``; ``rreach``: how far a robot can be from where it was binned, plus
    the largest robot radius: :func:`rescuebots.engine.phases.navigation.bodies_hit`), and whether
    each robot acts on its own knowledge (``own``: ``communication.knowledge`` is own, MODEL.md 14;
    never under the oracle, which knows everything)."""

    FIELDS = tuple([
    "W", "H", "gx", "gy", "gr", "loss", "crange", "thr", "cinbound", "ncell", "ecell", "inflate", "fprob", "fkind", "limit", "penalty", "recall",
    "aid_every", "relay", "conflicts", "allocator", "R", "P", "D", "NO", "enx", "eny", "gny", "gnx", "MCAP", "root",
    "w", "norm", "obs", "bb", "ptr", "aidx",
    "spd", "cturn", "sturn", "rrad", "rcapy", "rcost", "rng", "caps",
    "prad", "pw", "peff", "pload", "pbit", "patience",
    "dr", "dwalk", "dsd", "dspeed",
    "ocell", "onx", "ony", "ostart", "oitems", "pcell", "pnx", "pny", "prmax", "collide", "rcell", "rnx", "rny", "rreach", "own",
])


@structref.register
class ScenType(_Record):
    """The numba type of :class:`Scen`."""


structref.define_proxy(Scen, ScenType, list(Scen.FIELDS))


class Robots(structref.StructRefProxy):
    """The robots (R,): pose (x, y, unit heading hx, hy), state and target part, search waypoint,
    progress toward a target, faults, own coverage map, sensing caches, what each heard of parts,
    time per state, each robot's search stream, the step at which its current wait runs out of patience (``wait_until``), and
    the stream ``ostream`` from which each step's order of the robots is drawn (MODEL.md 14: no
    robot wins by its id), and the robots binned on their grid (``rgstart``, ``rgitems``,
    ``rgfill``; see :mod:`rescuebots.engine.phases.spatial`), and, with ``knowledge: own``, each
    robot's own view of the task graph (``vprio``, ``vrem`` (R, P): the priorities and which parts
    it believes still to deliver; ``ndlv`` (R,): the deliveries it knows of; all empty otherwise);
    where each robot believes a part it keeps in mind lies (``mem_x``, ``mem_y`` (R, P), with ``heard_free``).

    The coverage maps are stored in tiles (see :mod:`rescuebots.engine.phases.coverage`): ``vtile``
    (R, tiles) int32, each robot's tile in the pool or -1; ``vpool``, the tiles' counts; ``vused``
    (1,), the tiles in use."""

    FIELDS = tuple([
    "x", "y", "hx", "hy", "state", "target", "wx", "wy", "wp_until", "best_d", "best_t", "fail_at", "recover_at",
    "vtile", "vpool", "vused", "ecur", "so_f", "sp_f", "sp_ver", "heard_free", "heard_any", "taken_until", "announced_at", "st_time", "search",
    "wait_until", "ostream", "aim_x", "aim_y", "rgstart", "rgitems", "rgfill", "vprio", "vrem", "ndlv", "mem_x", "mem_y",
])


@structref.register
class RobotsType(_Record):
    """The numba type of :class:`Robots`."""


structref.define_proxy(Robots, RobotsType, list(Robots.FIELDS))


class Bids(structref.StructRefProxy):
    """The allocation policy's state. Each robot's bid (R,): the part, its cost, the call's round, the
    capacity the call needs, the capacity of better bids heard, the decision it comes from, where
    the call said the part was (``x``, ``y``) and, in the auction, who called it (``seller``) and
    whether the bid has gone (``sent``). The
    auction's books, one per auctioneer: the part auctioned (``book_part``, -1: none), its round
    and the best bids heard, at most ``BOOK`` (``book_n``, ``book_who``, ``book_cost``, ``book_cap``,
    (R, BOOK)). The oracle's signature of the situation it last solved (``osig``, (4,)). CBBA's
    tables (:mod:`rescuebots.engine.allocators.cbba`), per robot and task (R, P x slots): the winner
    it believes (``cb_z``), its bid, capacity and the step of the news (``cb_y``, ``cb_wcap``,
    ``cb_tau``), whether to broadcast it (``cb_changed``); per robot and part (R, P): known, and
    where (``cb_known``, ``cb_kx``, ``cb_ky``); its bundle and path (R, L) with their lengths, and
    whether to build anew (``cb_dirty``). A policy's arrays are empty under the others (CBBA's
    knowledge, ``cb_known``, ``cb_kx``, ``cb_ky`` and ``cb_dirty``, is kept too in a mission driven
    from outside, :mod:`rescuebots.env`). The orders given from outside for the next step
    (``order`` (R,): ``NO_ORDER``, ``ORDER_SEARCH`` or a part; :func:`rescuebots.engine.phases.allocation.obey`)."""

    FIELDS = tuple(["part", "cost", "round", "need", "better", "origin", "x", "y", "seller", "sent",
                    "book_part", "book_round", "book_n", "book_who", "book_cost", "book_cap", "osig",
                    "cb_y", "cb_z", "cb_tau", "cb_wcap", "cb_changed", "cb_known", "cb_kx", "cb_ky", "cb_bundle", "cb_nb", "cb_path",
                    "cb_np", "cb_dirty", "order"])


@structref.register
class BidsType(_Record):
    """The numba type of :class:`Bids`."""


structref.define_proxy(Bids, BidsType, list(Bids.FIELDS))


class Parts(structref.StructRefProxy):
    """The parts (P,): position, unit heading of a pushed part (``phx``, ``phy``), status, capacity and count of robots attached, aid, last calls,
    priority, whether still in the task graph, each one's delivery step (-1: not delivered) and whether
    any robot has sensed it (``seen``); scratch rebuilt each step: the
    parts binned on their grid (``gstart``, ``gitems``, ``gfill``; ``cand`` the candidates of one
    look) and each part's pushers in id order (``pstart``, ``pitems``, ``pfill``)."""

    FIELDS = tuple(["px", "py", "phx", "phy", "status", "att_cap", "att_n", "aid_open", "last_call", "last_aid", "prio", "remaining", "deliv", "seen",
                    "gstart", "gitems", "gfill", "cand", "pstart", "pitems", "pfill"])


@structref.register
class PartsType(_Record):
    """The numba type of :class:`Parts`."""


structref.define_proxy(Parts, PartsType, list(Parts.FIELDS))


class Dynamic(structref.StructRefProxy):
    """The moving obstacles (D,): position, heading (radians) and its (cos, sin) ``dc`` (D, 2), their stream and its spare normal draw
    (:func:`rescuebots.engine.rng.normal`), and whether each was turned round last step (``stuck``)."""

    FIELDS = tuple(["dx", "dy", "dh", "dc", "env", "spare", "stuck"])


@structref.register
class DynamicType(_Record):
    """The numba type of :class:`Dynamic`."""


structref.define_proxy(Dynamic, DynamicType, list(Dynamic.FIELDS))


class Nav(structref.StructRefProxy):
    """Navigation: the debris maps on the grid (``blocked`` (K, ny, nx)) with their known obstacles
    (``known`` (K, NO)) and versions (``mapver`` (K,), counting what each map has learnt): one map,
    the team's, K = 1, or each robot's own with ``knowledge: own`` (K = R, MODEL.md 14); distance
    fields with their trust and target cell, built lazily (the last complete level, whether whole,
    whether cells not reached yet were blocked: see :func:`rescuebots.model.grid.field_ready`): on
    the team's map one per part and one for the goal (P + 1 rows), on own maps one per robot, toward
    wherever it heads (R rows; a pushed part steers on its lead pusher's); the BFS queue, and the
    steering caches."""

    FIELDS = tuple(["blocked", "known", "fields", "field_trust", "field_tc", "field_level", "field_done", "field_pending",
                    "queue", "nav_i", "nav_f", "mapver"])


@structref.register
class NavType(_Record):
    """The numba type of :class:`Nav`."""


structref.define_proxy(Nav, NavType, list(Nav.FIELDS))


class Comms(structref.StructRefProxy):
    """Two message buffers (delivered this step / filled this step): records (2, MCAP, NMF), recipients
    as bits (2, MCAP, ceil(R / 64)) and counts (2,); and the addressing grid (see
    :func:`rescuebots.engine.phases.messages.neighbourhoods`): its shape ``grid`` (nx, ny), the cells' width
    ``cellw`` (1,), the robots binned (``cell_start``, ``cell_items``, ``fill``)
    and, with relay, each robot's component ``comp`` (BFS ``queue``); which robots' transmitters
    are down (``silent`` (R,), a ``mute`` fault: they send nothing and relay nothing, and still hear)."""

    FIELDS = tuple(["msg", "rec", "nmsg", "grid", "cellw", "cell_start", "cell_items", "fill", "comp", "queue", "silent"])


@structref.register
class CommsType(_Record):
    """The numba type of :class:`Comms`."""


structref.define_proxy(Comms, CommsType, list(Comms.FIELDS))


class Log(structref.StructRefProxy):
    """What a traced mission records: ``on`` (whether it traces), the events ``ev`` (rows, 6) and their
    count ``n``, each step's robots ``rob`` (steps + 1, R, 5), parts ``part`` (steps + 1, P, 4) and
    moving obstacles ``dyn`` (steps + 1, D, 2); what the robots know: the step each debris map learnt
    each obstacle (``known_at`` (maps, NO), -1: not yet), the changes of belief ``kev`` (rows, 7) and
    their count ``kn``, and each robot's last recorded belief of each part ``klast`` (R, P, 4) (see
    :func:`rescuebots.engine.phases.record.record` and :class:`rescuebots.engine.api.Trace`)."""

    FIELDS = tuple(["on", "ev", "n", "rob", "part", "dyn", "known_at", "kev", "kn", "klast"])


@structref.register
class LogType(_Record):
    """The numba type of :class:`Log`."""


structref.define_proxy(Log, LogType, list(Log.FIELDS))


class Mission(structref.StructRefProxy):
    """One mission between two steps: the groups above, the scalars that change (``sc``, see ``SC_*`` in
    :mod:`.phases.common`), the counters (``count``) and the fault stream."""

    FIELDS = tuple(["c", "rb", "bd", "pt", "dyn", "nav", "cm", "log", "sc", "count", "fstream"])


@structref.register
class MissionType(_Record):
    """The numba type of :class:`Mission`."""


structref.define_proxy(Mission, MissionType, list(Mission.FIELDS))


if numba_config.DISABLE_JIT:  # plain Python (the determinism checker's reference run): plain records

    def _plain(proxy: type) -> type:
        def __init__(self, *values) -> None:  # noqa: ANN001, N807
            self.__dict__.update(zip(proxy.FIELDS, values))

        return type(proxy.__name__, (), {"FIELDS": proxy.FIELDS, "__init__": __init__, "__doc__": proxy.__doc__,
                                         "__module__": __name__})

    Scen, Robots, Bids, Parts, Dynamic, Nav, Comms, Log, Mission = (  # noqa: F811
        _plain(p) for p in (Scen, Robots, Bids, Parts, Dynamic, Nav, Comms, Log, Mission))


@njit(cache=True, error_model="numpy")
def new_mission(s: int, w: np.ndarray, seed: np.uint64, trial: int, conflicts: int, allocator: int, trace: bool,
                sf: np.ndarray, si: np.ndarray, skey: np.ndarray, rf: np.ndarray, rcap: np.ndarray, pf: np.ndarray, pcap: np.ndarray,
                obs_all: np.ndarray, df: np.ndarray, aptr: np.ndarray, aidx: np.ndarray,
                out_count: np.ndarray, work: np.ndarray) -> Mission:
    """The state at step 0 of scenario ``s`` of a packed suite, for one seed and trial.

    Args:
        s: Scenario index in the packed arrays (:mod:`rescuebots.engine.pack`).
        w: The seven weights, shape (7,).
        seed, trial: With the scenario's key, they fix every random draw (:mod:`rescuebots.engine.rng`).
        conflicts: The run's conflict switch, an int64 bit mask (in-process 1, in-bound 2, aiding 4:
            :func:`rescuebots.model.scenario.conflict_mask`); the mission makes the decisions both it and the
            scenario's ``protocol.conflicts`` name (MODEL.md 9; immune only).
        allocator: The allocation policy, an index of
            :data:`rescuebots.engine.phases.allocation.ALLOCATOR_NAMES` (0 is the immune protocol).
        trace: Whether the mission records every step and event in its :class:`Log`.
        out_count: int64 (NCOUNT,): only its length is read (the mission keeps its own counters).
        work: int32 scratch of at least ``work_size`` elements: the distance fields live in it.
    """
    W = sf[s, F_W]
    H = sf[s, F_H]
    ncell = sf[s, F_NAVCELL]
    ecell = sf[s, F_EXPCELL]
    fprob = sf[s, F_FPROB]
    R = si[s, I_NR]
    P = si[s, I_NP]
    ro = si[s, I_ROFF]
    po = si[s, I_POFF]
    obs = obs_all[si[s, I_OOFF]: si[s, I_OOFF] + si[s, I_NO]]
    NO = obs.shape[0]
    D = si[s, I_ND]
    do = si[s, I_DOFF]
    # random streams, one per purpose (MODEL.md 16)
    root = mission_key(seed, skey[s], np.uint64(trial))
    roots = np.empty(1, dtype=np.uint64)  # an array, not a scalar: it keeps its type through Python
    roots[0] = root
    env = np.empty(1, dtype=np.uint64)
    env[0] = stream(root, STREAM_MOVING, 0)
    fstream = np.empty(1, dtype=np.uint64)
    fstream[0] = stream(root, STREAM_FAULTS, 0)
    search = np.empty(R, dtype=np.uint64)
    for r in range(R):
        search[r] = stream(root, STREAM_SEARCH, r)
    # robots
    fail_at = -np.ones(R, dtype=np.int64)
    recover_at = -np.ones(R, dtype=np.int64)
    if si[s, I_FCOUNT] >= 0:
        # exactly ``count`` robots fail, chosen at random (a partial Fisher-Yates shuffle), each at
        # a step drawn uniformly in the window; the faults are on when any robot fails
        order = np.arange(R)
        k = min(si[s, I_FCOUNT], R)
        for q in range(k):
            e = q + int(uniform(fstream) * (R - q))
            order[q], order[e] = order[e], order[q]
            a = si[s, I_FW0]
            b = si[s, I_FW1]
            fail_at[order[q]] = max(1, a + int(uniform(fstream) * (b - a + 1)))
            if si[s, I_FDUR] > 0:
                recover_at[order[q]] = fail_at[order[q]] + si[s, I_FDUR]
        fprob = 1.0 if k > 0 else 0.0
    elif fprob > 0.0:
        for r in range(R):
            if uniform(fstream) < fprob:
                a = si[s, I_FW0]
                b = si[s, I_FW1]
                fail_at[r] = max(1, a + int(uniform(fstream) * (b - a + 1)))
                if si[s, I_FDUR] > 0:
                    recover_at[r] = fail_at[r] + si[s, I_FDUR]
    enx = max(1, int(math.ceil(W / ecell)))
    eny = max(1, int(math.ceil(H / ecell)))
    prmax = 0.0
    for j in range(P):
        prmax = max(prmax, pf[po + j, P_RAD])
    # the robots' grid (bodies, MODEL.md 2): binned at the start of a phase that moves robots, a robot
    # is then at most its speed from where it was binned, or a rim walk (0.3 rad round a part it touches)
    rrmax = 0.0
    vmax = 0.0
    for r in range(R):
        rrmax = max(rrmax, rf[ro + r, R_RAD])
        vmax = max(vmax, rf[ro + r, R_SPEED])
    rreach = max(vmax, 0.3 * (prmax + rrmax + 0.5)) + rrmax  # 0.5: transport.CONTACT
    rcell, rnx, rny = grid_shape(W, H, rreach + rrmax, R)
    own = si[s, I_KNOW] != 0 and allocator != ORACLE  # the oracle knows everything (MODEL.md 15)
    KR = R if own else 0
    x = rf[ro:ro + R, R_X].copy()
    y = rf[ro:ro + R, R_Y].copy()
    rb = Robots(
        x, y, np.cos(rf[ro:ro + R, R_H]), np.sin(rf[ro:ro + R, R_H]), np.zeros(R, dtype=np.int64), -np.ones(R, dtype=np.int64),
        x.copy(), y.copy(), np.zeros(R, dtype=np.int64), np.full(R, np.inf), np.zeros(R, dtype=np.int64), fail_at, recover_at,
        -np.ones((R, tiles(enx * eny)), dtype=np.int32), np.zeros(4 * TILE * max(R, 1), dtype=np.int32), np.zeros(1, dtype=np.int64),
        -np.ones(R, dtype=np.int64), np.zeros((R, 3)), np.zeros((R, 3)),
        -np.ones(R, dtype=np.int64), np.zeros((R, P), dtype=np.bool_), np.zeros(R, dtype=np.bool_), np.zeros((R, P), dtype=np.int64),
        np.full((R, P), -(1 << 40), dtype=np.int64), np.zeros((R, NSTATE), dtype=np.int32), search,
        np.zeros(R, dtype=np.int64), np.full(1, stream(root, STREAM_ORDER, 0), dtype=np.uint64),
        np.zeros(R), np.zeros(R), np.zeros(rnx * rny + 1, dtype=np.int64), np.zeros(max(R, 1), dtype=np.int64),
        np.zeros(rnx * rny + 1, dtype=np.int64), np.full((KR, P), sf[s, F_P0]), np.ones((KR, P), dtype=np.bool_),
        np.zeros(KR, dtype=np.int64), np.zeros((R, P)), np.zeros((R, P)),
    )
    book = min(R, BOOK) if allocator == AUCTION else 0
    L = si[s, I_BUNDLE] if allocator == CBBA else 0
    cy, cz, ctau, cwcap, cchanged, cknown, ckx, cky, cbundle, cnb, cpath, cnp, cdirty = cbba_tables(R, P, L)
    bd = Bids(-np.ones(R, dtype=np.int64), np.zeros(R), np.zeros(R, dtype=np.int64), np.zeros(R), np.zeros(R), np.zeros(R, dtype=np.int64),
              np.zeros(R), np.zeros(R), -np.ones(R, dtype=np.int64), np.zeros(R, dtype=np.bool_),
              -np.ones(R, dtype=np.int64), np.zeros(R, dtype=np.int64), np.zeros(R, dtype=np.int64),
              np.zeros((R, book), dtype=np.int64), np.zeros((R, book)), np.zeros((R, book)), -np.ones(4, dtype=np.int64),
              cy, cz, ctau, cwcap, cchanged, cknown, ckx, cky, cbundle, cnb, cpath, cnp, cdirty, np.full(R, NO_ORDER, dtype=np.int64))
    # parts
    deliv = np.full(P, -1, dtype=np.int32)
    # the grids (see .phases.spatial): obstacles by their boxes; parts within any robot's sensing reach
    bbs = bboxes(obs)
    ocell, onx, ony = grid_shape(W, H, 0.0, NO)
    ostart, oitems = bin_boxes(bbs, ocell, onx, ony)
    reach = 0.0
    for r in range(R):
        reach = max(reach, rf[ro + r, R_RANGE])
    pcell, pnx, pny = grid_shape(W, H, reach + prmax, P)
    pt = Parts(
        pf[po:po + P, P_X].copy(), pf[po:po + P, P_Y].copy(), np.ones(P), np.zeros(P), np.zeros(P, dtype=np.int64), np.zeros(P), np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.bool_), np.full(P, -(1 << 40), dtype=np.int64), np.full(P, -(1 << 40), dtype=np.int64),
        np.full(P, sf[s, F_P0]), np.ones(P, dtype=np.bool_), deliv, np.zeros(P, dtype=np.bool_),
        np.zeros(pnx * pny + 1, dtype=np.int64), np.zeros(P, dtype=np.int64), np.zeros(pnx * pny + 1, dtype=np.int64),
        np.zeros(P, dtype=np.int64), np.zeros(P + 1, dtype=np.int64), np.zeros(max(R, 1), dtype=np.int64),
        np.zeros(P + 1, dtype=np.int64),
    )
    dh = df[do:do + D, D_H].copy()
    dc = np.empty((D, 2))
    for k in range(D):  # math's cos and sin, as the moving obstacles' phase uses (numpy's may differ in the last bit)
        dc[k, 0] = math.cos(dh[k])
        dc[k, 1] = math.sin(dh[k])
    dyn = Dynamic(df[do:do + D, D_X].copy(), df[do:do + D, D_Y].copy(), dh, dc, env, np.zeros(2), np.zeros(D, dtype=np.bool_))
    # navigation: the team's map, field rows part j and the goal (row P); or each robot's own map,
    # and a field row for each robot (knowledge own)
    gny = max(1, int(math.ceil(H / ncell)))
    gnx = max(1, int(math.ceil(W / ncell)))
    K = R if own else 1
    NFR = R if own else P + 1
    nav = Nav(
        np.zeros((K, gny, gnx), dtype=np.bool_), np.zeros((K, NO), dtype=np.bool_), work[: NFR * gny * gnx].reshape((NFR, gny * gnx)),
        -np.ones(NFR, dtype=np.int64), -np.ones(NFR, dtype=np.int64), np.zeros(NFR, dtype=np.int64),
        np.zeros(NFR, dtype=np.bool_), np.zeros(NFR, dtype=np.bool_), np.empty(gny * gnx, dtype=np.int64),
        np.full((R + P, 4), -1, dtype=np.int64), np.zeros((R + P, 4)), np.zeros(K, dtype=np.int64),
    )
    # room for a step's messages: with own knowledge, every robot may tell of every obstacle at once
    MCAP = 4 * R + 2 * P + 16 + (R * NO if own else 0)
    cm = new_comms(sf[s, F_RANGE], W, H, R, MCAP)
    count = np.zeros(out_count.shape[0], dtype=np.int64)
    relay = si[s, I_RELAY] != 0
    wr = np.empty((R, 7))  # each robot's weights (the same for all, unless a driven mission sets them: rescuebots.env)
    for r in range(R):
        wr[r, :] = w
    decide = conflicts & si[s, I_CONFLICTS]  # the run's switch and the scenario's list (MODEL.md 9)
    if allocator != IMMUNE:
        decide = 0  # the conflict decisions are the immune protocol's
    c = Scen(
        W, H, sf[s, F_GX], sf[s, F_GY], sf[s, F_GR], sf[s, F_LOSS], sf[s, F_RANGE], sf[s, F_THR], sf[s, F_INBOUND], ncell, ecell, sf[s, F_INFLATE], fprob,
        si[s, I_FKIND], si[s, I_STEPS], si[s, I_PENALTY], si[s, I_RECALL], si[s, I_AID], relay, decide, allocator, R, P, D, NO, enx, eny, gny,
        gnx, MCAP, roots, wr, sf[s, F_NORM:F_NORM + 7].copy(), obs.copy(), bbs, aptr[si[s, I_AOFF]: si[s, I_AOFF] + P + 1].copy(),
        aidx.copy(), rf[ro:ro + R, R_SPEED].copy(), np.cos(rf[ro:ro + R, R_TURN]), np.sin(rf[ro:ro + R, R_TURN]),
        rf[ro:ro + R, R_RAD].copy(), rf[ro:ro + R, R_CAP].copy(), rf[ro:ro + R, R_COST].copy(), rf[ro:ro + R, R_RANGE].copy(),
        rcap[ro:ro + R].copy(), pf[po:po + P, P_RAD].copy(), pf[po:po + P, P_W].copy(), pf[po:po + P, P_EFF].copy(),
        pf[po:po + P, P_W] * pf[po:po + P, P_EFF], pcap[po:po + P].copy(), si[s, I_PATIENCE], df[do:do + D, D_RAD].copy(), df[do:do + D, D_WALK].copy(), df[do:do + D, D_SD].copy(),
        df[do:do + D, D_SPEED].copy(), ocell, onx, ony, ostart, oitems, pcell, pnx, pny, prmax, si[s, I_COLLIDE] != 0,
        rcell, rnx, rny, rreach, own,
    )
    rows = si[s, I_STEPS] + 1 if trace else 1
    kmaps = nav.known.shape[0] if trace else 1
    log = Log(trace, np.zeros((256 if trace else 1, 6)), 0, np.zeros((rows, R, 5)), np.zeros((rows, P, 4)), np.zeros((rows, D, 2)),
              -np.ones((kmaps, NO if trace else 0), dtype=np.int64), np.zeros((256 if trace else 1, NKB)), 0,
              np.zeros((R if trace else 1, P if trace else 1, 4)))
    if trace:
        record(0, c, rb, bd, pt, dyn, nav, log)
    sc = np.zeros(NSC, dtype=np.int64)
    sc[SC_CUR] = 0
    return Mission(c, rb, bd, pt, dyn, nav, cm, log, sc, count, fstream)


@njit(cache=True, error_model="numpy")
def cbba_tables(R: int, P: int, L: int):
    """CBBA's empty tables for ``R`` robots, ``P`` parts and bundles of ``L`` (all empty when ``L`` is 0: another policy)."""
    T = P * n_slots_for(R) if L > 0 else 0
    Pk = P if L > 0 else 0
    Rk = R if L > 0 else 0
    return (np.zeros((Rk, T)), -np.ones((Rk, T), dtype=np.int64), np.zeros((Rk, T), dtype=np.int64), np.zeros((Rk, T)),
            np.zeros((Rk, T), dtype=np.bool_), np.zeros((Rk, Pk), dtype=np.bool_), np.zeros((Rk, Pk)), np.zeros((Rk, Pk)),
            np.zeros((Rk, L), dtype=np.int64), np.zeros(Rk, dtype=np.int64), np.zeros((Rk, L), dtype=np.int64),
            np.zeros(Rk, dtype=np.int64), np.zeros(Rk, dtype=np.bool_))


@njit(cache=True, error_model="numpy")
def new_comms(crange: float, W: float, H: float, R: int, MCAP: int) -> Comms:
    """Empty message buffers for ``R`` robots, and the addressing grid for range ``crange`` in a
    ``W`` x ``H`` world: cells at least the range wide, and no more than about 4 R of them."""
    grid = np.zeros(2, dtype=np.int64)
    cellw = np.zeros(1)
    ncell = 1
    if crange != np.inf:
        cellw[0], grid[0], grid[1] = grid_shape(W, H, crange, R)
        ncell = grid[0] * grid[1]
    return Comms(np.zeros((2, MCAP, NMF)), np.zeros((2, MCAP, (R + 63) // 64), dtype=np.uint64), np.zeros(2, dtype=np.int64),
                 grid, cellw, np.zeros(ncell + 1, dtype=np.int64), np.zeros(R, dtype=np.int64), np.zeros(ncell + 1, dtype=np.int64),
                 np.zeros(R, dtype=np.int64), np.zeros(R, dtype=np.int64), np.zeros(R, dtype=np.bool_))


@njit(cache=True)
def copy_mission(m: Mission) -> Mission:
    """An independent copy of mission ``m``: every array copied, the random streams with them, so the
    copy, advanced alike, replays the same future."""
    c, rb, bd, pt, dyn, nav, cm, log = m.c, m.rb, m.bd, m.pt, m.dyn, m.nav, m.cm, m.log
    c2 = Scen(
        c.W, c.H, c.gx, c.gy, c.gr, c.loss, c.crange, c.thr, c.cinbound, c.ncell, c.ecell, c.inflate, c.fprob, c.fkind, c.limit, c.penalty, c.recall,
        c.aid_every, c.relay, c.conflicts, c.allocator, c.R, c.P, c.D, c.NO, c.enx, c.eny, c.gny, c.gnx, c.MCAP, c.root.copy(),
        c.w.copy(), c.norm.copy(), c.obs.copy(), c.bb.copy(), c.ptr.copy(), c.aidx.copy(),
        c.spd.copy(), c.cturn.copy(), c.sturn.copy(), c.rrad.copy(), c.rcapy.copy(), c.rcost.copy(), c.rng.copy(), c.caps.copy(),
        c.prad.copy(), c.pw.copy(), c.peff.copy(), c.pload.copy(), c.pbit.copy(), c.patience,
        c.dr.copy(), c.dwalk.copy(), c.dsd.copy(), c.dspeed.copy(), c.ocell, c.onx, c.ony, c.ostart.copy(), c.oitems.copy(),
        c.pcell, c.pnx, c.pny, c.prmax, c.collide, c.rcell, c.rnx, c.rny, c.rreach, c.own,
    )
    rb2 = Robots(
        rb.x.copy(), rb.y.copy(), rb.hx.copy(), rb.hy.copy(), rb.state.copy(), rb.target.copy(), rb.wx.copy(), rb.wy.copy(),
        rb.wp_until.copy(), rb.best_d.copy(), rb.best_t.copy(), rb.fail_at.copy(), rb.recover_at.copy(), rb.vtile.copy(),
        rb.vpool.copy(), rb.vused.copy(),
        rb.ecur.copy(), rb.so_f.copy(), rb.sp_f.copy(), rb.sp_ver.copy(), rb.heard_free.copy(), rb.heard_any.copy(),
        rb.taken_until.copy(), rb.announced_at.copy(), rb.st_time.copy(), rb.search.copy(),
        rb.wait_until.copy(), rb.ostream.copy(), rb.aim_x.copy(), rb.aim_y.copy(), rb.rgstart.copy(), rb.rgitems.copy(),
        rb.rgfill.copy(), rb.vprio.copy(), rb.vrem.copy(), rb.ndlv.copy(), rb.mem_x.copy(), rb.mem_y.copy(),
    )
    bd2 = Bids(bd.part.copy(), bd.cost.copy(), bd.round.copy(), bd.need.copy(), bd.better.copy(), bd.origin.copy(), bd.x.copy(),
               bd.y.copy(), bd.seller.copy(), bd.sent.copy(), bd.book_part.copy(), bd.book_round.copy(), bd.book_n.copy(), bd.book_who.copy(), bd.book_cost.copy(),
               bd.book_cap.copy(), bd.osig.copy(), bd.cb_y.copy(), bd.cb_z.copy(), bd.cb_tau.copy(), bd.cb_wcap.copy(),
               bd.cb_changed.copy(), bd.cb_known.copy(), bd.cb_kx.copy(), bd.cb_ky.copy(), bd.cb_bundle.copy(), bd.cb_nb.copy(),
               bd.cb_path.copy(), bd.cb_np.copy(), bd.cb_dirty.copy(), bd.order.copy())
    pt2 = Parts(
        pt.px.copy(), pt.py.copy(), pt.phx.copy(), pt.phy.copy(), pt.status.copy(), pt.att_cap.copy(), pt.att_n.copy(), pt.aid_open.copy(), pt.last_call.copy(),
        pt.last_aid.copy(), pt.prio.copy(), pt.remaining.copy(), pt.deliv.copy(), pt.seen.copy(), pt.gstart.copy(), pt.gitems.copy(),
        pt.gfill.copy(), pt.cand.copy(), pt.pstart.copy(), pt.pitems.copy(), pt.pfill.copy(),
    )
    dyn2 = Dynamic(dyn.dx.copy(), dyn.dy.copy(), dyn.dh.copy(), dyn.dc.copy(), dyn.env.copy(), dyn.spare.copy(), dyn.stuck.copy())
    nav2 = Nav(
        nav.blocked.copy(), nav.known.copy(), nav.fields.copy(), nav.field_trust.copy(), nav.field_tc.copy(), nav.field_level.copy(),
        nav.field_done.copy(), nav.field_pending.copy(), nav.queue.copy(),
        nav.nav_i.copy(), nav.nav_f.copy(), nav.mapver.copy(),
    )
    cm2 = Comms(cm.msg.copy(), cm.rec.copy(), cm.nmsg.copy(), cm.grid.copy(), cm.cellw.copy(), cm.cell_start.copy(),
                cm.cell_items.copy(), cm.fill.copy(), cm.comp.copy(), cm.queue.copy(), cm.silent.copy())
    log2 = Log(log.on, log.ev.copy(), log.n, log.rob.copy(), log.part.copy(), log.dyn.copy(), log.known_at.copy(), log.kev.copy(), log.kn,
               log.klast.copy())
    return Mission(c2, rb2, bd2, pt2, dyn2, nav2, cm2, log2, m.sc.copy(), m.count.copy(), m.fstream.copy())


@njit(cache=True)
def without_grids(m: Mission) -> None:
    """Make every grid of mission ``m`` one cell (as for a small team), so that each question of
    what is near looks at everything: the reference the grids must equal (MODEL.md is silent on
    grids; they are ours, an optimisation that changes no answer)."""
    c = m.c
    big = max(c.W, c.H, 1e-9)
    c.ocell = max(big, c.ocell)
    c.onx = 1
    c.ony = 1
    c.ostart, c.oitems = bin_boxes(c.bb, c.ocell, 1, 1)
    c.pcell = max(big, c.pcell)
    c.pnx = 1
    c.pny = 1
    c.rcell = max(big, c.rcell)
    c.rnx = 1
    c.rny = 1
    cm = m.cm
    if cm.grid[0] * cm.grid[1] > 1:
        cm.cellw[0] = max(big, cm.cellw[0])
        cm.grid[0] = 1
        cm.grid[1] = 1


@njit(cache=True)
def outputs(m: Mission):
    """What Python reads of mission ``m``: ``(steps, delivered, deliv (P,), state_steps (R, NSTATE),
    counters (NCOUNT,), rob, part, dyn, events, n_events, known_at, beliefs, n_beliefs)`` (the last eight from its
    :class:`Log`)."""
    log = m.log
    return (m.sc[SC_T], m.sc[SC_DONE], m.pt.deliv.copy(), m.rb.st_time.copy(), m.count.copy(), log.rob, log.part, log.dyn,
            log.ev, log.n, log.known_at, log.kev, log.kn)
