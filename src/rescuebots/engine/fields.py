"""The mission state, declared once: every field of every record, with its dtype, its shape in
named sizes, its initial value or the packed column it is loaded from, and its meaning and unit.

The records themselves (numba ``structref`` classes), their allocation, their loading from the
packed suite and the copy of a whole mission are generated from this table into
:mod:`rescuebots.engine.records` (a real file: numba's cache needs one). After a change here, run::

    python src/rescuebots/engine/fields.py

(it imports nothing of the package, so it runs even while ``records.py`` is stale) and commit both files; ``tests/engine/test_fields.py`` checks that the committed module is what the
table writes, and that every field of a new mission has its declared dtype and shape.
:func:`rescuebots.engine.state.new_mission` computes only what is derived (random streams, fault
times, grids, sizes) and sets it by name.

A field's ``init`` is one of:

- a fill value (``0``, ``-1``, ``1.0``, ``True``, ``inf``, ``NEVER``: long ago, or a named
  constant such as ``NO_ORDER``), at which the allocator creates it;
- ``EMPTY``: allocated, never read before written;
- ``GIVEN``: passed to the allocator (a value made elsewhere: a view of the caller's scratch, a
  binned grid);
- ``SET``: allocated at zero, then set by name in ``new_mission`` (derived values);
- a packed column (an expression in ``s``, the scenario's row, and its offsets ``ro``, ``po``,
  ``do`` and sizes ``R``, ``P``, ``D``: :mod:`rescuebots.engine.pack`), loaded by the group's
  generated ``load_*`` function.

Units: lengths in world units, time in steps, angles in radians, speeds in units per step.
"""

from __future__ import annotations

import keyword
import re
import sys
from dataclasses import dataclass
from pathlib import Path

#: Initial values that are not fills (see the module's docstring).
EMPTY, GIVEN, SET = "EMPTY", "GIVEN", "SET"

#: numpy dtype of each code.
DTYPES = {"f8": "float64", "f4": "float32", "i8": "int64", "i4": "int32", "u8": "uint64", "b1": "bool_"}

#: Named constants a shape or a fill may use, and the module each comes from.
CONSTANTS = {
    "NSTATE": "rescuebots.engine.phases.common",
    "NMF": "rescuebots.engine.phases.common",
    "NO_ORDER": "rescuebots.engine.phases.common",
    "NKB": "rescuebots.engine.phases.record",
}
#: Fill values spelt out in the generated code.
FILLS = {"inf": "np.inf", "NEVER": "-(1 << 40)"}
#: The packed suite's arrays a column expression may read (:class:`rescuebots.engine.pack.PackedSuite`).
PACKED = ("sf", "si", "rf", "rcap", "pf", "pcap", "df")


@dataclass(frozen=True)
class Field:
    """One field of a record.

    Attributes:
        name: The attribute's name.
        dtype: A key of :data:`DTYPES`, or ``"rec"`` for a nested record (then ``shape`` names its class).
        shape: Sizes by name, comma-separated (``"R, P"``); empty for a scalar.
        init: See the module's docstring.
        doc: One line: what it holds, with its unit.
    """

    name: str
    dtype: str
    shape: str
    init: object
    doc: str

    @property
    def dims(self) -> tuple[str, ...]:
        """The shape's sizes, one expression each (empty for a scalar)."""
        if not self.shape.strip() or self.dtype == "rec":
            return ()
        dims, depth, cur = [], 0, ""
        for ch in self.shape:  # split at the commas outside brackets: "max(R, 1), P" is two sizes
            depth += (ch == "(") - (ch == ")")
            if ch == "," and depth == 0:
                dims.append(cur.strip())
                cur = ""
            else:
                cur += ch
        return (*dims, cur.strip())

    @property
    def column(self) -> bool:
        """Whether it is loaded from a packed column."""
        return isinstance(self.init, str) and any(re.search(rf"\b{a}\[", self.init) for a in PACKED)


@dataclass(frozen=True)
class Group:
    """A record: its class name, what it is, and its fields in order."""

    name: str
    doc: str
    fields: tuple[Field, ...]

    @property
    def snake(self) -> str:
        """The record's name in function names (``alloc_robots``)."""
        return re.sub(r"(?<!^)(?=[A-Z])", "_", self.name).lower()


def _group(name: str, doc: str, rows: list[tuple]) -> Group:
    return Group(name, doc, tuple(Field(*row) for row in rows))


R_ = "ro:ro + R"  # the scenario's robots in the packed robot arrays
P_ = "po:po + P"
D_ = "do:do + D"

