"""The mission state: everything one mission needs between two steps, as records of arrays.

The records are declared once, field by field (dtype, shape in named sizes, initial value or packed
column, meaning and unit), in :mod:`rescuebots.engine.fields`, and generated into
:mod:`rescuebots.engine.records`, which this module re-exports. A :class:`Mission` groups the
mission's constants (:class:`Scen`), the robots (:class:`Robots`), their bids (:class:`Bids`), the
records of policy state (:class:`Immune`, :class:`Auction`, :class:`Oracle`, :class:`Cbba`, what
each robot knows of the parts: :class:`Known`, and the orders from outside: :class:`Orders`; each
empty under the policies that do not ask for it), the parts (:class:`Parts`), the moving obstacles (:class:`Dynamic`), navigation
(:class:`Nav`), the two message buffers (:class:`Comms`), the trace (:class:`Log`), the scalars
that change (``sc``: see ``SC_*`` in :mod:`.phases.common`) and the counters (``count``,
``COUNTER_NAMES``). Here: :func:`new_mission`, which computes what is derived from the packed
scenario and sets it by name, and helpers.

Each record is a numba ``structref`` (one pointer; measured, a named tuple of the same arrays is
passed by value, every array of it counted at every call, and the engine ran 23 times slower),
and the phases receive them as borrowed handles (:mod:`.borrowed`; counted structrefs still cost
3.5 times the single-function kernel). The arrays inside are mutable; a state is copied by
copying its arrays (:func:`copy_mission`), and the random streams live in it, so a copy replays the
same mission. Compiled code reads every field as an attribute (``m.pt.deliv``); from Python the
proxies hold the records opaquely (read them in compiled code, or through
:class:`rescuebots.engine.api.Trace`).

Units: lengths in world units, time in steps, angles in radians, speeds in units per step.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rescuebots.engine.allocators.cbba import n_slots_for
from rescuebots.engine.allocators.registry import (
    FLAG_AUCTION,
    FLAG_CBBA,
    FLAG_CONFLICTS,
    FLAG_FULL,
    FLAG_IMMUNE,
    FLAG_KNOWN,
    FLAG_ORACLE,
    FLAG_ORDERS,
    FLAG_QUIET,
)
from rescuebots.engine.borrowed import borrow
from rescuebots.engine.pack import (
    F_FPROB,
    F_H,
    F_W,
    I_AOFF,
    I_BUNDLE,
    I_CONFLICTS,
    I_FCOUNT,
    I_FDUR,
    I_FW0,
    I_FW1,
    I_KNOW,
    I_ND,
    I_NO,
    I_NP,
    I_NR,
    I_OOFF,
    I_STEPS,
)
from rescuebots.engine.phases.common import (
    NSC,
    SC_CUR,
    SC_DONE,
    SC_T,
)
from rescuebots.engine.phases.coverage import TILE, tiles
from rescuebots.engine.phases.navigation import bboxes
from rescuebots.engine.phases.record import record
from rescuebots.engine.phases.spatial import bin_boxes, grid_shape
from rescuebots.engine.records import (  # noqa: F401  (re-exported: the records live there)
    Auction,
    Bids,
    Cbba,
    Comms,
    Dynamic,
    Immune,
    Known,
    Log,
    Mission,
    Nav,
    Oracle,
    Orders,
    Parts,
    Robots,
    Scen,
    Suite,
    alloc_auction,
    alloc_bids,
    alloc_cbba,
    alloc_comms,
    alloc_immune,
    alloc_known,
    alloc_oracle,
    alloc_orders,
    alloc_dynamic,
    alloc_log,
    alloc_nav,
    alloc_parts,
    alloc_robots,
    alloc_scen,
    copy_mission,
    load_dynamic,
    load_parts,
    load_robots,
    load_scen,
)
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


@njit(cache=True, error_model="numpy")
def new_mission(s: int, w: np.ndarray, seed: np.uint64, trial: int, conflicts: int, allocator: int, flags: int, trace: bool,
                q: Suite, ncount: int, work: np.ndarray) -> Mission:
    """The state at step 0 of scenario ``s`` of a packed suite, for one seed and trial.

    Args:
        s: Scenario index in the packed arrays (:mod:`rescuebots.engine.pack`).
        w: The seven weights, shape (7,).
        seed, trial: With the scenario's key, they fix every random draw (:mod:`rescuebots.engine.rng`).
        conflicts: The run's conflict switch, an int64 bit mask (in-process 1, in-bound 2, aiding 4:
            :func:`rescuebots.model.scenario.conflict_mask`); the mission makes the decisions both it and the
            scenario's ``protocol.conflicts`` name (MODEL.md 9; immune only).
        allocator: The allocation policy, its number in :func:`rescuebots.engine.allocators.registry.policies`
            (0 is the immune protocol).
        flags: What its missions need (:attr:`rescuebots.engine.allocators.registry.Policy.flags`): whether
            the conflict switch applies, full information, no messages, and which records of policy state are sized.
        trace: Whether the mission records every step and event in its :class:`Log`.
        q: The packed suite, one record (:class:`rescuebots.engine.records.Suite`: :func:`rescuebots.engine.kernel.suite_record`).
        ncount: The number of counters (``NCOUNT``).
        work: int32 scratch of at least ``work_size`` elements: the distance fields live in it.
    """
    sf, si, rf, rcap, pf, pcap, df = q.sf, q.si, q.rf, q.rcap, q.pf, q.pcap, q.df
    R, P, D, NO = si[s, I_NR], si[s, I_NP], si[s, I_ND], si[s, I_NO]
    W, H = sf[s, F_W], sf[s, F_H]
    # random streams, one per purpose (MODEL.md 16)
    root = mission_key(seed, q.skey[s], np.uint64(trial))
    roots = np.empty(1, dtype=np.uint64)  # an array, not a scalar: it keeps its type through Python
    roots[0] = root
    fstream = np.empty(1, dtype=np.uint64)
    fstream[0] = stream(root, STREAM_FAULTS, 0)
    # the constants: the packed columns, then what is derived from them
    obs = q.obs[si[s, I_OOFF]: si[s, I_OOFF] + NO].copy()
    bbs = bboxes(obs)
    ocell, onx, ony = grid_shape(W, H, 0.0, NO)  # the obstacles' grid, binned by their boxes (.phases.spatial)
    ostart, oitems = bin_boxes(bbs, ocell, onx, ony)
    c = alloc_scen(R=R, P=P, D=D, root=roots, obs=obs, bb=bbs, ptr=q.aptr[si[s, I_AOFF]: si[s, I_AOFF] + P + 1].copy(),
                   aidx=q.aidx.copy(), ostart=ostart, oitems=oitems)
    load_scen(c, s, sf, si, rf, rcap, pf, pcap, df)
    c.ocell, c.onx, c.ony = ocell, onx, ony
    derive(c, w, conflicts & si[s, I_CONFLICTS], allocator, flags, si[s, I_KNOW] != 0)
    # robots: their streams and the faults drawn for them
    rb = alloc_robots(R=R, NT=tiles(c.enx * c.eny), NV=4 * TILE * max(R, 1), P=P, RG=c.rnx * c.rny, KR=R if c.own else 0)
    load_robots(rb, s, sf, si, rf, rcap, pf, pcap, df)
    for r in range(R):
        rb.search[r] = stream(root, STREAM_SEARCH, r)
    rb.ostream[0] = stream(root, STREAM_ORDER, 0)
    c.fprob = draw_faults(rb.fail_at, rb.recover_at, s, si, sf[s, F_FPROB], fstream)
    # the policies' state: the robots' bids, and each record of policy state sized only under the policies that ask for it
    bd = alloc_bids(R=R)
    immune = alloc_immune(RI=R if flags & FLAG_IMMUNE else 0)
    RA = R if flags & FLAG_AUCTION else 0
    auction = alloc_auction(RA=RA, NBOOK=min(R, BOOK) if RA > 0 else 0)
    oracle = alloc_oracle(NSIG=4 if flags & FLAG_ORACLE else 0)
    L = si[s, I_BUNDLE] if flags & FLAG_CBBA else 0
    Rk = R if L > 0 else 0
    cbba = alloc_cbba(Rk=Rk, T=P * n_slots_for(R) if L > 0 else 0, L=L)
    RK = R if flags & FLAG_KNOWN else 0
    known = alloc_known(RK=RK, PK=P if RK > 0 else 0)
    orders = alloc_orders(RO=R if flags & FLAG_ORDERS else 0)
    pt = alloc_parts(P=P, PG=c.pnx * c.pny, R=R, RG=c.rnx * c.rny)
    load_parts(pt, s, sf, si, rf, rcap, pf, pcap, df)
    dyn = alloc_dynamic(D=D)
    load_dynamic(dyn, s, sf, si, rf, rcap, pf, pcap, df)
    for k in range(D):  # math's cos and sin, as the moving obstacles' phase uses (numpy's may differ in the last bit)
        dyn.dc[k, 0] = math.cos(dyn.dh[k])
        dyn.dc[k, 1] = math.sin(dyn.dh[k])
    dyn.env[0] = stream(root, STREAM_MOVING, 0)
    # navigation: the team's map, field rows part j and the goal (row P); or each robot's own map,
    # and a field row for each robot (knowledge own)
    K = R if c.own else 1
    NFR = R if c.own else P + 1
    nav = alloc_nav(K=K, GNY=c.gny, GNX=c.gnx, NO=NO, NFR=NFR, R=R, P=P,
                    fields=work[: NFR * c.gny * c.gnx].reshape((NFR, c.gny * c.gnx)))
    cm = new_comms(c.crange, W, H, R, min(c.MCAP, 4 * R + 2 * P + 16))  # the buffers grow to MCAP as needed (.phases.common.room)
    log = alloc_log(NEV=256 if trace else 1, ROWS=si[s, I_STEPS] + 1 if trace else 1, R=R, P=P, D=D, KM=K if trace else 1,
                    NOK=NO if trace else 0, RL=R if trace else 1, PL=P if trace else 1)
    log.on = trace
    sc = np.zeros(NSC, dtype=np.int64)
    sc[SC_CUR] = 0
    m = Mission(c, rb, bd, immune, auction, oracle, cbba, known, orders, pt, dyn, nav, cm, log, sc, np.zeros(ncount, dtype=np.int64),
                fstream)
    if trace:
        h = borrow(m)  # handles, as every later step records through (one compiled recorder)
        record(0, h.c, h.rb, h.known, h.pt, h.dyn, h.nav, h.log)
    return m


@njit(cache=True, error_model="numpy")
def derive(c: Scen, w: np.ndarray, decide: int, allocator: int, flags: int, own: bool) -> None:
    """Set the constants derived from the packed columns: the grids' shapes (coverage, navigation,
    parts within any robot's sensing reach, robots as bodies), the switches, the message room and
    each robot's weights ``w`` (7,)."""
    c.enx = max(1, int(math.ceil(c.W / c.ecell)))
    c.eny = max(1, int(math.ceil(c.H / c.ecell)))
    c.gny = max(1, int(math.ceil(c.H / c.ncell)))
    c.gnx = max(1, int(math.ceil(c.W / c.ncell)))
    prmax = 0.0
    for j in range(c.P):
        prmax = max(prmax, c.prad[j])
    c.prmax = prmax
    # the robots' grid (bodies, MODEL.md 2): binned at the start of a phase that moves robots, a robot
    # is then at most its speed from where it was binned, or a rim walk (0.3 rad round a part it touches)
    rrmax = 0.0
    vmax = 0.0
    reach = 0.0
    for r in range(c.R):
        rrmax = max(rrmax, c.rrad[r])
        vmax = max(vmax, c.spd[r])
        reach = max(reach, c.rng[r])
    c.rreach = max(vmax, 0.3 * (prmax + rrmax + 0.5)) + rrmax  # 0.5: transport.CONTACT
    c.preach = vmax + prmax + 1e-6  # a part moves only with its pushers, never faster than the fastest
    rcell, rnx, rny = grid_shape(c.W, c.H, c.rreach + rrmax, c.R)
    c.rcell, c.rnx, c.rny = rcell, rnx, rny
    pcell, pnx, pny = grid_shape(c.W, c.H, reach + prmax, c.P)
    c.pcell, c.pnx, c.pny = pcell, pnx, pny
    c.allocator = allocator
    c.conflicts = decide if flags & FLAG_CONFLICTS else 0  # the run's switch and the scenario's list (MODEL.md 9): the immune protocol's
    c.own = own and not flags & FLAG_FULL  # the oracle knows everything (MODEL.md 15)
    c.quiet = (flags & FLAG_QUIET) != 0  # the oracle sends nothing
    # room for a step's messages: with own knowledge, every robot may tell of every obstacle at once
    c.MCAP = 4 * c.R + 2 * c.P + 16 + (c.R * c.NO if c.own else 0)
    for r in range(c.R):  # the same for all, unless a driven mission sets them (rescuebots.env)
        c.w[r, :] = w


