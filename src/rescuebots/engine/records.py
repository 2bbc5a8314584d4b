"""The mission state's records, their allocation, their loading from the packed suite and the copy
of a mission: written by ``python src/rescuebots/engine/fields.py`` from the table in
:mod:`rescuebots.engine.fields`. Do not edit it: change the table and run that command (a test
checks this file is what the table writes)."""

from __future__ import annotations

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
    I_COLLIDE,
    I_DOFF,
    I_FKIND,
    I_ND,
    I_NO,
    I_NP,
    I_NR,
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
from rescuebots.engine.phases.common import NMF, NO_ORDER, NSTATE
from rescuebots.engine.phases.record import NKB


class _Record(types.StructRef):
    """A record of the mission state: its fields keep the types they are built with."""

    def preprocess_fields(self, fields):
        return tuple((name, types.unliteral(typ)) for name, typ in fields)


class Scen(structref.StructRefProxy):
    """The mission's constants: the packed scenario's numbers, the switches, each robot's weights, the
    random root, robots' own numbers (R,), parts' (P,) and moving obstacles' (D,), and the grids the
    engine bins things on (:mod:`rescuebots.engine.phases.spatial`).

    Attributes:
        W: float64. World width (units). From ``sf[s, F_W]``.
        H: float64. World height (units). From ``sf[s, F_H]``.
        gx: float64. Assembly point (goal), x (units). From ``sf[s, F_GX]``.
        gy: float64. Assembly point (goal), y (units). From ``sf[s, F_GY]``.
        gr: float64. Goal radius: a part is delivered within it (units). From ``sf[s, F_GR]``.
        loss: float64. Probability that a message to one recipient is lost. From ``sf[s, F_LOSS]``.
        crange: float64. Communication range (units; inf: global). From ``sf[s, F_RANGE]``.
        thr: float64. Speed threshold under which a pusher calls for aid (units/step). From ``sf[s, F_THR]``.
        cinbound: float64. Cosine of the in-bound angle (MODEL.md 9). From ``sf[s, F_INBOUND]``.
        ncell: float64. Navigation grid cell (units). From ``sf[s, F_NAVCELL]``.
        ecell: float64. Coverage (explored) grid cell (units). From ``sf[s, F_EXPCELL]``.
        inflate: float64. Obstacle inflation on the navigation grid: largest body radius plus half a cell (units). From ``sf[s, F_INFLATE]``.
        fprob: float64. Probability that a robot fails (1 when a fixed number fail, 0: no faults). Set by ``new_mission``.
        fkind: int64. Fault kind (an index of rescuebots.model.scenario.FAULT_KINDS). From ``si[s, I_FKIND]``.
        limit: int64. Step limit of the mission (steps). From ``si[s, I_STEPS]``.
        penalty: int64. Steps a mission that times out counts (steps). From ``si[s, I_PENALTY]``.
        recall: int64. Recall interval: how long a call or a claim holds (steps). From ``si[s, I_RECALL]``.
        aid_every: int64. Steps between two aid calls for one part (steps). From ``si[s, I_AID]``.
        relay: bool. Whether messages are relayed over connected robots. From ``si[s, I_RELAY] != 0``.
        conflicts: int64. The conflict decisions made, a bit mask (run's switch and scenario's list; for a policy the switch applies to, the immune protocol's). Set by ``new_mission``.
        allocator: int64. The allocation policy, its number in rescuebots.engine.allocators.registry. Set by ``new_mission``.
        quiet: bool. The policy sends no messages (a centralised one: the oracle). Set by ``new_mission``.
        R: int64. Robots. From ``si[s, I_NR]``.
        P: int64. Parts. From ``si[s, I_NP]``.
        D: int64. Moving obstacles. From ``si[s, I_ND]``.
        NO: int64. Static obstacles. From ``si[s, I_NO]``.
        enx: int64. Coverage grid columns. Set by ``new_mission``.
        eny: int64. Coverage grid rows. Set by ``new_mission``.
        gny: int64. Navigation grid rows. Set by ``new_mission``.
        gnx: int64. Navigation grid columns. Set by ``new_mission``.
        MCAP: int64. The most messages one step may send (records; the buffers grow to it as needed). Set by ``new_mission``.
        root: uint64 (1,). The mission's random root (rescuebots.engine.rng.mission_key). Given to the allocator.
        w: float64 (R, 7). Each robot's seven cost weights (the run's, unless a driven mission sets them). Set by ``new_mission``.
        norm: float64 (7,). The cost terms' divisors (rescuebots.model.cost.normalisation). From ``sf[s, F_NORM:F_NORM + 7]``.
        obs: float64 (NO, 5). Static obstacles, packed (rescuebots.model.geometry.pack_obstacles). Given to the allocator.
        bb: float64 (NO, 4). Static obstacles' bounding boxes (units). Given to the allocator.
        ptr: int64 (P + 1,). Task graph: adjacency pointers into aidx. Given to the allocator.
        aidx: int64 (NA,). Task graph: neighbour parts (local indices). Given to the allocator.
        spd: float64 (R,). Robot speed (units/step). From ``rf[ro:ro + R, R_SPEED]``.
        cturn: float64 (R,). Cosine of the robot's turn rate (per step). From ``np.cos(rf[ro:ro + R, R_TURN])``.
        sturn: float64 (R,). Sine of the robot's turn rate (per step). From ``np.sin(rf[ro:ro + R, R_TURN])``.
        rrad: float64 (R,). Robot body radius (units). From ``rf[ro:ro + R, R_RAD]``.
        rcapy: float64 (R,). Robot pushing capacity (weight units). From ``rf[ro:ro + R, R_CAP]``.
        rcost: float64 (R,). Robot operating cost per step (cost units). From ``rf[ro:ro + R, R_COST]``.
        rng: float64 (R,). Robot sensing range (units). From ``rf[ro:ro + R, R_RANGE]``.
        caps: int64 (R,). Robot abilities, a bit mask of the suite's capabilities. From ``rcap[ro:ro + R]``.
        prad: float64 (P,). Part radius (units). From ``pf[po:po + P, P_RAD]``.
        pw: float64 (P,). Part weight (weight units). From ``pf[po:po + P, P_W]``.
        peff: float64 (P,). Part effort factor. From ``pf[po:po + P, P_EFF]``.
        pload: float64 (P,). Capacity a part needs: weight times effort (weight units). From ``pf[po:po + P, P_W] * pf[po:po + P, P_EFF]``.
        pbit: int64 (P,). The ability a part needs, a bit index of the suite's capabilities. From ``pcap[po:po + P]``.
        patience: int64. How long a robot waits for help before it gives up (steps; 0: for ever). From ``si[s, I_PATIENCE]``.
        dr: float64 (D,). Moving obstacle radius (units). From ``df[do:do + D, D_RAD]``.
        dwalk: float64 (D,). Moving obstacle's random-walk switch. From ``df[do:do + D, D_WALK]``.
        dsd: float64 (D,). Moving obstacle heading noise, standard deviation (radians/step). From ``df[do:do + D, D_SD]``.
        dspeed: float64 (D,). Moving obstacle speed (units/step). From ``df[do:do + D, D_SPEED]``.
        ocell: float64. Static obstacles' grid cell (units). Set by ``new_mission``.
        onx: int64. Static obstacles' grid columns. Set by ``new_mission``.
        ony: int64. Static obstacles' grid rows. Set by ``new_mission``.
        ostart: int64 (OCELLS + 1,). Static obstacles binned by bounding box: each cell's start in oitems. Given to the allocator.
        oitems: int64 (OITEMS,). Static obstacles binned by bounding box: the obstacles of each cell. Given to the allocator.
        pcell: float64. Parts' grid cell (units). Set by ``new_mission``.
        pnx: int64. Parts' grid columns. Set by ``new_mission``.
        pny: int64. Parts' grid rows. Set by ``new_mission``.
        prmax: float64. Largest part radius (units). Set by ``new_mission``.
        collide: bool. Whether robots and pushed parts are bodies to one another (world.robot_collisions). From ``si[s, I_COLLIDE] != 0``.
        rcell: float64. Robots' grid cell (units). Set by ``new_mission``.
        rnx: int64. Robots' grid columns. Set by ``new_mission``.
        rny: int64. Robots' grid rows. Set by ``new_mission``.
        rreach: float64. How far a robot can be from where it was binned, plus the largest robot radius (units). Set by ``new_mission``.
        preach: float64. How far a part can be from where it was binned as a body, plus the largest part radius (units). Set by ``new_mission``.
        own: bool. Whether each robot acts on its own knowledge (communication.knowledge own; never under a full-information policy, the oracle). Set by ``new_mission``.
    """

    FIELDS = ('W', 'H', 'gx', 'gy', 'gr', 'loss', 'crange', 'thr', 'cinbound', 'ncell', 'ecell', 'inflate', 'fprob', 'fkind', 'limit', 'penalty', 'recall', 'aid_every', 'relay', 'conflicts', 'allocator', 'quiet', 'R', 'P', 'D', 'NO', 'enx', 'eny', 'gny', 'gnx', 'MCAP', 'root', 'w', 'norm', 'obs', 'bb', 'ptr', 'aidx', 'spd', 'cturn', 'sturn', 'rrad', 'rcapy', 'rcost', 'rng', 'caps', 'prad', 'pw', 'peff', 'pload', 'pbit', 'patience', 'dr', 'dwalk', 'dsd', 'dspeed', 'ocell', 'onx', 'ony', 'ostart', 'oitems', 'pcell', 'pnx', 'pny', 'prmax', 'collide', 'rcell', 'rnx', 'rny', 'rreach', 'preach', 'own')