SCEN = _group("Scen", """The mission's constants: the packed scenario's numbers, the switches, each robot's weights, the
random root, robots' own numbers (R,), parts' (P,) and moving obstacles' (D,), and the grids the
engine bins things on (:mod:`rescuebots.engine.phases.spatial`).""", [
    ("W", "f8", "", "sf[s, F_W]", "world width (units)"),
    ("H", "f8", "", "sf[s, F_H]", "world height (units)"),
    ("gx", "f8", "", "sf[s, F_GX]", "assembly point (goal), x (units)"),
    ("gy", "f8", "", "sf[s, F_GY]", "assembly point (goal), y (units)"),
    ("gr", "f8", "", "sf[s, F_GR]", "goal radius: a part is delivered within it (units)"),
    ("loss", "f8", "", "sf[s, F_LOSS]", "probability that a message to one recipient is lost"),
    ("crange", "f8", "", "sf[s, F_RANGE]", "communication range (units; inf: global)"),
    ("thr", "f8", "", "sf[s, F_THR]", "speed threshold under which a pusher calls for aid (units/step)"),
    ("cinbound", "f8", "", "sf[s, F_INBOUND]", "cosine of the in-bound angle (MODEL.md 9)"),
    ("ncell", "f8", "", "sf[s, F_NAVCELL]", "navigation grid cell (units)"),
    ("ecell", "f8", "", "sf[s, F_EXPCELL]", "coverage (explored) grid cell (units)"),
    ("inflate", "f8", "", "sf[s, F_INFLATE]", "obstacle inflation on the navigation grid: largest body radius plus half a cell (units)"),
    ("fprob", "f8", "", SET, "probability that a robot fails (1 when a fixed number fail, 0: no faults)"),
    ("fkind", "i8", "", "si[s, I_FKIND]", "fault kind (an index of rescuebots.model.scenario.FAULT_KINDS)"),
    ("limit", "i8", "", "si[s, I_STEPS]", "step limit of the mission (steps)"),
    ("penalty", "i8", "", "si[s, I_PENALTY]", "steps a mission that times out counts (steps)"),
    ("recall", "i8", "", "si[s, I_RECALL]", "recall interval: how long a call or a claim holds (steps)"),
    ("aid_every", "i8", "", "si[s, I_AID]", "steps between two aid calls for one part (steps)"),
    ("relay", "b1", "", "si[s, I_RELAY] != 0", "whether messages are relayed over connected robots"),
    ("conflicts", "i8", "", SET, "the conflict decisions made, a bit mask (run's switch and scenario's list; for a policy "
     "the switch applies to, the immune protocol's)"),
    ("allocator", "i8", "", SET, "the allocation policy, its number in rescuebots.engine.allocators.registry"),
    ("quiet", "b1", "", SET, "the policy sends no messages (a centralised one: the oracle)"),
    ("R", "i8", "", "si[s, I_NR]", "robots"),
    ("P", "i8", "", "si[s, I_NP]", "parts"),
    ("D", "i8", "", "si[s, I_ND]", "moving obstacles"),
    ("NO", "i8", "", "si[s, I_NO]", "static obstacles"),
    ("enx", "i8", "", SET, "coverage grid columns"),
    ("eny", "i8", "", SET, "coverage grid rows"),
    ("gny", "i8", "", SET, "navigation grid rows"),
    ("gnx", "i8", "", SET, "navigation grid columns"),
    ("MCAP", "i8", "", SET, "the most messages one step may send (records; the buffers grow to it as needed)"),
    ("root", "u8", "1", GIVEN, "the mission's random root (rescuebots.engine.rng.mission_key)"),
    ("w", "f8", "R, 7", SET, "each robot's seven cost weights (the run's, unless a driven mission sets them)"),
    ("norm", "f8", "7", "sf[s, F_NORM:F_NORM + 7]", "the cost terms' divisors (rescuebots.model.cost.normalisation)"),
    ("obs", "f8", "NO, 5", GIVEN, "static obstacles, packed (rescuebots.model.geometry.pack_obstacles)"),
    ("bb", "f8", "NO, 4", GIVEN, "static obstacles' bounding boxes (units)"),
    ("ptr", "i8", "P + 1", GIVEN, "task graph: adjacency pointers into aidx"),
    ("aidx", "i8", "NA", GIVEN, "task graph: neighbour parts (local indices)"),
    ("spd", "f8", "R", f"rf[{R_}, R_SPEED]", "robot speed (units/step)"),
    ("cturn", "f8", "R", f"np.cos(rf[{R_}, R_TURN])", "cosine of the robot's turn rate (per step)"),
    ("sturn", "f8", "R", f"np.sin(rf[{R_}, R_TURN])", "sine of the robot's turn rate (per step)"),
    ("rrad", "f8", "R", f"rf[{R_}, R_RAD]", "robot body radius (units)"),
    ("rcapy", "f8", "R", f"rf[{R_}, R_CAP]", "robot pushing capacity (weight units)"),
    ("rcost", "f8", "R", f"rf[{R_}, R_COST]", "robot operating cost per step (cost units)"),
    ("rng", "f8", "R", f"rf[{R_}, R_RANGE]", "robot sensing range (units)"),
    ("caps", "i8", "R", f"rcap[{R_}]", "robot abilities, a bit mask of the suite's capabilities"),
    ("prad", "f8", "P", f"pf[{P_}, P_RAD]", "part radius (units)"),
    ("pw", "f8", "P", f"pf[{P_}, P_W]", "part weight (weight units)"),
    ("peff", "f8", "P", f"pf[{P_}, P_EFF]", "part effort factor"),
    ("pload", "f8", "P", f"pf[{P_}, P_W] * pf[{P_}, P_EFF]", "capacity a part needs: weight times effort (weight units)"),
    ("pbit", "i8", "P", f"pcap[{P_}]", "the ability a part needs, a bit index of the suite's capabilities"),
    ("patience", "i8", "", "si[s, I_PATIENCE]", "how long a robot waits for help before it gives up (steps; 0: for ever)"),
    ("dr", "f8", "D", f"df[{D_}, D_RAD]", "moving obstacle radius (units)"),
    ("dwalk", "f8", "D", f"df[{D_}, D_WALK]", "moving obstacle's random-walk switch"),
    ("dsd", "f8", "D", f"df[{D_}, D_SD]", "moving obstacle heading noise, standard deviation (radians/step)"),
    ("dspeed", "f8", "D", f"df[{D_}, D_SPEED]", "moving obstacle speed (units/step)"),
    ("ocell", "f8", "", SET, "static obstacles' grid cell (units)"),
    ("onx", "i8", "", SET, "static obstacles' grid columns"),
    ("ony", "i8", "", SET, "static obstacles' grid rows"),
    ("ostart", "i8", "OCELLS + 1", GIVEN, "static obstacles binned by bounding box: each cell's start in oitems"),
    ("oitems", "i8", "OITEMS", GIVEN, "static obstacles binned by bounding box: the obstacles of each cell"),
    ("pcell", "f8", "", SET, "parts' grid cell (units)"),
    ("pnx", "i8", "", SET, "parts' grid columns"),
    ("pny", "i8", "", SET, "parts' grid rows"),
    ("prmax", "f8", "", SET, "largest part radius (units)"),
    ("collide", "b1", "", "si[s, I_COLLIDE] != 0", "whether robots and pushed parts are bodies to one another (world.robot_collisions)"),
    ("rcell", "f8", "", SET, "robots' grid cell (units)"),
    ("rnx", "i8", "", SET, "robots' grid columns"),
    ("rny", "i8", "", SET, "robots' grid rows"),
    ("rreach", "f8", "", SET, "how far a robot can be from where it was binned, plus the largest robot radius (units)"),
    ("preach", "f8", "", SET, "how far a part can be from where it was binned as a body, plus the largest part radius (units)"),
    ("own", "b1", "", SET, "whether each robot acts on its own knowledge (communication.knowledge own; never under a "
     "full-information policy, the oracle)"),
])