@njit(cache=True, error_model="numpy")
def draw_faults(fail_at: np.ndarray, recover_at: np.ndarray, s: int, si: np.ndarray, fprob: float, fstream: np.ndarray) -> float:
    """Draw the robots' fault and recovery steps (``fail_at``, ``recover_at`` (R,), -1: never) from
    the fault stream; return the fault probability the mission keeps (1 when a fixed number fail
    and any does, 0 when none does)."""
    R = fail_at.shape[0]
    a = si[s, I_FW0]
    b = si[s, I_FW1]
    if si[s, I_FCOUNT] >= 0:
        # exactly ``count`` robots fail, chosen at random (a partial Fisher-Yates shuffle), each at
        # a step drawn uniformly in the window; the faults are on when any robot fails
        order = np.arange(R)
        k = min(si[s, I_FCOUNT], R)
        for q in range(k):
            e = q + int(uniform(fstream) * (R - q))
            order[q], order[e] = order[e], order[q]
            fail_at[order[q]] = max(1, a + int(uniform(fstream) * (b - a + 1)))
            if si[s, I_FDUR] > 0:
                recover_at[order[q]] = fail_at[order[q]] + si[s, I_FDUR]
        return 1.0 if k > 0 else 0.0
    if fprob > 0.0:
        for r in range(R):
            if uniform(fstream) < fprob:
                fail_at[r] = max(1, a + int(uniform(fstream) * (b - a + 1)))
                if si[s, I_FDUR] > 0:
                    recover_at[r] = fail_at[r] + si[s, I_FDUR]
    return fprob


@njit(cache=True, error_model="numpy")
def new_comms(crange: float, W: float, H: float, R: int, MROOM: int) -> Comms:
    """Empty message buffers of ``MROOM`` records for ``R`` robots, and the addressing grid for range ``crange`` in a
    ``W`` x ``H`` world: cells at least the range wide, and no more than about 4 R of them."""
    cellw, nx, ny = 0.0, 0, 0
    if crange != np.inf:
        cellw, nx, ny = grid_shape(W, H, crange, R)
    cm = alloc_comms(MROOM=MROOM, NW=(R + 63) // 64, NCELL=nx * ny if crange != np.inf else 1, R=R)
    cm.cellw[0] = cellw
    cm.grid[0] = nx
    cm.grid[1] = ny
    return cm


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