@structref.register
class ScenType(_Record):
    """The numba type of :class:`Scen`."""


structref.define_proxy(Scen, ScenType, list(Scen.FIELDS))


class Robots(structref.StructRefProxy):
    """The robots (R,): pose, state and target, search waypoint, progress toward a target, faults,
    coverage maps (in tiles: :mod:`rescuebots.engine.phases.coverage`), sensing caches, what each
    heard of the parts, time per state, their random streams, the robots binned on their grid
    (:mod:`rescuebots.engine.phases.spatial`), and, with ``knowledge: own`` (MODEL.md 14), each robot's
    own view of the task graph (KR = R; KR = 0 otherwise).

    Attributes:
        x: float64 (R,). Position, x (units). From ``rf[ro:ro + R, R_X]``.
        y: float64 (R,). Position, y (units). From ``rf[ro:ro + R, R_Y]``.
        hx: float64 (R,). Unit heading, x. From ``np.cos(rf[ro:ro + R, R_H])``.
        hy: float64 (R,). Unit heading, y. From ``np.sin(rf[ro:ro + R, R_H])``.
        state: int64 (R,). State (SEARCH, APPROACH, HELP, WAIT, PUSH, FAILED: STATE_NAMES). Starts at ``0``.
        target: int64 (R,). The part it works on (-1: none). Starts at ``-1``.
        wx: float64 (R,). Search waypoint, x (units; starts where the robot stands). From ``rf[ro:ro + R, R_X]``.
        wy: float64 (R,). Search waypoint, y (units). From ``rf[ro:ro + R, R_Y]``.
        wp_until: int64 (R,). Step until which the waypoint is kept (steps). Starts at ``0``.
        best_d: float64 (R,). Closest it has come to its target so far (units). Starts at ``inf``.
        best_t: int64 (R,). Step at which it came closest (steps). Starts at ``0``.
        fail_at: int64 (R,). Step at which it fails (-1: never). Starts at ``-1``.
        recover_at: int64 (R,). Step at which it recovers (-1: never). Starts at ``-1``.
        vtile: int32 (R, NT). Each robot's coverage tiles: index in the pool (-1: none yet). Starts at ``-1``.
        vpool: int32 (NV,). The coverage tiles' visit counts. Starts at ``0``.
        vused: int64 (1,). Coverage tiles in use. Starts at ``0``.
        ecur: int64 (R,). Coverage cell it stands on (-1: none yet). Starts at ``-1``.
        so_f: float64 (R, 3). Obstacle-sensing cache: x, y where it last looked and the margin that look covers (units). Starts at ``0``.
        sp_f: float64 (R, 3). Part-sensing cache: x, y where it last looked and the margin that look covers (units). Starts at ``0``.
        sp_ver: int64 (R,). Lying-parts version at its last look. Starts at ``-1``.
        heard_free: bool (R, P). Parts it keeps in mind as free to take. Starts at ``False``.
        heard_any: bool (R,). Whether it keeps any part in mind. Starts at ``False``.
        heard_bits: uint64 (R, (P + 63) // 64). Parts it may keep in mind, 64 to a word: a bit set whenever heard_free is (a look at the words finds them without a look at every part). Starts at ``0``.
        taken_until: int64 (R, P). Step until which it believes each part taken by another (steps). Starts at ``0``.
        announced_at: int64 (R, P). Step at which it last announced each part (steps). Starts at ``NEVER``.
        st_time: int32 (R, NSTATE). Steps spent in each state (steps). Starts at ``0``.
        search: uint64 (R,). Each robot's search stream (rescuebots.engine.rng). Set by ``new_mission``.
        wait_until: int64 (R,). Step at which its current wait runs out of patience (steps). Starts at ``0``.
        ostream: uint64 (1,). The stream from which each step's acting order is drawn (MODEL.md 14). Set by ``new_mission``.
        aim_x: float64 (R,). Where it heads for its target, x (units). Starts at ``0``.
        aim_y: float64 (R,). Where it heads for its target, y (units). Starts at ``0``.
        rgstart: int64 (RG + 1,). Robots binned on their grid: each cell's start in rgitems. Starts at ``0``.
        rgitems: int64 (max(R, 1),). Robots binned on their grid: the robots of each cell. Starts at ``0``.
        rgfill: int64 (RG + 1,). Robots binned on their grid: fill counters. Starts at ``0``.
        vprio: float64 (KR, P). Each robot's own view of the parts' priorities (knowledge own). From ``sf[s, F_P0]``.
        vrem: bool (KR, P). Parts each robot believes still to deliver (knowledge own). Starts at ``True``.
        ndlv: int64 (KR,). Deliveries each robot knows of (knowledge own). Starts at ``0``.
        mem_x: float64 (R, P). Where it believes each part it keeps in mind lies, x (units; read only where heard_free).
        mem_y: float64 (R, P). Where it believes each part it keeps in mind lies, y (units; read only where heard_free).
    """

    FIELDS = ('x', 'y', 'hx', 'hy', 'state', 'target', 'wx', 'wy', 'wp_until', 'best_d', 'best_t', 'fail_at', 'recover_at', 'vtile', 'vpool', 'vused', 'ecur', 'so_f', 'sp_f', 'sp_ver', 'heard_free', 'heard_any', 'heard_bits', 'taken_until', 'announced_at', 'st_time', 'search', 'wait_until', 'ostream', 'aim_x', 'aim_y', 'rgstart', 'rgitems', 'rgfill', 'vprio', 'vrem', 'ndlv', 'mem_x', 'mem_y')


@structref.register
class RobotsType(_Record):
    """The numba type of :class:`Robots`."""


structref.define_proxy(Robots, RobotsType, list(Robots.FIELDS))


class Bids(structref.StructRefProxy):
    """The bid each robot holds or works on (R,): the immune protocol's and the auction's bids, and the
    part greedy's robots chose; shared by the policies that bid, and cleared by any that takes a robot off its
    part (a fault, an order).

    Attributes:
        part: int64 (R,). The part of its bid (-1: none). Starts at ``-1``.
        cost: float64 (R,). Its bid's cost (equation 1 or 3). Starts at ``0``.
        round: int64 (R,). The call's round it bids in. Starts at ``0``.
        x: float64 (R,). Where the call said the part was, x (units). Starts at ``0``.
        y: float64 (R,). Where the call said the part was, y (units). Starts at ``0``.
    """

    FIELDS = ('part', 'cost', 'round', 'x', 'y')


@structref.register
class BidsType(_Record):
    """The numba type of :class:`Bids`."""


structref.define_proxy(Bids, BidsType, list(Bids.FIELDS))


class Immune(structref.StructRefProxy):
    """The immune protocol's own state (R,), beside its bid (:mod:`rescuebots.engine.allocators.immune`;
    empty under the other policies).

    Attributes:
        need: float64 (RI,). The capacity the call it bids on needs (weight units). Starts at ``0``.
        better: float64 (RI,). Capacity of better bids heard (weight units). Starts at ``0``.
        origin: int64 (RI,). The decision the bid comes from. Starts at ``0``.
    """

    FIELDS = ('need', 'better', 'origin')