ROBOTS = _group("Robots", """The robots (R,): pose, state and target, search waypoint, progress toward a target, faults,
coverage maps (in tiles: :mod:`rescuebots.engine.phases.coverage`), sensing caches, what each
heard of the parts, time per state, their random streams, the robots binned on their grid
(:mod:`rescuebots.engine.phases.spatial`), and, with ``knowledge: own`` (MODEL.md 14), each robot's
own view of the task graph (KR = R; KR = 0 otherwise).""", [
    ("x", "f8", "R", f"rf[{R_}, R_X]", "position, x (units)"),
    ("y", "f8", "R", f"rf[{R_}, R_Y]", "position, y (units)"),
    ("hx", "f8", "R", f"np.cos(rf[{R_}, R_H])", "unit heading, x"),
    ("hy", "f8", "R", f"np.sin(rf[{R_}, R_H])", "unit heading, y"),
    ("state", "i8", "R", 0, "state (SEARCH, APPROACH, HELP, WAIT, PUSH, FAILED: STATE_NAMES)"),
    ("target", "i8", "R", -1, "the part it works on (-1: none)"),
    ("wx", "f8", "R", f"rf[{R_}, R_X]", "search waypoint, x (units; starts where the robot stands)"),
    ("wy", "f8", "R", f"rf[{R_}, R_Y]", "search waypoint, y (units)"),
    ("wp_until", "i8", "R", 0, "step until which the waypoint is kept (steps)"),
    ("best_d", "f8", "R", "inf", "closest it has come to its target so far (units)"),
    ("best_t", "i8", "R", 0, "step at which it came closest (steps)"),
    ("fail_at", "i8", "R", -1, "step at which it fails (-1: never)"),
    ("recover_at", "i8", "R", -1, "step at which it recovers (-1: never)"),
    ("vtile", "i4", "R, NT", -1, "each robot's coverage tiles: index in the pool (-1: none yet)"),
    ("vpool", "i4", "NV", 0, "the coverage tiles' visit counts"),
    ("vused", "i8", "1", 0, "coverage tiles in use"),
    ("ecur", "i8", "R", -1, "coverage cell it stands on (-1: none yet)"),
    ("so_f", "f8", "R, 3", 0, "obstacle-sensing cache: x, y where it last looked and the margin that look covers (units)"),
    ("sp_f", "f8", "R, 3", 0, "part-sensing cache: x, y where it last looked and the margin that look covers (units)"),
    ("sp_ver", "i8", "R", -1, "lying-parts version at its last look"),
    ("heard_free", "b1", "R, P", False, "parts it keeps in mind as free to take"),
    ("heard_any", "b1", "R", False, "whether it keeps any part in mind"),
    ("heard_bits", "u8", "R, (P + 63) // 64", 0, "parts it may keep in mind, 64 to a word: a bit set whenever heard_free is (a look at "
     "the words finds them without a look at every part)"),
    ("taken_until", "i8", "R, P", 0, "step until which it believes each part taken by another (steps)"),
    ("announced_at", "i8", "R, P", "NEVER", "step at which it last announced each part (steps)"),
    ("st_time", "i4", "R, NSTATE", 0, "steps spent in each state (steps)"),
    ("search", "u8", "R", SET, "each robot's search stream (rescuebots.engine.rng)"),
    ("wait_until", "i8", "R", 0, "step at which its current wait runs out of patience (steps)"),
    ("ostream", "u8", "1", SET, "the stream from which each step's acting order is drawn (MODEL.md 14)"),
    ("aim_x", "f8", "R", 0, "where it heads for its target, x (units)"),
    ("aim_y", "f8", "R", 0, "where it heads for its target, y (units)"),
    ("rgstart", "i8", "RG + 1", 0, "robots binned on their grid: each cell's start in rgitems"),
    ("rgitems", "i8", "max(R, 1)", 0, "robots binned on their grid: the robots of each cell"),
    ("rgfill", "i8", "RG + 1", 0, "robots binned on their grid: fill counters"),
    ("vprio", "f8", "KR, P", "sf[s, F_P0]", "each robot's own view of the parts' priorities (knowledge own)"),
    ("vrem", "b1", "KR, P", True, "parts each robot believes still to deliver (knowledge own)"),
    ("ndlv", "i8", "KR", 0, "deliveries each robot knows of (knowledge own)"),
    ("mem_x", "f8", "R, P", EMPTY, "where it believes each part it keeps in mind lies, x (units; read only where heard_free)"),
    ("mem_y", "f8", "R, P", EMPTY, "where it believes each part it keeps in mind lies, y (units; read only where heard_free)"),
])

BIDS = _group("Bids", """The bid each robot holds or works on (R,): the immune protocol's and the auction's bids, and the
part greedy's robots chose; shared by the policies that bid, and cleared by any that takes a robot off its
part (a fault, an order).""", [
    ("part", "i8", "R", -1, "the part of its bid (-1: none)"),
    ("cost", "f8", "R", 0, "its bid's cost (equation 1 or 3)"),
    ("round", "i8", "R", 0, "the call's round it bids in"),
    ("x", "f8", "R", 0, "where the call said the part was, x (units)"),
    ("y", "f8", "R", 0, "where the call said the part was, y (units)"),
])

IMMUNE = _group("Immune", """The immune protocol's own state (R,), beside its bid (:mod:`rescuebots.engine.allocators.immune`;
empty under the other policies).""", [
    ("need", "f8", "RI", 0, "the capacity the call it bids on needs (weight units)"),
    ("better", "f8", "RI", 0, "capacity of better bids heard (weight units)"),
    ("origin", "i8", "RI", 0, "the decision the bid comes from"),
])

AUCTION = _group("Auction", """The auction's own state (:mod:`rescuebots.engine.allocators.auction`; empty under the other
policies): each bidder's seller (R,), and each auctioneer's book (R, NBOOK: at most ``BOOK`` bids).""", [
    ("seller", "i8", "RA", -1, "who called the part it bids for (-1: none)"),
    ("sent", "b1", "RA", False, "whether its bid has gone"),
    ("book_part", "i8", "RA", -1, "the part each auctioneer auctions (-1: none)"),
    ("book_round", "i8", "RA", 0, "its round"),
    ("book_n", "i8", "RA", 0, "bids in its book"),
    ("book_who", "i8", "RA, NBOOK", 0, "the bidders in its book"),
    ("book_cost", "f8", "RA, NBOOK", 0, "their costs"),
    ("book_cap", "f8", "RA, NBOOK", 0, "their capacities (weight units)"),
    ("due_part", "i8", "RA", -1, "the part of the last award of an auctioneer waiting at it (-1: none)"),
    ("due_from", "i8", "RA", 0, "the step of that award"),
    ("due_at", "i8", "RA", 0, "the step by which that award's winners should have arrived (steps)"),
    ("due_cap", "f8", "RA", 0, "the capacity at the part the award should bring (weight units)"),
])

ORACLE = _group("Oracle", """The oracle's own state (:mod:`rescuebots.engine.allocators.oracle`; empty under the other
policies).""", [
    ("sig", "i8", "NSIG", -1, "the signature of the situation it last solved"),
])

CBBA = _group("Cbba", """CBBA's tables (:mod:`rescuebots.engine.allocators.cbba`; empty under the other policies): per robot
and task (Rk, T; T = P x slots), and each robot's bundle and path (Rk, L). What each robot knows of
the parts is :class:`Known`.""", [
    ("y", "f8", "Rk, T", 0, "the winning bid each robot believes, per task"),
    ("z", "i8", "Rk, T", -1, "the winner each robot believes, per task (-1: none)"),
    ("tau", "i8", "Rk, T", 0, "step of the news (steps)"),
    ("wcap", "f8", "Rk, T", 0, "the winner's capacity (weight units)"),
    ("changed", "b1", "Rk, T", False, "whether to broadcast the entry"),
    ("bundle", "i8", "Rk, L", 0, "each robot's bundle of tasks"),
    ("nbundle", "i8", "Rk", 0, "its bundle's length"),
    ("path", "i8", "Rk, L", 0, "its path (the bundle in order of execution)"),
    ("npath", "i8", "Rk", 0, "its path's length"),
])

KNOWN = _group("Known", """What each robot knows of the parts (RK, PK), for the policies that keep it: CBBA's robots, and
those of a mission driven from outside (:mod:`rescuebots.env`); empty under the other policies. A
robot learns of a part it senses lying or hears called (:func:`rescuebots.engine.allocators.cbba.learn`).""", [
    ("known", "b1", "RK, PK", False, "parts each robot knows of"),
    ("x", "f8", "RK, PK", 0, "where it knows each part to be, x (units)"),
    ("y", "f8", "RK, PK", 0, "where it knows each part to be, y (units)"),
    ("dirty", "b1", "RK", False, "whether what it knows changed since its bundle was built (CBBA builds it anew)"),
])

ORDERS = _group("Orders", """The orders given from outside (:mod:`rescuebots.env`) to the robots of a driven mission, carried
out at the next step (:func:`rescuebots.engine.phases.allocation.obey`); empty under the other policies.""", [
    ("order", "i8", "RO", "NO_ORDER", "the order for the next step (NO_ORDER, ORDER_SEARCH or a part)"),
])

PARTS = _group("Parts", """The parts (P,), and scratch rebuilt each step: the parts binned on their grid, the parts binned
as bodies on the robots' grid, and each part's pushers in id order.""", [
    ("px", "f8", "P", f"pf[{P_}, P_X]", "position, x (units)"),
    ("py", "f8", "P", f"pf[{P_}, P_Y]", "position, y (units)"),
    ("phx", "f8", "P", 1.0, "unit heading of a pushed part, x"),
    ("phy", "f8", "P", 0.0, "unit heading of a pushed part, y"),
    ("status", "i8", "P", 0, "LYING, MOVING or DELIVERED"),
    ("att_cap", "f8", "P", 0, "capacity of the robots attached (weight units)"),
    ("att_n", "i8", "P", 0, "robots attached"),
    ("aid_open", "b1", "P", False, "whether an aid call is open"),
    ("last_call", "i8", "P", "NEVER", "step of its last call (steps)"),
    ("last_aid", "i8", "P", "NEVER", "step of its last aid call (steps)"),
    ("prio", "f8", "P", "sf[s, F_P0]", "priority (the task graph's, MODEL.md 10)"),
    ("remaining", "b1", "P", True, "whether still in the task graph (not delivered)"),
    ("deliv", "i4", "P", -1, "delivery step (-1: not delivered)"),
    ("seen", "b1", "P", False, "whether any robot has sensed it"),
    ("gstart", "i8", "PG + 1", 0, "parts binned on their grid: each cell's start in gitems"),
    ("gitems", "i8", "P", 0, "parts binned on their grid: the parts of each cell"),
    ("gfill", "i8", "PG + 1", 0, "parts binned on their grid: fill counters"),
    ("bstart", "i8", "RG + 1", 0, "parts not delivered, binned as bodies on the robots' grid: each cell's start in bitems"),
    ("bitems", "i8", "P", 0, "parts not delivered, binned as bodies on the robots' grid: the parts of each cell"),
    ("bfill", "i8", "RG + 1", 0, "parts binned as bodies: fill counters"),
    ("cand", "i8", "P", 0, "the candidates of one look"),
    ("pstart", "i8", "P + 1", 0, "each part's pushers: its start in pitems"),
    ("pitems", "i8", "max(R, 1)", 0, "each part's pushers, in id order"),
    ("pfill", "i8", "P + 1", 0, "each part's pushers: fill counters"),
])