@structref.register
class ImmuneType(_Record):
    """The numba type of :class:`Immune`."""


structref.define_proxy(Immune, ImmuneType, list(Immune.FIELDS))


class Auction(structref.StructRefProxy):
    """The auction's own state (:mod:`rescuebots.engine.allocators.auction`; empty under the other
    policies): each bidder's seller (R,), and each auctioneer's book (R, NBOOK: at most ``BOOK`` bids).

    Attributes:
        seller: int64 (RA,). Who called the part it bids for (-1: none). Starts at ``-1``.
        sent: bool (RA,). Whether its bid has gone. Starts at ``False``.
        book_part: int64 (RA,). The part each auctioneer auctions (-1: none). Starts at ``-1``.
        book_round: int64 (RA,). Its round. Starts at ``0``.
        book_n: int64 (RA,). Bids in its book. Starts at ``0``.
        book_who: int64 (RA, NBOOK). The bidders in its book. Starts at ``0``.
        book_cost: float64 (RA, NBOOK). Their costs. Starts at ``0``.
        book_cap: float64 (RA, NBOOK). Their capacities (weight units). Starts at ``0``.
        due_part: int64 (RA,). The part of the last award of an auctioneer waiting at it (-1: none). Starts at ``-1``.
        due_from: int64 (RA,). The step of that award. Starts at ``0``.
        due_at: int64 (RA,). The step by which that award's winners should have arrived (steps). Starts at ``0``.
        due_cap: float64 (RA,). The capacity at the part the award should bring (weight units). Starts at ``0``.
    """

    FIELDS = ('seller', 'sent', 'book_part', 'book_round', 'book_n', 'book_who', 'book_cost', 'book_cap', 'due_part', 'due_from', 'due_at', 'due_cap')


@structref.register
class AuctionType(_Record):
    """The numba type of :class:`Auction`."""


structref.define_proxy(Auction, AuctionType, list(Auction.FIELDS))


class Oracle(structref.StructRefProxy):
    """The oracle's own state (:mod:`rescuebots.engine.allocators.oracle`; empty under the other
    policies).

    Attributes:
        sig: int64 (NSIG,). The signature of the situation it last solved. Starts at ``-1``.
    """

    FIELDS = ('sig',)


@structref.register
class OracleType(_Record):
    """The numba type of :class:`Oracle`."""


structref.define_proxy(Oracle, OracleType, list(Oracle.FIELDS))


class Cbba(structref.StructRefProxy):
    """CBBA's tables (:mod:`rescuebots.engine.allocators.cbba`; empty under the other policies): per robot
    and task (Rk, T; T = P x slots), and each robot's bundle and path (Rk, L). What each robot knows of
    the parts is :class:`Known`.

    Attributes:
        y: float64 (Rk, T). The winning bid each robot believes, per task. Starts at ``0``.
        z: int64 (Rk, T). The winner each robot believes, per task (-1: none). Starts at ``-1``.
        tau: int64 (Rk, T). Step of the news (steps). Starts at ``0``.
        wcap: float64 (Rk, T). The winner's capacity (weight units). Starts at ``0``.
        changed: bool (Rk, T). Whether to broadcast the entry. Starts at ``False``.
        bundle: int64 (Rk, L). Each robot's bundle of tasks. Starts at ``0``.
        nbundle: int64 (Rk,). Its bundle's length. Starts at ``0``.
        path: int64 (Rk, L). Its path (the bundle in order of execution). Starts at ``0``.
        npath: int64 (Rk,). Its path's length. Starts at ``0``.
    """

    FIELDS = ('y', 'z', 'tau', 'wcap', 'changed', 'bundle', 'nbundle', 'path', 'npath')


@structref.register
class CbbaType(_Record):
    """The numba type of :class:`Cbba`."""


structref.define_proxy(Cbba, CbbaType, list(Cbba.FIELDS))


class Known(structref.StructRefProxy):
    """What each robot knows of the parts (RK, PK), for the policies that keep it: CBBA's robots, and
    those of a mission driven from outside (:mod:`rescuebots.env`); empty under the other policies. A
    robot learns of a part it senses lying or hears called (:func:`rescuebots.engine.allocators.cbba.learn`).

    Attributes:
        known: bool (RK, PK). Parts each robot knows of. Starts at ``False``.
        x: float64 (RK, PK). Where it knows each part to be, x (units). Starts at ``0``.
        y: float64 (RK, PK). Where it knows each part to be, y (units). Starts at ``0``.
        dirty: bool (RK,). Whether what it knows changed since its bundle was built (CBBA builds it anew). Starts at ``False``.
    """

    FIELDS = ('known', 'x', 'y', 'dirty')


@structref.register
class KnownType(_Record):
    """The numba type of :class:`Known`."""


structref.define_proxy(Known, KnownType, list(Known.FIELDS))


class Orders(structref.StructRefProxy):
    """The orders given from outside (:mod:`rescuebots.env`) to the robots of a driven mission, carried
    out at the next step (:func:`rescuebots.engine.phases.allocation.obey`); empty under the other policies.

    Attributes:
        order: int64 (RO,). The order for the next step (NO_ORDER, ORDER_SEARCH or a part). Starts at ``NO_ORDER``.
    """

    FIELDS = ('order',)


@structref.register
class OrdersType(_Record):
    """The numba type of :class:`Orders`."""


structref.define_proxy(Orders, OrdersType, list(Orders.FIELDS))


class Parts(structref.StructRefProxy):
    """The parts (P,), and scratch rebuilt each step: the parts binned on their grid, the parts binned
    as bodies on the robots' grid, and each part's pushers in id order.

    Attributes:
        px: float64 (P,). Position, x (units). From ``pf[po:po + P, P_X]``.
        py: float64 (P,). Position, y (units). From ``pf[po:po + P, P_Y]``.
        phx: float64 (P,). Unit heading of a pushed part, x. Starts at ``1.0``.
        phy: float64 (P,). Unit heading of a pushed part, y. Starts at ``0.0``.
        status: int64 (P,). LYING, MOVING or DELIVERED. Starts at ``0``.
        att_cap: float64 (P,). Capacity of the robots attached (weight units). Starts at ``0``.
        att_n: int64 (P,). Robots attached. Starts at ``0``.
        aid_open: bool (P,). Whether an aid call is open. Starts at ``False``.
        last_call: int64 (P,). Step of its last call (steps). Starts at ``NEVER``.
        last_aid: int64 (P,). Step of its last aid call (steps). Starts at ``NEVER``.
        prio: float64 (P,). Priority (the task graph's, MODEL.md 10). From ``sf[s, F_P0]``.
        remaining: bool (P,). Whether still in the task graph (not delivered). Starts at ``True``.
        deliv: int32 (P,). Delivery step (-1: not delivered). Starts at ``-1``.
        seen: bool (P,). Whether any robot has sensed it. Starts at ``False``.
        gstart: int64 (PG + 1,). Parts binned on their grid: each cell's start in gitems. Starts at ``0``.
        gitems: int64 (P,). Parts binned on their grid: the parts of each cell. Starts at ``0``.
        gfill: int64 (PG + 1,). Parts binned on their grid: fill counters. Starts at ``0``.
        bstart: int64 (RG + 1,). Parts not delivered, binned as bodies on the robots' grid: each cell's start in bitems. Starts at ``0``.
        bitems: int64 (P,). Parts not delivered, binned as bodies on the robots' grid: the parts of each cell. Starts at ``0``.
        bfill: int64 (RG + 1,). Parts binned as bodies: fill counters. Starts at ``0``.
        cand: int64 (P,). The candidates of one look. Starts at ``0``.
        pstart: int64 (P + 1,). Each part's pushers: its start in pitems. Starts at ``0``.
        pitems: int64 (max(R, 1),). Each part's pushers, in id order. Starts at ``0``.
        pfill: int64 (P + 1,). Each part's pushers: fill counters. Starts at ``0``.
    """

    FIELDS = ('px', 'py', 'phx', 'phy', 'status', 'att_cap', 'att_n', 'aid_open', 'last_call', 'last_aid', 'prio', 'remaining', 'deliv', 'seen', 'gstart', 'gitems', 'gfill', 'bstart', 'bitems', 'bfill', 'cand', 'pstart', 'pitems', 'pfill')