DYNAMIC = _group("Dynamic", "The moving obstacles (D,).", [
    ("dx", "f8", "D", f"df[{D_}, D_X]", "position, x (units)"),
    ("dy", "f8", "D", f"df[{D_}, D_Y]", "position, y (units)"),
    ("dh", "f8", "D", f"df[{D_}, D_H]", "heading (radians)"),
    ("dc", "f8", "D, 2", SET, "heading's cosine and sine (math's, as the phase computes them)"),
    ("env", "u8", "1", SET, "their random stream"),
    ("spare", "f8", "2", 0, "the stream's spare normal draw (rescuebots.engine.rng.normal)"),
    ("stuck", "b1", "D", False, "whether each was turned round last step"),
])

NAV = _group("Nav", """Navigation: the debris maps on the grid, one (the team's, K = 1) or each robot's own (K = R,
``knowledge: own``); distance fields, built lazily (:func:`rescuebots.model.grid.field_ready`): on
the team's map one per part and one for the goal (NFR = P + 1 rows), on own maps one per robot
toward wherever it heads (NFR = R); the BFS queue and the steering caches.""", [
    ("blocked", "b1", "K, GNY, GNX", False, "the maps' blocked cells"),
    ("known", "b1", "K, NO", False, "the obstacles each map knows"),
    ("fields", "i4", "NFR, GNY * GNX", GIVEN, "distance fields (cells; a view of the caller's scratch)"),
    ("field_trust", "i8", "NFR", -1, "map version each field was built on (-1: none)"),
    ("field_tc", "i8", "NFR", -1, "each field's target cell (-1: none)"),
    ("field_level", "i8", "NFR", 0, "last complete level of each field (cells)"),
    ("field_done", "b1", "NFR", False, "whether each field is whole"),
    ("field_pending", "b1", "NFR", False, "whether cells it has not reached yet were blocked"),
    ("queue", "i8", "GNY * GNX", EMPTY, "the BFS queue (cells)"),
    ("nav_i", "i8", "R + P, 4", -1, "steering cache per robot and part: field, map version, straight-line flag, until"),
    ("nav_f", "f8", "R + P, 4", 0, "steering cache per robot and part: direction and target (units)"),
    ("mapver", "i8", "K", 0, "each map's version: what it has learnt"),
])

COMMS = _group("Comms", """Two message buffers (delivered this step, filled this step) and the addressing grid
(:func:`rescuebots.engine.phases.messages.neighbourhoods`).""", [
    ("msg", "f8", "2, MROOM, NMF", 0, "message records (columns M_*); MROOM rows, grown up to MCAP as a step needs (phases.common.room)"),
    ("rec", "u8", "2, MROOM, NW", 0, "each message's recipients, as bits (as many rows as msg)"),
    ("nmsg", "i8", "2", 0, "messages in each buffer"),
    ("grid", "i8", "2", 0, "the addressing grid's shape (nx, ny)"),
    ("cellw", "f8", "1", 0, "its cells' width (units; at least the range)"),
    ("cell_start", "i8", "NCELL + 1", 0, "robots binned by cell: each cell's start"),
    ("cell_items", "i8", "R", 0, "robots binned by cell: the robots"),
    ("fill", "i8", "NCELL + 1", 0, "robots binned by cell: fill counters"),
    ("comp", "i8", "R", 0, "with relay: each robot's connected component"),
    ("queue", "i8", "R", 0, "with relay: the BFS queue"),
    ("silent", "b1", "R", False, "transmitters down (a mute fault: they send and relay nothing, and still hear)"),
])

LOG = _group("Log", """What a traced mission records (:func:`rescuebots.engine.phases.record.record`,
:class:`rescuebots.engine.api.Trace`); one-element arrays when the mission is not traced.""", [
    ("on", "b1", "", SET, "whether it traces"),
    ("ev", "f8", "NEV, 6", 0, "events: step, kind, robot, part, value, value2 (grown as needed)"),
    ("n", "i8", "", 0, "events recorded"),
    ("rob", "f8", "ROWS, R, 5", 0, "each step's robots: x, y, heading, state, target"),
    ("part", "f8", "ROWS, P, 4", 0, "each step's parts: x, y, status, priority"),
    ("dyn", "f8", "ROWS, D, 2", 0, "each step's moving obstacles: x, y"),
    ("known_at", "i8", "KM, NOK", -1, "step each debris map learnt each obstacle (-1: not yet)"),
    ("kev", "f8", "NEV, NKB", 0, "changes of belief: step, robot, part, code, x, y, priority (grown as needed)"),
    ("kn", "i8", "", 0, "changes of belief recorded"),
    ("klast", "f8", "RL, PL, 4", 0, "each robot's last recorded belief of each part"),
])