@structref.register
class PartsType(_Record):
    """The numba type of :class:`Parts`."""


structref.define_proxy(Parts, PartsType, list(Parts.FIELDS))


class Dynamic(structref.StructRefProxy):
    """The moving obstacles (D,).

    Attributes:
        dx: float64 (D,). Position, x (units). From ``df[do:do + D, D_X]``.
        dy: float64 (D,). Position, y (units). From ``df[do:do + D, D_Y]``.
        dh: float64 (D,). Heading (radians). From ``df[do:do + D, D_H]``.
        dc: float64 (D, 2). Heading's cosine and sine (math's, as the phase computes them). Set by ``new_mission``.
        env: uint64 (1,). Their random stream. Set by ``new_mission``.
        spare: float64 (2,). The stream's spare normal draw (rescuebots.engine.rng.normal). Starts at ``0``.
        stuck: bool (D,). Whether each was turned round last step. Starts at ``False``.
    """

    FIELDS = ('dx', 'dy', 'dh', 'dc', 'env', 'spare', 'stuck')


@structref.register
class DynamicType(_Record):
    """The numba type of :class:`Dynamic`."""


structref.define_proxy(Dynamic, DynamicType, list(Dynamic.FIELDS))


class Nav(structref.StructRefProxy):
    """Navigation: the debris maps on the grid, one (the team's, K = 1) or each robot's own (K = R,
    ``knowledge: own``); distance fields, built lazily (:func:`rescuebots.model.grid.field_ready`): on
    the team's map one per part and one for the goal (NFR = P + 1 rows), on own maps one per robot
    toward wherever it heads (NFR = R); the BFS queue and the steering caches.

    Attributes:
        blocked: bool (K, GNY, GNX). The maps' blocked cells. Starts at ``False``.
        known: bool (K, NO). The obstacles each map knows. Starts at ``False``.
        fields: int32 (NFR, GNY * GNX). Distance fields (cells; a view of the caller's scratch). Given to the allocator.
        field_trust: int64 (NFR,). Map version each field was built on (-1: none). Starts at ``-1``.
        field_tc: int64 (NFR,). Each field's target cell (-1: none). Starts at ``-1``.
        field_level: int64 (NFR,). Last complete level of each field (cells). Starts at ``0``.
        field_done: bool (NFR,). Whether each field is whole. Starts at ``False``.
        field_pending: bool (NFR,). Whether cells it has not reached yet were blocked. Starts at ``False``.
        queue: int64 (GNY * GNX,). The BFS queue (cells).
        nav_i: int64 (R + P, 4). Steering cache per robot and part: field, map version, straight-line flag, until. Starts at ``-1``.
        nav_f: float64 (R + P, 4). Steering cache per robot and part: direction and target (units). Starts at ``0``.
        mapver: int64 (K,). Each map's version: what it has learnt. Starts at ``0``.
    """

    FIELDS = ('blocked', 'known', 'fields', 'field_trust', 'field_tc', 'field_level', 'field_done', 'field_pending', 'queue', 'nav_i', 'nav_f', 'mapver')


@structref.register
class NavType(_Record):
    """The numba type of :class:`Nav`."""


structref.define_proxy(Nav, NavType, list(Nav.FIELDS))


class Comms(structref.StructRefProxy):
    """Two message buffers (delivered this step, filled this step) and the addressing grid
    (:func:`rescuebots.engine.phases.messages.neighbourhoods`).

    Attributes:
        msg: float64 (2, MROOM, NMF). Message records (columns M_*); MROOM rows, grown up to MCAP as a step needs (phases.common.room). Starts at ``0``.
        rec: uint64 (2, MROOM, NW). Each message's recipients, as bits (as many rows as msg). Starts at ``0``.
        nmsg: int64 (2,). Messages in each buffer. Starts at ``0``.
        grid: int64 (2,). The addressing grid's shape (nx, ny). Starts at ``0``.
        cellw: float64 (1,). Its cells' width (units; at least the range). Starts at ``0``.
        cell_start: int64 (NCELL + 1,). Robots binned by cell: each cell's start. Starts at ``0``.
        cell_items: int64 (R,). Robots binned by cell: the robots. Starts at ``0``.
        fill: int64 (NCELL + 1,). Robots binned by cell: fill counters. Starts at ``0``.
        comp: int64 (R,). With relay: each robot's connected component. Starts at ``0``.
        queue: int64 (R,). With relay: the BFS queue. Starts at ``0``.
        silent: bool (R,). Transmitters down (a mute fault: they send and relay nothing, and still hear). Starts at ``False``.
    """

    FIELDS = ('msg', 'rec', 'nmsg', 'grid', 'cellw', 'cell_start', 'cell_items', 'fill', 'comp', 'queue', 'silent')


@structref.register
class CommsType(_Record):
    """The numba type of :class:`Comms`."""


structref.define_proxy(Comms, CommsType, list(Comms.FIELDS))


class Log(structref.StructRefProxy):
    """What a traced mission records (:func:`rescuebots.engine.phases.record.record`,
    :class:`rescuebots.engine.api.Trace`); one-element arrays when the mission is not traced.

    Attributes:
        on: bool. Whether it traces. Set by ``new_mission``.
        ev: float64 (NEV, 6). Events: step, kind, robot, part, value, value2 (grown as needed). Starts at ``0``.
        n: int64. Events recorded. Starts at ``0``.
        rob: float64 (ROWS, R, 5). Each step's robots: x, y, heading, state, target. Starts at ``0``.
        part: float64 (ROWS, P, 4). Each step's parts: x, y, status, priority. Starts at ``0``.
        dyn: float64 (ROWS, D, 2). Each step's moving obstacles: x, y. Starts at ``0``.
        known_at: int64 (KM, NOK). Step each debris map learnt each obstacle (-1: not yet). Starts at ``-1``.
        kev: float64 (NEV, NKB). Changes of belief: step, robot, part, code, x, y, priority (grown as needed). Starts at ``0``.
        kn: int64. Changes of belief recorded. Starts at ``0``.
        klast: float64 (RL, PL, 4). Each robot's last recorded belief of each part. Starts at ``0``.
    """

    FIELDS = ('on', 'ev', 'n', 'rob', 'part', 'dyn', 'known_at', 'kev', 'kn', 'klast')


@structref.register
class LogType(_Record):
    """The numba type of :class:`Log`."""


structref.define_proxy(Log, LogType, list(Log.FIELDS))


class Mission(structref.StructRefProxy):
    """One mission between two steps: the records above, the scalars that change (``SC_*`` in
    :mod:`rescuebots.engine.phases.common`), the counters and the fault stream.

    Attributes:
        c: :class:`Scen`. The constants.
        rb: :class:`Robots`. The robots.
        bd: :class:`Bids`. The robots' bids.
        immune: :class:`Immune`. The immune protocol's own state.
        auction: :class:`Auction`. The auction's own state.
        oracle: :class:`Oracle`. The oracle's own state.
        cbba: :class:`Cbba`. CBBA's tables.
        known: :class:`Known`. What each robot knows of the parts.
        orders: :class:`Orders`. The orders given from outside.
        pt: :class:`Parts`. The parts.
        dyn: :class:`Dynamic`. The moving obstacles.
        nav: :class:`Nav`. Navigation.
        cm: :class:`Comms`. The message buffers.
        log: :class:`Log`. The trace.
        sc: int64 (NSC,). The scalars that change: step, delivered, versions, current buffer (SC_*). Given to the allocator.
        count: int64 (NCOUNT,). The counters (COUNTER_NAMES). Given to the allocator.
        fstream: uint64 (1,). The fault stream. Given to the allocator.
    """

    FIELDS = ('c', 'rb', 'bd', 'immune', 'auction', 'oracle', 'cbba', 'known', 'orders', 'pt', 'dyn', 'nav', 'cm', 'log', 'sc', 'count', 'fstream')


@structref.register
class MissionType(_Record):
    """The numba type of :class:`Mission`."""


structref.define_proxy(Mission, MissionType, list(Mission.FIELDS))