MISSION = _group("Mission", """One mission between two steps: the records above, the scalars that change (``SC_*`` in
:mod:`rescuebots.engine.phases.common`), the counters and the fault stream.""", [
    ("c", "rec", "Scen", GIVEN, "the constants"),
    ("rb", "rec", "Robots", GIVEN, "the robots"),
    ("bd", "rec", "Bids", GIVEN, "the robots' bids"),
    ("immune", "rec", "Immune", GIVEN, "the immune protocol's own state"),
    ("auction", "rec", "Auction", GIVEN, "the auction's own state"),
    ("oracle", "rec", "Oracle", GIVEN, "the oracle's own state"),
    ("cbba", "rec", "Cbba", GIVEN, "CBBA's tables"),
    ("known", "rec", "Known", GIVEN, "what each robot knows of the parts"),
    ("orders", "rec", "Orders", GIVEN, "the orders given from outside"),
    ("pt", "rec", "Parts", GIVEN, "the parts"),
    ("dyn", "rec", "Dynamic", GIVEN, "the moving obstacles"),
    ("nav", "rec", "Nav", GIVEN, "navigation"),
    ("cm", "rec", "Comms", GIVEN, "the message buffers"),
    ("log", "rec", "Log", GIVEN, "the trace"),
    ("sc", "i8", "NSC", GIVEN, "the scalars that change: step, delivered, versions, current buffer (SC_*)"),
    ("count", "i8", "NCOUNT", GIVEN, "the counters (COUNTER_NAMES)"),
    ("fstream", "u8", "1", GIVEN, "the fault stream"),
])

SUITE = _group("Suite", """A packed suite as one record (a :class:`rescuebots.engine.pack.PackedSuite`, as
:func:`rescuebots.engine.kernel.suite_record` makes it): ``S`` scenarios; robots, parts, obstacles and moving obstacles summed over them.""", [
    ("sf", "f8", "S, NF", GIVEN, "each scenario's float constants (columns F_*)"),
    ("si", "i8", "S, NI", GIVEN, "each scenario's int constants and offsets (columns I_*)"),
    ("skey", "u8", "S", GIVEN, "each scenario's random key (rescuebots.engine.rng.scenario_key)"),
    ("rf", "f8", "RS, NRF", GIVEN, "robots' numbers (columns R_*)"),
    ("rcap", "i8", "RS", GIVEN, "robots' abilities, bit masks"),
    ("pf", "f8", "PS, NPF", GIVEN, "parts' numbers (columns P_*)"),
    ("pcap", "i8", "PS", GIVEN, "the ability each part needs, a bit index"),
    ("obs", "f8", "OS, 5", GIVEN, "static obstacles, packed"),
    ("df", "f8", "DS, NDF", GIVEN, "moving obstacles' numbers (columns D_*)"),
    ("aptr", "i8", "PS + S", GIVEN, "task graphs: adjacency pointers (absolute into aidx)"),
    ("aidx", "i8", "2 * EDGES", GIVEN, "task graphs: neighbour parts (local to the scenario)"),
])

BATCH = _group("Batch", """A batch of missions (M,) for :func:`rescuebots.engine.kernel.run_batch`: each mission's scenario,
weight set, trial, conflict switch and policy, and the weight sets.""", [
    ("scen", "i8", "M", GIVEN, "each mission's scenario (a row of the suite)"),
    ("weight", "i8", "M", GIVEN, "each mission's weight set (a row of weights)"),
    ("trial", "i8", "M", GIVEN, "each mission's trial"),
    ("conf", "i8", "M", GIVEN, "each mission's conflict switch, a bit mask"),
    ("alloc", "i8", "M", GIVEN, "each mission's allocation policy"),
    ("weights", "f8", "NW, 7", GIVEN, "the weight sets"),
])

OUTPUTS = _group("Outputs", """What a batch of missions (M,) writes: steps, scores and completion per mission, each part's
delivery step and each robot's steps per state (mission ``i``'s at ``off_p[i]`` and ``off_r[i]``),
and the counters.""", [
    ("steps", "i8", "M", GIVEN, "steps simulated"),
    ("score", "i8", "M", GIVEN, "steps if completed, else the penalty"),
    ("done", "b1", "M", GIVEN, "whether every part was delivered"),
    ("deliv", "i4", "PM", GIVEN, "each part's delivery step (-1: not delivered)"),
    ("off_p", "i8", "M", GIVEN, "where each mission's parts start in deliv"),
    ("state", "i4", "RM, NSTATE", GIVEN, "each robot's steps in each state"),
    ("off_r", "i8", "M", GIVEN, "where each mission's robots start in state"),
    ("count", "i8", "M, NCOUNT", GIVEN, "the counters (COUNTER_NAMES)"),
])

ENV_CONFIG = _group("EnvConfig", """A learning environment's settings for one batch step (:mod:`rescuebots.env`).""", [
    ("mode", "i8", "", GIVEN, "0: allocation actions, 1: weights actions"),
    ("per_robot", "b1", "", GIVEN, "weights mode: each robot its own row of actions (else row 0, the team's)"),
    ("interval", "i8", "", GIVEN, "weights mode: engine steps per environment step (steps)"),
    ("max_skip", "i8", "", GIVEN, "at most this many engine steps per environment step (0: no limit)"),
    ("bonus", "f8", "", GIVEN, "the shaped reward's bonus per part delivered (steps)"),
])

ENV_SCRATCH = _group("EnvScratch", """A learning environment's memory between batch steps, per environment and robot (E, Rmax).""", [
    ("fresh", "b1", "E", GIVEN, "whether each environment has just started its mission (observed, not stepped)"),
    ("decide", "b1", "E, Rmax", GIVEN, "robots at a decision point"),
    ("nknown", "i8", "E, Rmax", GIVEN, "parts each robot knew of after the last engine step"),
    ("newk", "b1", "E, Rmax", GIVEN, "whether each robot learnt of a part since its last decision"),
    ("freed", "b1", "E, Rmax", GIVEN, "whether each robot became free since its last decision"),
    ("was", "i8", "E, Rmax", GIVEN, "each robot's state after the last engine step"),
    ("msgs", "f4", "E, Rmax, L, NMSG", GIVEN, "each robot's memory of the messages it heard, newest first"),
])

ENV_OBS = _group("EnvObs", """A learning environment's observations (rescuebots.env.kernel's feature tuples).""", [
    ("robot", "f4", "E, Rmax, NROB", GIVEN, "each robot's own features"),
    ("parts", "f4", "E, Rmax, Pmax, NPART", GIVEN, "each robot's view of each part"),
    ("part_mask", "b1", "E, Rmax, Pmax", GIVEN, "which parts each robot knows of"),
    ("messages", "f4", "E, Rmax, L, NMSG", GIVEN, "each robot's remembered messages"),
    ("action_mask", "b1", "E, Rmax, NACT", GIVEN, "each robot's allowed actions"),
    ("robot_mask", "b1", "E, Rmax", GIVEN, "which robots exist and are at a decision point"),
    ("target", "i8", "E, Rmax", GIVEN, "each robot's current part (-1: none)"),
])

ENV_OUT = _group("EnvOut", """What one batch step of a learning environment returns, per environment (E,).""", [
    ("reward", "f8", "E", GIVEN, "minus the engine steps run (and the penalty's excess at the limit), plus the bonus"),
    ("done", "b1", "E", GIVEN, "whether the mission ended"),
    ("completed", "b1", "E", GIVEN, "whether every part was delivered"),
    ("t", "i8", "E", GIVEN, "the mission's step (steps)"),
    ("ran", "i8", "E", GIVEN, "engine steps run (steps)"),
    ("invalid", "i8", "E", GIVEN, "actions refused as unavailable"),
])

#: Every record of a mission, in the order the generated module declares them.
GROUPS: tuple[Group, ...] = (SCEN, ROBOTS, BIDS, IMMUNE, AUCTION, ORACLE, CBBA, KNOWN, ORDERS, PARTS, DYNAMIC, NAV, COMMS, LOG, MISSION)
#: Records that carry a batch's inputs and outputs into compiled code (allocated, never copied).
CARRIERS: tuple[Group, ...] = (SUITE, BATCH, OUTPUTS, ENV_CONFIG, ENV_SCRATCH, ENV_OBS, ENV_OUT)

_BUILTINS = {"max", "min"}
#: What a column expression may name of its scenario: offsets into the packed arrays and sizes.
_OFFSETS = {"ro": "I_ROFF", "po": "I_POFF", "do": "I_DOFF", "R": "I_NR", "P": "I_NP", "D": "I_ND"}


def _names(expr: str) -> list[str]:
    return [n for n in re.findall(r"[A-Za-z_]\w*", expr) if n not in _BUILTINS and not keyword.iskeyword(n)]


def sizes(g: Group) -> list[str]:
    """The named sizes the group's allocator takes, in order of first use."""
    out: list[str] = []
    for f in g.fields:
        if f.init == GIVEN:
            continue  # its shape is the given value's
        for d in f.dims:
            for n in _names(d):
                if n not in CONSTANTS and n not in out:
                    out.append(n)
    return out


def _fill(f: Field) -> str:
    v = f.init
    if isinstance(v, bool):
        return "True" if v else "False"
    if isinstance(v, (int, float)):
        return repr(float(v)) if f.dtype == "f8" else repr(int(v))
    return FILLS.get(v, v)


def _alloc_expr(f: Field) -> str:
    if f.init == GIVEN or f.dtype == "rec":
        return f.name
    dt = f"np.{DTYPES[f.dtype]}"
    if not f.dims:  # a scalar: its zero, set later
        return {"f8": "0.0", "f4": "np.float32(0)", "i8": "0", "i4": "np.int32(0)", "u8": "np.uint64(0)", "b1": "False"}[f.dtype]
    shape = f.dims[0] if len(f.dims) == 1 else "(" + ", ".join(f.dims) + ")"
    if f.init == EMPTY:
        return f"np.empty({shape}, dtype={dt})"
    fill = "0" if (f.init == SET or f.column) else _fill(f)
    if fill in ("0", "0.0", "False"):
        return f"np.zeros({shape}, dtype={dt})"
    if fill == "True":
        return f"np.ones({shape}, dtype={dt})"
    return f"np.full({shape}, {fill}, dtype={dt})"


def _docstring(g: Group, indent: str) -> str:
    lines = [f'{indent}"""{g.doc.splitlines()[0]}'] + [f"{indent}{ln}" if ln else "" for ln in g.doc.splitlines()[1:]]
    lines += ["", f"{indent}Attributes:"]
    for f in g.fields:
        if f.dtype == "rec":
            what = f":class:`{f.shape}`"
        else:
            what = DTYPES[f.dtype].rstrip("_") + (f" ({', '.join(f.dims)}{',' if len(f.dims) == 1 else ''})" if f.dims else "")
        src = ""
        if f.column:
            src = f" From ``{f.init}``."
        elif f.init == SET:
            src = " Set by ``new_mission``."
        elif f.init == GIVEN and f.dtype != "rec":
            src = " Given to the allocator."
        elif f.init not in (EMPTY, GIVEN) and f.dtype != "rec":
            src = f" Starts at ``{f.init}``."
        lines.append(f"{indent}    {f.name}: {what}. {f.doc[0].upper() + f.doc[1:]}.{src}")
    lines.append(f'{indent}"""')
    return "\n".join(lines)