class Suite(structref.StructRefProxy):
    """A packed suite as one record (a :class:`rescuebots.engine.pack.PackedSuite`, as
    :func:`rescuebots.engine.kernel.suite_record` makes it): ``S`` scenarios; robots, parts, obstacles and moving obstacles summed over them.

    Attributes:
        sf: float64 (S, NF). Each scenario's float constants (columns F_*). Given to the allocator.
        si: int64 (S, NI). Each scenario's int constants and offsets (columns I_*). Given to the allocator.
        skey: uint64 (S,). Each scenario's random key (rescuebots.engine.rng.scenario_key). Given to the allocator.
        rf: float64 (RS, NRF). Robots' numbers (columns R_*). Given to the allocator.
        rcap: int64 (RS,). Robots' abilities, bit masks. Given to the allocator.
        pf: float64 (PS, NPF). Parts' numbers (columns P_*). Given to the allocator.
        pcap: int64 (PS,). The ability each part needs, a bit index. Given to the allocator.
        obs: float64 (OS, 5). Static obstacles, packed. Given to the allocator.
        df: float64 (DS, NDF). Moving obstacles' numbers (columns D_*). Given to the allocator.
        aptr: int64 (PS + S,). Task graphs: adjacency pointers (absolute into aidx). Given to the allocator.
        aidx: int64 (2 * EDGES,). Task graphs: neighbour parts (local to the scenario). Given to the allocator.
    """

    FIELDS = ('sf', 'si', 'skey', 'rf', 'rcap', 'pf', 'pcap', 'obs', 'df', 'aptr', 'aidx')


@structref.register
class SuiteType(_Record):
    """The numba type of :class:`Suite`."""


structref.define_proxy(Suite, SuiteType, list(Suite.FIELDS))


class Batch(structref.StructRefProxy):
    """A batch of missions (M,) for :func:`rescuebots.engine.kernel.run_batch`: each mission's scenario,
    weight set, trial, conflict switch and policy, and the weight sets.

    Attributes:
        scen: int64 (M,). Each mission's scenario (a row of the suite). Given to the allocator.
        weight: int64 (M,). Each mission's weight set (a row of weights). Given to the allocator.
        trial: int64 (M,). Each mission's trial. Given to the allocator.
        conf: int64 (M,). Each mission's conflict switch, a bit mask. Given to the allocator.
        alloc: int64 (M,). Each mission's allocation policy. Given to the allocator.
        weights: float64 (NW, 7). The weight sets. Given to the allocator.
    """

    FIELDS = ('scen', 'weight', 'trial', 'conf', 'alloc', 'weights')


@structref.register
class BatchType(_Record):
    """The numba type of :class:`Batch`."""


structref.define_proxy(Batch, BatchType, list(Batch.FIELDS))


class Outputs(structref.StructRefProxy):
    """What a batch of missions (M,) writes: steps, scores and completion per mission, each part's
    delivery step and each robot's steps per state (mission ``i``'s at ``off_p[i]`` and ``off_r[i]``),
    and the counters.

    Attributes:
        steps: int64 (M,). Steps simulated. Given to the allocator.
        score: int64 (M,). Steps if completed, else the penalty. Given to the allocator.
        done: bool (M,). Whether every part was delivered. Given to the allocator.
        deliv: int32 (PM,). Each part's delivery step (-1: not delivered). Given to the allocator.
        off_p: int64 (M,). Where each mission's parts start in deliv. Given to the allocator.
        state: int32 (RM, NSTATE). Each robot's steps in each state. Given to the allocator.
        off_r: int64 (M,). Where each mission's robots start in state. Given to the allocator.
        count: int64 (M, NCOUNT). The counters (COUNTER_NAMES). Given to the allocator.
    """

    FIELDS = ('steps', 'score', 'done', 'deliv', 'off_p', 'state', 'off_r', 'count')


@structref.register
class OutputsType(_Record):
    """The numba type of :class:`Outputs`."""


structref.define_proxy(Outputs, OutputsType, list(Outputs.FIELDS))


class EnvConfig(structref.StructRefProxy):
    """A learning environment's settings for one batch step (:mod:`rescuebots.env`).

    Attributes:
        mode: int64. 0: allocation actions, 1: weights actions. Given to the allocator.
        per_robot: bool. Weights mode: each robot its own row of actions (else row 0, the team's). Given to the allocator.
        interval: int64. Weights mode: engine steps per environment step (steps). Given to the allocator.
        max_skip: int64. At most this many engine steps per environment step (0: no limit). Given to the allocator.
        bonus: float64. The shaped reward's bonus per part delivered (steps). Given to the allocator.
    """

    FIELDS = ('mode', 'per_robot', 'interval', 'max_skip', 'bonus')


@structref.register
class EnvConfigType(_Record):
    """The numba type of :class:`EnvConfig`."""


structref.define_proxy(EnvConfig, EnvConfigType, list(EnvConfig.FIELDS))


class EnvScratch(structref.StructRefProxy):
    """A learning environment's memory between batch steps, per environment and robot (E, Rmax).

    Attributes:
        fresh: bool (E,). Whether each environment has just started its mission (observed, not stepped). Given to the allocator.
        decide: bool (E, Rmax). Robots at a decision point. Given to the allocator.
        nknown: int64 (E, Rmax). Parts each robot knew of after the last engine step. Given to the allocator.
        newk: bool (E, Rmax). Whether each robot learnt of a part since its last decision. Given to the allocator.
        freed: bool (E, Rmax). Whether each robot became free since its last decision. Given to the allocator.
        was: int64 (E, Rmax). Each robot's state after the last engine step. Given to the allocator.
        msgs: float32 (E, Rmax, L, NMSG). Each robot's memory of the messages it heard, newest first. Given to the allocator.
    """

    FIELDS = ('fresh', 'decide', 'nknown', 'newk', 'freed', 'was', 'msgs')


@structref.register
class EnvScratchType(_Record):
    """The numba type of :class:`EnvScratch`."""


structref.define_proxy(EnvScratch, EnvScratchType, list(EnvScratch.FIELDS))


class EnvObs(structref.StructRefProxy):
    """A learning environment's observations (rescuebots.env.kernel's feature tuples).

    Attributes:
        robot: float32 (E, Rmax, NROB). Each robot's own features. Given to the allocator.
        parts: float32 (E, Rmax, Pmax, NPART). Each robot's view of each part. Given to the allocator.
        part_mask: bool (E, Rmax, Pmax). Which parts each robot knows of. Given to the allocator.
        messages: float32 (E, Rmax, L, NMSG). Each robot's remembered messages. Given to the allocator.
        action_mask: bool (E, Rmax, NACT). Each robot's allowed actions. Given to the allocator.
        robot_mask: bool (E, Rmax). Which robots exist and are at a decision point. Given to the allocator.
        target: int64 (E, Rmax). Each robot's current part (-1: none). Given to the allocator.
    """

    FIELDS = ('robot', 'parts', 'part_mask', 'messages', 'action_mask', 'robot_mask', 'target')


@structref.register
class EnvObsType(_Record):
    """The numba type of :class:`EnvObs`."""


structref.define_proxy(EnvObs, EnvObsType, list(EnvObs.FIELDS))


class EnvOut(structref.StructRefProxy):
    """What one batch step of a learning environment returns, per environment (E,).

    Attributes:
        reward: float64 (E,). Minus the engine steps run (and the penalty's excess at the limit), plus the bonus. Given to the allocator.
        done: bool (E,). Whether the mission ended. Given to the allocator.
        completed: bool (E,). Whether every part was delivered. Given to the allocator.
        t: int64 (E,). The mission's step (steps). Given to the allocator.
        ran: int64 (E,). Engine steps run (steps). Given to the allocator.
        invalid: int64 (E,). Actions refused as unavailable. Given to the allocator.
    """

    FIELDS = ('reward', 'done', 'completed', 't', 'ran', 'invalid')


@structref.register
class EnvOutType(_Record):
    """The numba type of :class:`EnvOut`."""


structref.define_proxy(EnvOut, EnvOutType, list(EnvOut.FIELDS))


if numba_config.DISABLE_JIT:  # plain Python (the determinism checker's reference run): plain records

    def _plain(proxy: type) -> type:
        def __init__(self, *values) -> None:
            self.__dict__.update(zip(proxy.FIELDS, values))

        return type(proxy.__name__, (), {"FIELDS": proxy.FIELDS, "__init__": __init__, "__doc__": proxy.__doc__,
                                         "__module__": __name__})

    Scen, Robots, Bids, Immune, Auction, Oracle, Cbba, Known, Orders, Parts, Dynamic, Nav, Comms, Log, Mission, Suite, Batch, Outputs, EnvConfig, EnvScratch, EnvObs, EnvOut = (
        _plain(p) for p in (Scen, Robots, Bids, Immune, Auction, Oracle, Cbba, Known, Orders, Parts, Dynamic, Nav, Comms, Log, Mission, Suite, Batch, Outputs, EnvConfig, EnvScratch, EnvObs, EnvOut))