def generate() -> str:
    """The text of :mod:`rescuebots.engine.records`, from the table."""
    consts: dict[str, list[str]] = {}
    packed_consts: set[str] = set()
    for g in GROUPS:
        for f in g.fields:
            for n in _names(f.shape) + (_names(f.init) if isinstance(f.init, str) else []):
                if n in CONSTANTS:
                    consts.setdefault(CONSTANTS[n], [])
                    if n not in consts[CONSTANTS[n]]:
                        consts[CONSTANTS[n]].append(n)
                if re.fullmatch(r"[FIRPD]_[A-Z0-9]+", n):
                    packed_consts.add(n)
                if f.column and n in _OFFSETS:
                    packed_consts.add(_OFFSETS[n])
    out = [
        '"""The mission state\'s records, their allocation, their loading from the packed suite and the copy',
        "of a mission: written by ``python src/rescuebots/engine/fields.py`` from the table in",
        ":mod:`rescuebots.engine.fields`. Do not edit it: change the table and run that command (a test",
        'checks this file is what the table writes)."""',
        "",
        "from __future__ import annotations",
        "",
        "import numpy as np",
        "from numba import njit",
        "from numba.core import config as numba_config",
        "from numba.core import types",
        "from numba.experimental import structref",
        "",
    ]
    for mod, items in [("rescuebots.engine.pack", sorted(packed_consts))] + [(m, sorted(consts[m])) for m in sorted(consts)]:
        line = f"from {mod} import " + ", ".join(items)
        out += [line] if len(line) <= 130 else [f"from {mod} import ("] + [f"    {n}," for n in items] + [")"]
    out += [
        "",
        "",
        "class _Record(types.StructRef):",
        '    """A record of the mission state: its fields keep the types they are built with."""',
        "",
        "    def preprocess_fields(self, fields):",
        "        return tuple((name, types.unliteral(typ)) for name, typ in fields)",
    ]
    for g in GROUPS + CARRIERS:
        out += ["", "", f"class {g.name}(structref.StructRefProxy):", _docstring(g, "    "), "",
                f"    FIELDS = {tuple(f.name for f in g.fields)!r}", "", "", "@structref.register",
                f"class {g.name}Type(_Record):", f'    """The numba type of :class:`{g.name}`."""', "", "",
                f"structref.define_proxy({g.name}, {g.name}Type, list({g.name}.FIELDS))"]
    names = ", ".join(g.name for g in GROUPS + CARRIERS)
    out += [
        "",
        "",
        "if numba_config.DISABLE_JIT:  # plain Python (the determinism checker's reference run): plain records",
        "",
        "    def _plain(proxy: type) -> type:",
        "        def __init__(self, *values) -> None:",
        "            self.__dict__.update(zip(proxy.FIELDS, values))",
        "",
        '        return type(proxy.__name__, (), {"FIELDS": proxy.FIELDS, "__init__": __init__, "__doc__": proxy.__doc__,',
        '                                         "__module__": __name__})',
        "",
        f"    {names} = (",
        f"        _plain(p) for p in ({names}))",
    ]
    for g in GROUPS[:-1] + CARRIERS:
        params = sizes(g) + [f.name for f in g.fields if f.init == GIVEN]
        out += ["", "", "@njit(cache=True)", f"def alloc_{g.snake}({', '.join(params)}):",
                f'    """A new :class:`{g.name}` at its declared initial values (sizes by name; see the table)."""',
                f"    return {g.name}("]
        out += [f"        {_alloc_expr(f)}," for f in g.fields]
        out.append("    )")
        cols = [f for f in g.fields if f.column]
        if cols:
            out += ["", "", "@njit(cache=True)", f"def load_{g.snake}(a, s, {', '.join(PACKED)}):",
                    f'    """Load :class:`{g.name}` ``a`` with scenario ``s``\'s packed columns."""',
                    ]
            used = {n for f in cols for n in _names(f.init)}
            out += [f"    {n} = si[s, {col}]" for n, col in _OFFSETS.items() if n in used]
            for f in cols:
                out.append(f"    a.{f.name}{'[:]' if f.dims else ''} = {f.init}")
    for g in GROUPS[:-1]:
        out += ["", "", "@njit(cache=True)", f"def copy_{g.snake}(a: {g.name}) -> {g.name}:",
                f'    """An independent copy of :class:`{g.name}` ``a``: every array copied."""', f"    return {g.name}("]
        out += [f"        a.{f.name}{'.copy()' if f.dims else ''}," for f in g.fields]
        out.append("    )")
    out += ["", "", "@njit(cache=True)", "def copy_mission(m: Mission) -> Mission:",
            '    """An independent copy of mission ``m``: every array copied, the random streams with them, so the',
            '    copy, advanced alike, replays the same future."""',
            "    return Mission("]
    for f in MISSION.fields:
        g = next((x for x in GROUPS if x.name == f.shape), None) if f.dtype == "rec" else None
        out.append(f"        copy_{g.snake}(m.{f.name})," if g else f"        m.{f.name}.copy(),")
    out.append("    )")
    return "\n".join(out) + "\n"


#: The generated module's path.
TARGET = Path(__file__).with_name("records.py")


def main(argv: list[str] | None = None) -> int:
    """Write :mod:`rescuebots.engine.records` from the table (``--check``: only say whether it is current)."""
    argv = sys.argv[1:] if argv is None else argv
    text = generate()
    current = TARGET.read_text() if TARGET.exists() else ""
    if "--check" in argv:
        if current != text:
            print(f"{TARGET}: out of date with the table in {Path(__file__).name}; run: python src/rescuebots/engine/fields.py")
            return 1
        return 0
    if current != text:
        TARGET.write_text(text)
        print(f"wrote {TARGET}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