@njit(cache=True)
def alloc_scen(R, P, D, root, obs, bb, ptr, aidx, ostart, oitems):
    """A new :class:`Scen` at its declared initial values (sizes by name; see the table)."""
    return Scen(
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0,
        0,
        0,
        0,
        0,
        False,
        0,
        0,
        False,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
        root,
        np.zeros((R, 7), dtype=np.float64),
        np.zeros(7, dtype=np.float64),
        obs,
        bb,
        ptr,
        aidx,
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.int64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.int64),
        0,
        np.zeros(D, dtype=np.float64),
        np.zeros(D, dtype=np.float64),
        np.zeros(D, dtype=np.float64),
        np.zeros(D, dtype=np.float64),
        0.0,
        0,
        0,
        ostart,
        oitems,
        0.0,
        0,
        0,
        0.0,
        False,
        0.0,
        0,
        0,
        0.0,
        0.0,
        False,
    )


@njit(cache=True)
def load_scen(a, s, sf, si, rf, rcap, pf, pcap, df):
    """Load :class:`Scen` ``a`` with scenario ``s``'s packed columns."""
    ro = si[s, I_ROFF]
    po = si[s, I_POFF]
    do = si[s, I_DOFF]
    R = si[s, I_NR]
    P = si[s, I_NP]
    D = si[s, I_ND]
    a.W = sf[s, F_W]
    a.H = sf[s, F_H]
    a.gx = sf[s, F_GX]
    a.gy = sf[s, F_GY]
    a.gr = sf[s, F_GR]
    a.loss = sf[s, F_LOSS]
    a.crange = sf[s, F_RANGE]
    a.thr = sf[s, F_THR]
    a.cinbound = sf[s, F_INBOUND]
    a.ncell = sf[s, F_NAVCELL]
    a.ecell = sf[s, F_EXPCELL]
    a.inflate = sf[s, F_INFLATE]
    a.fkind = si[s, I_FKIND]
    a.limit = si[s, I_STEPS]
    a.penalty = si[s, I_PENALTY]
    a.recall = si[s, I_RECALL]
    a.aid_every = si[s, I_AID]
    a.relay = si[s, I_RELAY] != 0
    a.R = si[s, I_NR]
    a.P = si[s, I_NP]
    a.D = si[s, I_ND]
    a.NO = si[s, I_NO]
    a.norm[:] = sf[s, F_NORM:F_NORM + 7]
    a.spd[:] = rf[ro:ro + R, R_SPEED]
    a.cturn[:] = np.cos(rf[ro:ro + R, R_TURN])
    a.sturn[:] = np.sin(rf[ro:ro + R, R_TURN])
    a.rrad[:] = rf[ro:ro + R, R_RAD]
    a.rcapy[:] = rf[ro:ro + R, R_CAP]
    a.rcost[:] = rf[ro:ro + R, R_COST]
    a.rng[:] = rf[ro:ro + R, R_RANGE]
    a.caps[:] = rcap[ro:ro + R]
    a.prad[:] = pf[po:po + P, P_RAD]
    a.pw[:] = pf[po:po + P, P_W]
    a.peff[:] = pf[po:po + P, P_EFF]
    a.pload[:] = pf[po:po + P, P_W] * pf[po:po + P, P_EFF]
    a.pbit[:] = pcap[po:po + P]
    a.patience = si[s, I_PATIENCE]
    a.dr[:] = df[do:do + D, D_RAD]
    a.dwalk[:] = df[do:do + D, D_WALK]
    a.dsd[:] = df[do:do + D, D_SD]
    a.dspeed[:] = df[do:do + D, D_SPEED]
    a.collide = si[s, I_COLLIDE] != 0


@njit(cache=True)
def alloc_robots(R, NT, NV, P, RG, KR):
    """A new :class:`Robots` at its declared initial values (sizes by name; see the table)."""
    return Robots(
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.int64),
        np.full(R, -1, dtype=np.int64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.int64),
        np.full(R, np.inf, dtype=np.float64),
        np.zeros(R, dtype=np.int64),
        np.full(R, -1, dtype=np.int64),
        np.full(R, -1, dtype=np.int64),
        np.full((R, NT), -1, dtype=np.int32),
        np.zeros(NV, dtype=np.int32),
        np.zeros(1, dtype=np.int64),
        np.full(R, -1, dtype=np.int64),
        np.zeros((R, 3), dtype=np.float64),
        np.zeros((R, 3), dtype=np.float64),
        np.full(R, -1, dtype=np.int64),
        np.zeros((R, P), dtype=np.bool_),
        np.zeros(R, dtype=np.bool_),
        np.zeros((R, (P + 63) // 64), dtype=np.uint64),
        np.zeros((R, P), dtype=np.int64),
        np.full((R, P), -(1 << 40), dtype=np.int64),
        np.zeros((R, NSTATE), dtype=np.int32),
        np.zeros(R, dtype=np.uint64),
        np.zeros(R, dtype=np.int64),
        np.zeros(1, dtype=np.uint64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
        np.zeros(RG + 1, dtype=np.int64),
        np.zeros(max(R, 1), dtype=np.int64),
        np.zeros(RG + 1, dtype=np.int64),
        np.zeros((KR, P), dtype=np.float64),
        np.ones((KR, P), dtype=np.bool_),
        np.zeros(KR, dtype=np.int64),
        np.empty((R, P), dtype=np.float64),
        np.empty((R, P), dtype=np.float64),
    )


@njit(cache=True)
def load_robots(a, s, sf, si, rf, rcap, pf, pcap, df):
    """Load :class:`Robots` ``a`` with scenario ``s``'s packed columns."""
    ro = si[s, I_ROFF]
    R = si[s, I_NR]
    a.x[:] = rf[ro:ro + R, R_X]
    a.y[:] = rf[ro:ro + R, R_Y]
    a.hx[:] = np.cos(rf[ro:ro + R, R_H])
    a.hy[:] = np.sin(rf[ro:ro + R, R_H])
    a.wx[:] = rf[ro:ro + R, R_X]
    a.wy[:] = rf[ro:ro + R, R_Y]
    a.vprio[:] = sf[s, F_P0]


@njit(cache=True)
def alloc_bids(R):
    """A new :class:`Bids` at its declared initial values (sizes by name; see the table)."""
    return Bids(
        np.full(R, -1, dtype=np.int64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.int64),
        np.zeros(R, dtype=np.float64),
        np.zeros(R, dtype=np.float64),
    )


@njit(cache=True)
def alloc_immune(RI):
    """A new :class:`Immune` at its declared initial values (sizes by name; see the table)."""
    return Immune(
        np.zeros(RI, dtype=np.float64),
        np.zeros(RI, dtype=np.float64),
        np.zeros(RI, dtype=np.int64),
    )


@njit(cache=True)
def alloc_auction(RA, NBOOK):
    """A new :class:`Auction` at its declared initial values (sizes by name; see the table)."""
    return Auction(
        np.full(RA, -1, dtype=np.int64),
        np.zeros(RA, dtype=np.bool_),
        np.full(RA, -1, dtype=np.int64),
        np.zeros(RA, dtype=np.int64),
        np.zeros(RA, dtype=np.int64),
        np.zeros((RA, NBOOK), dtype=np.int64),
        np.zeros((RA, NBOOK), dtype=np.float64),
        np.zeros((RA, NBOOK), dtype=np.float64),
        np.full(RA, -1, dtype=np.int64),
        np.zeros(RA, dtype=np.int64),
        np.zeros(RA, dtype=np.int64),
        np.zeros(RA, dtype=np.float64),
    )


@njit(cache=True)
def alloc_oracle(NSIG):
    """A new :class:`Oracle` at its declared initial values (sizes by name; see the table)."""
    return Oracle(
        np.full(NSIG, -1, dtype=np.int64),
    )


@njit(cache=True)
def alloc_cbba(Rk, T, L):
    """A new :class:`Cbba` at its declared initial values (sizes by name; see the table)."""
    return Cbba(
        np.zeros((Rk, T), dtype=np.float64),
        np.full((Rk, T), -1, dtype=np.int64),
        np.zeros((Rk, T), dtype=np.int64),
        np.zeros((Rk, T), dtype=np.float64),
        np.zeros((Rk, T), dtype=np.bool_),
        np.zeros((Rk, L), dtype=np.int64),
        np.zeros(Rk, dtype=np.int64),
        np.zeros((Rk, L), dtype=np.int64),
        np.zeros(Rk, dtype=np.int64),
    )


@njit(cache=True)
def alloc_known(RK, PK):
    """A new :class:`Known` at its declared initial values (sizes by name; see the table)."""
    return Known(
        np.zeros((RK, PK), dtype=np.bool_),
        np.zeros((RK, PK), dtype=np.float64),
        np.zeros((RK, PK), dtype=np.float64),
        np.zeros(RK, dtype=np.bool_),
    )


@njit(cache=True)
def alloc_orders(RO):
    """A new :class:`Orders` at its declared initial values (sizes by name; see the table)."""
    return Orders(
        np.full(RO, NO_ORDER, dtype=np.int64),
    )


@njit(cache=True)
def alloc_parts(P, PG, RG, R):
    """A new :class:`Parts` at its declared initial values (sizes by name; see the table)."""
    return Parts(
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.float64),
        np.full(P, 1.0, dtype=np.float64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.float64),
        np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.bool_),
        np.full(P, -(1 << 40), dtype=np.int64),
        np.full(P, -(1 << 40), dtype=np.int64),
        np.zeros(P, dtype=np.float64),
        np.ones(P, dtype=np.bool_),
        np.full(P, -1, dtype=np.int32),
        np.zeros(P, dtype=np.bool_),
        np.zeros(PG + 1, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        np.zeros(PG + 1, dtype=np.int64),
        np.zeros(RG + 1, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        np.zeros(RG + 1, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        np.zeros(P + 1, dtype=np.int64),
        np.zeros(max(R, 1), dtype=np.int64),
        np.zeros(P + 1, dtype=np.int64),
    )


@njit(cache=True)
def load_parts(a, s, sf, si, rf, rcap, pf, pcap, df):
    """Load :class:`Parts` ``a`` with scenario ``s``'s packed columns."""
    po = si[s, I_POFF]
    P = si[s, I_NP]
    a.px[:] = pf[po:po + P, P_X]
    a.py[:] = pf[po:po + P, P_Y]
    a.prio[:] = sf[s, F_P0]


@njit(cache=True)
def alloc_dynamic(D):
    """A new :class:`Dynamic` at its declared initial values (sizes by name; see the table)."""
    return Dynamic(
        np.zeros(D, dtype=np.float64),
        np.zeros(D, dtype=np.float64),
        np.zeros(D, dtype=np.float64),
        np.zeros((D, 2), dtype=np.float64),
        np.zeros(1, dtype=np.uint64),
        np.zeros(2, dtype=np.float64),
        np.zeros(D, dtype=np.bool_),
    )


@njit(cache=True)
def load_dynamic(a, s, sf, si, rf, rcap, pf, pcap, df):
    """Load :class:`Dynamic` ``a`` with scenario ``s``'s packed columns."""
    do = si[s, I_DOFF]
    D = si[s, I_ND]
    a.dx[:] = df[do:do + D, D_X]
    a.dy[:] = df[do:do + D, D_Y]
    a.dh[:] = df[do:do + D, D_H]


@njit(cache=True)
def alloc_nav(K, GNY, GNX, NO, NFR, R, P, fields):
    """A new :class:`Nav` at its declared initial values (sizes by name; see the table)."""
    return Nav(
        np.zeros((K, GNY, GNX), dtype=np.bool_),
        np.zeros((K, NO), dtype=np.bool_),
        fields,
        np.full(NFR, -1, dtype=np.int64),
        np.full(NFR, -1, dtype=np.int64),
        np.zeros(NFR, dtype=np.int64),
        np.zeros(NFR, dtype=np.bool_),
        np.zeros(NFR, dtype=np.bool_),
        np.empty(GNY * GNX, dtype=np.int64),
        np.full((R + P, 4), -1, dtype=np.int64),
        np.zeros((R + P, 4), dtype=np.float64),
        np.zeros(K, dtype=np.int64),
    )


@njit(cache=True)
def alloc_comms(MROOM, NW, NCELL, R):
    """A new :class:`Comms` at its declared initial values (sizes by name; see the table)."""
    return Comms(
        np.zeros((2, MROOM, NMF), dtype=np.float64),
        np.zeros((2, MROOM, NW), dtype=np.uint64),
        np.zeros(2, dtype=np.int64),
        np.zeros(2, dtype=np.int64),
        np.zeros(1, dtype=np.float64),
        np.zeros(NCELL + 1, dtype=np.int64),
        np.zeros(R, dtype=np.int64),
        np.zeros(NCELL + 1, dtype=np.int64),
        np.zeros(R, dtype=np.int64),
        np.zeros(R, dtype=np.int64),
        np.zeros(R, dtype=np.bool_),
    )


@njit(cache=True)
def alloc_log(NEV, ROWS, R, P, D, KM, NOK, RL, PL):
    """A new :class:`Log` at its declared initial values (sizes by name; see the table)."""
    return Log(
        False,
        np.zeros((NEV, 6), dtype=np.float64),
        0,
        np.zeros((ROWS, R, 5), dtype=np.float64),
        np.zeros((ROWS, P, 4), dtype=np.float64),
        np.zeros((ROWS, D, 2), dtype=np.float64),
        np.full((KM, NOK), -1, dtype=np.int64),
        np.zeros((NEV, NKB), dtype=np.float64),
        0,
        np.zeros((RL, PL, 4), dtype=np.float64),
    )


@njit(cache=True)
def alloc_suite(sf, si, skey, rf, rcap, pf, pcap, obs, df, aptr, aidx):
    """A new :class:`Suite` at its declared initial values (sizes by name; see the table)."""
    return Suite(
        sf,
        si,
        skey,
        rf,
        rcap,
        pf,
        pcap,
        obs,
        df,
        aptr,
        aidx,
    )


@njit(cache=True)
def alloc_batch(scen, weight, trial, conf, alloc, weights):
    """A new :class:`Batch` at its declared initial values (sizes by name; see the table)."""
    return Batch(
        scen,
        weight,
        trial,
        conf,
        alloc,
        weights,
    )


@njit(cache=True)
def alloc_outputs(steps, score, done, deliv, off_p, state, off_r, count):
    """A new :class:`Outputs` at its declared initial values (sizes by name; see the table)."""
    return Outputs(
        steps,
        score,
        done,
        deliv,
        off_p,
        state,
        off_r,
        count,
    )


@njit(cache=True)
def alloc_env_config(mode, per_robot, interval, max_skip, bonus):
    """A new :class:`EnvConfig` at its declared initial values (sizes by name; see the table)."""
    return EnvConfig(
        mode,
        per_robot,
        interval,
        max_skip,
        bonus,
    )


@njit(cache=True)
def alloc_env_scratch(fresh, decide, nknown, newk, freed, was, msgs):
    """A new :class:`EnvScratch` at its declared initial values (sizes by name; see the table)."""
    return EnvScratch(
        fresh,
        decide,
        nknown,
        newk,
        freed,
        was,
        msgs,
    )


@njit(cache=True)
def alloc_env_obs(robot, parts, part_mask, messages, action_mask, robot_mask, target):
    """A new :class:`EnvObs` at its declared initial values (sizes by name; see the table)."""
    return EnvObs(
        robot,
        parts,
        part_mask,
        messages,
        action_mask,
        robot_mask,
        target,
    )


@njit(cache=True)
def alloc_env_out(reward, done, completed, t, ran, invalid):
    """A new :class:`EnvOut` at its declared initial values (sizes by name; see the table)."""
    return EnvOut(
        reward,
        done,
        completed,
        t,
        ran,
        invalid,
    )


@njit(cache=True)
def copy_scen(a: Scen) -> Scen:
    """An independent copy of :class:`Scen` ``a``: every array copied."""
    return Scen(
        a.W,
        a.H,
        a.gx,
        a.gy,
        a.gr,
        a.loss,
        a.crange,
        a.thr,
        a.cinbound,
        a.ncell,
        a.ecell,
        a.inflate,
        a.fprob,
        a.fkind,
        a.limit,
        a.penalty,
        a.recall,
        a.aid_every,
        a.relay,
        a.conflicts,
        a.allocator,
        a.quiet,
        a.R,
        a.P,
        a.D,
        a.NO,
        a.enx,
        a.eny,
        a.gny,
        a.gnx,
        a.MCAP,
        a.root.copy(),
        a.w.copy(),
        a.norm.copy(),
        a.obs.copy(),
        a.bb.copy(),
        a.ptr.copy(),
        a.aidx.copy(),
        a.spd.copy(),
        a.cturn.copy(),
        a.sturn.copy(),
        a.rrad.copy(),
        a.rcapy.copy(),
        a.rcost.copy(),
        a.rng.copy(),
        a.caps.copy(),
        a.prad.copy(),
        a.pw.copy(),
        a.peff.copy(),
        a.pload.copy(),
        a.pbit.copy(),
        a.patience,
        a.dr.copy(),
        a.dwalk.copy(),
        a.dsd.copy(),
        a.dspeed.copy(),
        a.ocell,
        a.onx,
        a.ony,
        a.ostart.copy(),
        a.oitems.copy(),
        a.pcell,
        a.pnx,
        a.pny,
        a.prmax,
        a.collide,
        a.rcell,
        a.rnx,
        a.rny,
        a.rreach,
        a.preach,
        a.own,
    )


@njit(cache=True)
def copy_robots(a: Robots) -> Robots:
    """An independent copy of :class:`Robots` ``a``: every array copied."""
    return Robots(
        a.x.copy(),
        a.y.copy(),
        a.hx.copy(),
        a.hy.copy(),
        a.state.copy(),
        a.target.copy(),
        a.wx.copy(),
        a.wy.copy(),
        a.wp_until.copy(),
        a.best_d.copy(),
        a.best_t.copy(),
        a.fail_at.copy(),
        a.recover_at.copy(),
        a.vtile.copy(),
        a.vpool.copy(),
        a.vused.copy(),
        a.ecur.copy(),
        a.so_f.copy(),
        a.sp_f.copy(),
        a.sp_ver.copy(),
        a.heard_free.copy(),
        a.heard_any.copy(),
        a.heard_bits.copy(),
        a.taken_until.copy(),
        a.announced_at.copy(),
        a.st_time.copy(),
        a.search.copy(),
        a.wait_until.copy(),
        a.ostream.copy(),
        a.aim_x.copy(),
        a.aim_y.copy(),
        a.rgstart.copy(),
        a.rgitems.copy(),
        a.rgfill.copy(),
        a.vprio.copy(),
        a.vrem.copy(),
        a.ndlv.copy(),
        a.mem_x.copy(),
        a.mem_y.copy(),
    )


@njit(cache=True)
def copy_bids(a: Bids) -> Bids:
    """An independent copy of :class:`Bids` ``a``: every array copied."""
    return Bids(
        a.part.copy(),
        a.cost.copy(),
        a.round.copy(),
        a.x.copy(),
        a.y.copy(),
    )


@njit(cache=True)
def copy_immune(a: Immune) -> Immune:
    """An independent copy of :class:`Immune` ``a``: every array copied."""
    return Immune(
        a.need.copy(),
        a.better.copy(),
        a.origin.copy(),
    )


@njit(cache=True)
def copy_auction(a: Auction) -> Auction:
    """An independent copy of :class:`Auction` ``a``: every array copied."""
    return Auction(
        a.seller.copy(),
        a.sent.copy(),
        a.book_part.copy(),
        a.book_round.copy(),
        a.book_n.copy(),
        a.book_who.copy(),
        a.book_cost.copy(),
        a.book_cap.copy(),
        a.due_part.copy(),
        a.due_from.copy(),
        a.due_at.copy(),
        a.due_cap.copy(),
    )


@njit(cache=True)
def copy_oracle(a: Oracle) -> Oracle:
    """An independent copy of :class:`Oracle` ``a``: every array copied."""
    return Oracle(
        a.sig.copy(),
    )


@njit(cache=True)
def copy_cbba(a: Cbba) -> Cbba:
    """An independent copy of :class:`Cbba` ``a``: every array copied."""
    return Cbba(
        a.y.copy(),
        a.z.copy(),
        a.tau.copy(),
        a.wcap.copy(),
        a.changed.copy(),
        a.bundle.copy(),
        a.nbundle.copy(),
        a.path.copy(),
        a.npath.copy(),
    )


@njit(cache=True)
def copy_known(a: Known) -> Known:
    """An independent copy of :class:`Known` ``a``: every array copied."""
    return Known(
        a.known.copy(),
        a.x.copy(),
        a.y.copy(),
        a.dirty.copy(),
    )


@njit(cache=True)
def copy_orders(a: Orders) -> Orders:
    """An independent copy of :class:`Orders` ``a``: every array copied."""
    return Orders(
        a.order.copy(),
    )


@njit(cache=True)
def copy_parts(a: Parts) -> Parts:
    """An independent copy of :class:`Parts` ``a``: every array copied."""
    return Parts(
        a.px.copy(),
        a.py.copy(),
        a.phx.copy(),
        a.phy.copy(),
        a.status.copy(),
        a.att_cap.copy(),
        a.att_n.copy(),
        a.aid_open.copy(),
        a.last_call.copy(),
        a.last_aid.copy(),
        a.prio.copy(),
        a.remaining.copy(),
        a.deliv.copy(),
        a.seen.copy(),
        a.gstart.copy(),
        a.gitems.copy(),
        a.gfill.copy(),
        a.bstart.copy(),
        a.bitems.copy(),
        a.bfill.copy(),
        a.cand.copy(),
        a.pstart.copy(),
        a.pitems.copy(),
        a.pfill.copy(),
    )


@njit(cache=True)
def copy_dynamic(a: Dynamic) -> Dynamic:
    """An independent copy of :class:`Dynamic` ``a``: every array copied."""
    return Dynamic(
        a.dx.copy(),
        a.dy.copy(),
        a.dh.copy(),
        a.dc.copy(),
        a.env.copy(),
        a.spare.copy(),
        a.stuck.copy(),
    )


@njit(cache=True)
def copy_nav(a: Nav) -> Nav:
    """An independent copy of :class:`Nav` ``a``: every array copied."""
    return Nav(
        a.blocked.copy(),
        a.known.copy(),
        a.fields.copy(),
        a.field_trust.copy(),
        a.field_tc.copy(),
        a.field_level.copy(),
        a.field_done.copy(),
        a.field_pending.copy(),
        a.queue.copy(),
        a.nav_i.copy(),
        a.nav_f.copy(),
        a.mapver.copy(),
    )


@njit(cache=True)
def copy_comms(a: Comms) -> Comms:
    """An independent copy of :class:`Comms` ``a``: every array copied."""
    return Comms(
        a.msg.copy(),
        a.rec.copy(),
        a.nmsg.copy(),
        a.grid.copy(),
        a.cellw.copy(),
        a.cell_start.copy(),
        a.cell_items.copy(),
        a.fill.copy(),
        a.comp.copy(),
        a.queue.copy(),
        a.silent.copy(),
    )


@njit(cache=True)
def copy_log(a: Log) -> Log:
    """An independent copy of :class:`Log` ``a``: every array copied."""
    return Log(
        a.on,
        a.ev.copy(),
        a.n,
        a.rob.copy(),
        a.part.copy(),
        a.dyn.copy(),
        a.known_at.copy(),
        a.kev.copy(),
        a.kn,
        a.klast.copy(),
    )


@njit(cache=True)
def copy_mission(m: Mission) -> Mission:
    """An independent copy of mission ``m``: every array copied, the random streams with them, so the
    copy, advanced alike, replays the same future."""
    return Mission(
        copy_scen(m.c),
        copy_robots(m.rb),
        copy_bids(m.bd),
        copy_immune(m.immune),
        copy_auction(m.auction),
        copy_oracle(m.oracle),
        copy_cbba(m.cbba),
        copy_known(m.known),
        copy_orders(m.orders),
        copy_parts(m.pt),
        copy_dynamic(m.dyn),
        copy_nav(m.nav),
        copy_comms(m.cm),
        copy_log(m.log),
        m.sc.copy(),
        m.count.copy(),
        m.fstream.copy(),
    )
