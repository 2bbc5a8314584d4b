"""Names shared by every phase: robot states, part statuses, messages, events, counters, and the
two small writers every phase uses (a message record, a trace event).

The meanings are the model's (MODEL.md 3, 4, 6, 8, 9); the numbers are the engine's encoding and
the columns of the trace (:class:`rescuebots.engine.api.Trace`).
"""

from __future__ import annotations

import math
from enum import IntEnum

import numpy as np
from numba import njit

from rescuebots.model.scenario import CONFLICT_DECISIONS
from rescuebots.model.taskgraph import deliver as deliver_node


class Code(IntEnum):
    """An encoding, as one table: each member's value is its number in the engine's arrays and its
    ``label`` the name users read. Members are numbered 0, 1, ... in order (a test checks it), so
    ``labels()`` indexed by a number decodes it. The engine's compiled code uses the plain ints
    bound below (``SEARCH = 0`` ...); :data:`ENCODINGS` lists each table with the prefix of its
    ints, and a test checks every int against its member."""

    def __new__(cls, value: int, label: str):
        obj = int.__new__(cls, value)
        obj._value_ = value
        obj.label = label
        return obj

    @classmethod
    def labels(cls) -> tuple[str, ...]:
        """Every member's label, indexed by its number."""
        return tuple(m.label for m in cls)


class State(Code):
    """A robot's state (MODEL.md 3)."""

    SEARCH = 0, "search"
    APPROACH = 1, "approach"
    HELP = 2, "help"
    WAIT = 3, "wait"
    PUSH = 4, "push"
    FAILED = 5, "failed"


class Status(Code):
    """A part's status."""

    LYING = 0, "lying"
    MOVING = 1, "moving"
    DELIVERED = 2, "delivered"


class Message(Code):
    """A message's kind. An award (the auction's) names its winner in ``M_SUB``; an entry (CBBA's
    winning bid for a task) its slot and winner. With ``knowledge: own`` (MODEL.md 14) a map update
    names an obstacle the sender sensed or bumped into (in ``M_PART``), and a delivery announcement
    the part delivered."""

    CALL = 0, "call"
    BID = 1, "bid"
    CLAIM = 2, "claim"
    AWARD = 3, "award"
    ENTRY = 4, "entry"
    MAP = 5, "map update"
    DELIVERED = 6, "delivered"


class Call(Code):
    """A call's subtype: why a robot calls (MODEL.md 4, 8, 9)."""

    FOUND = 0, "found"
    WAIT = 1, "wait"
    AID = 2, "aid"
    DROP = 3, "drop"
    INBOUND = 4, "inbound"


class Event(Code):
    """A trace event's kind (columns step, kind, robot, part, value, value2)."""

    FOUND = 0, "found"
    CALL = 1, "call"
    BID = 2, "bid"
    CLAIM = 3, "claim"
    DROP = 4, "drop"
    JOIN = 5, "join"
    PUSH = 6, "push"
    DELIVER = 7, "deliver"
    PRIORITY = 8, "priority"
    CONFLICT = 9, "conflict"
    FAIL = 10, "fail"
    RECOVER = 11, "recover"
    SUPPRESS = 12, "suppress"
    LEAVE = 13, "leave"
    LOST = 14, "lost"


class Leave(Code):
    """Why a robot leaves a part (the value of a ``leave`` event)."""

    NOT_NEEDED = 0, "not needed"
    GAVE_UP = 1, "gave up"
    PATIENCE = 2, "out of patience"
    NOT_THERE = 3, "not where announced"
    ORDERED = 4, "ordered to search"


class Counter(Code):
    """A mission's counters. ``ended_deadlocked`` and ``parts_never_found`` describe how a mission
    that did not complete ended (:mod:`.outcome`); ``bytes_sent``: bytes broadcast (``MSG_BYTES`` of
    every message queued, once, whatever its recipients); ``matchings_solved``: the oracle's."""

    SENT = 0, "messages_sent"
    LOST = 1, "messages_lost"
    CALLS = 2, "calls"
    BIDS = 3, "bids"
    CLAIMS = 4, "claims"
    DROPS = 5, "drops"
    AIDS = 6, "aid_calls"
    DELIVERIES = 7, "deliveries"
    INPROCESS = 8, "conflicts_in_process"
    INBOUND = 9, "conflicts_in_bound"
    AIDING = 10, "conflicts_aiding"
    OVERFLOW = 11, "message_overflow"
    FIELDS = 12, "fields_built"
    ABANDONED = 13, "waits_abandoned"
    DEADLOCK = 14, "ended_deadlocked"
    UNFOUND = 15, "parts_never_found"
    AWARDS = 16, "awards"
    BYTES = 17, "bytes_sent"
    SOLVES = 18, "matchings_solved"
    MAPS = 19, "map_updates"
    ANNOUNCED = 20, "deliveries_announced"


#: Each encoding and the prefix of its plain ints in this module (``EV_`` + ``FOUND``: ``EV_FOUND``).
ENCODINGS = ((State, ""), (Status, ""), (Message, "MSG_"), (Call, "CALL_"), (Event, "EV_"), (Leave, "LEAVE_"),
             (Counter, "C_"))

# The plain ints the compiled code uses, one per member (checked against the members by a test).
SEARCH, APPROACH, HELP, WAIT, PUSH, FAILED = map(int, State)
NSTATE = len(State)
STATE_NAMES = State.labels()
LYING, MOVING, DELIVERED = map(int, Status)
#: An order (``orders.order``): none this step; search (leave any task). An order >= 0 is a part to go for.
NO_ORDER, ORDER_SEARCH = -2, -1
MSG_CALL, MSG_BID, MSG_CLAIM, MSG_AWARD, MSG_ENTRY, MSG_MAP, MSG_DELIVERED = map(int, Message)
MESSAGE_NAMES = Message.labels()
#: Bytes on the air of one message of each kind, as a radio would carry it: a header of kind,
#: sender and part (1 + 2 + 2 bytes) and the fields the kind uses, 4 bytes each: a call its subtype
#: (1), round, capacity needed, the part's priority and its position; a bid cost, capacity, round
#: and its position; a claim cost, capacity and round; an award its winner (2) and round; an entry
#: its slot and winner (2), bid, capacity, step and the part's position; a map update and a
#: delivery announcement the header alone (the obstacle's index, or the part, in its place).
_BYTES = {Message.CALL: 5 + 1 + 4 * 5, Message.BID: 5 + 4 * 5, Message.CLAIM: 5 + 4 * 3, Message.AWARD: 5 + 2 + 4,
          Message.ENTRY: 5 + 2 + 4 * 5, Message.MAP: 5, Message.DELIVERED: 5}
MSG_BYTES = tuple(_BYTES[m] for m in Message)
CALL_FOUND, CALL_WAIT, CALL_AID, CALL_DROP, CALL_INBOUND = map(int, Call)
CALL_NAMES = Call.labels()
(EV_FOUND, EV_CALL, EV_BID, EV_CLAIM, EV_DROP, EV_JOIN, EV_PUSH, EV_DELIVER, EV_PRIORITY, EV_CONFLICT, EV_FAIL, EV_RECOVER, EV_SUPPRESS,
 EV_LEAVE, EV_LOST) = map(int, Event)
EVENT_NAMES = Event.labels()
LEAVE_NOT_NEEDED, LEAVE_GAVE_UP, LEAVE_PATIENCE, LEAVE_NOT_THERE, LEAVE_ORDERED = map(int, Leave)
LEAVE_REASONS = Leave.labels()
# Conflict kinds (value of EV_CONFLICT); decision ``k`` is bit ``1 << k`` of ``c.conflicts`` (:func:`decides`).
CONFLICT_NAMES = CONFLICT_DECISIONS  # ("in-process", "in-bound", "aiding"): the scenario format's names, one place
CONF_INPROCESS, CONF_INBOUND, CONF_AID = (CONFLICT_NAMES.index(n) for n in ("in-process", "in-bound", "aiding"))
(C_SENT, C_LOST, C_CALLS, C_BIDS, C_CLAIMS, C_DROPS, C_AIDS, C_DELIVERIES, C_INPROCESS, C_INBOUND, C_AIDING,
 C_OVERFLOW, C_FIELDS, C_ABANDONED, C_DEADLOCK, C_UNFOUND, C_AWARDS, C_BYTES, C_SOLVES, C_MAPS, C_ANNOUNCED) = map(int, Counter)
NCOUNT = len(Counter)
COUNTER_NAMES = Counter.labels()
#: The counter of each message kind: CBBA's entries count as bids.
_COUNTS = {Message.CALL: Counter.CALLS, Message.BID: Counter.BIDS, Message.CLAIM: Counter.CLAIMS, Message.AWARD: Counter.AWARDS,
           Message.ENTRY: Counter.BIDS, Message.MAP: Counter.MAPS, Message.DELIVERED: Counter.ANNOUNCED}
MSG_COUNTER = tuple(int(_COUNTS[m]) for m in Message)
#: The counters whose sum is the messages broadcast (one per message queued, of any kind).
MESSAGE_COUNTERS = tuple(COUNTER_NAMES[k] for k in sorted(set(MSG_COUNTER)))

# Message record columns.
# ``M_X``, ``M_Y``: where the sender knows the part to be (a call's "location of the screw").
# ``M_COST``: a bid's cost; for a call, the part's priority as the caller knows it at the time of the call.
M_KIND, M_SUB, M_FROM, M_PART, M_COST, M_CAP, M_ROUND, M_X, M_Y = 0, 1, 2, 3, 4, 5, 6, 7, 8
NMF = 9

# The mission's scalar variables, kept in one int64 array (``Mission.sc``) so that phases update them in place.
# ``SC_BINNED``: 1 + the ``SC_LYINGVER`` at which the parts were last binned on their grid (0: never).
SC_T, SC_DONE, SC_LYINGVER, SC_CUR, SC_BINNED = range(5)
NSC = 5


@njit(cache=True, inline="always")
def decides(c, kind: int) -> bool:
    """Whether the mission makes conflict decision ``kind`` (``CONF_*``, MODEL.md 9): its bit of the
    mask ``c.conflicts`` (the run's switch and the scenario's ``protocol.conflicts``; 0 under a policy
    other than immune)."""
    return ((c.conflicts >> kind) & 1) != 0


@njit(cache=True, inline="always")
def hyp(a: float, b: float) -> float:
    """sqrt(a^2 + b^2) without hypot's overflow care (values here are world-sized): faster."""
    return math.sqrt(a * a + b * b)


@njit(cache=True)
def angle(hx: float, hy: float, dx: float, dy: float) -> float:
    """Angle in [0, pi] between the unit heading (hx, hy) and the direction (dx, dy)."""
    L = math.sqrt(dx * dx + dy * dy)
    if L <= 0.0:
        return 0.0
    c = (hx * dx + hy * dy) / L
    return math.acos(min(1.0, max(-1.0, c)))


@njit(cache=True)
def wrap(a: float) -> float:
    """An angle wrapped into [-pi, pi] (radians)."""
    while a > math.pi:
        a -= 2.0 * math.pi
    while a < -math.pi:
        a += 2.0 * math.pi
    return a


@njit(cache=True, inline="always")
def put(row: np.ndarray, kind: int, sub: int, sender: int, part: int, cost: float, cap: float, rnd: int, x: float, y: float) -> None:
    """Fill one message record (columns M_KIND .. M_Y)."""
    row[M_KIND] = kind
    row[M_SUB] = sub
    row[M_FROM] = sender
    row[M_PART] = part
    row[M_COST] = cost
    row[M_CAP] = cap
    row[M_ROUND] = rnd
    row[M_X] = x
    row[M_Y] = y


@njit(cache=True, error_model="numpy", inline="always")
def post(nb: int, kind: int, sub: int, sender: int, part: int, cost: float, cap: float, rnd: int, c, cm, count: np.ndarray,
         pt) -> bool:
    """Queue a message in buffer ``nb`` and count it by kind (a call, a bid or a claim); when the buffer
    is full, count an overflow instead. The message carries where the part is now (the sender is at
    it, or sees it). Returns whether the message was queued. Under the oracle nothing is sent: it
    knows everything (MODEL.md 15); nor by a robot whose transmitter is down (a ``mute`` fault)."""
    return post_at(nb, kind, sub, sender, part, cost, cap, rnd, (pt.px[part], pt.py[part]), c, cm, count)


@njit(cache=True, error_model="numpy", inline="always")
def post_call(nb: int, sub: int, r: int, j: int, need: float, t: int, c, rb, pt, cm, count: np.ndarray) -> bool:
    """Robot ``r`` calls for part ``j`` (a call of kind ``sub``, for capacity ``need``): :func:`post`
    of a call, which carries the part's priority as ``r`` knows it (MODEL.md 14)."""
    return post(nb, MSG_CALL, sub, r, j, prio(r, j, c, rb, pt), need, t, c, cm, count, pt)


@njit(cache=True, error_model="numpy", inline="always")
def post_at(nb: int, kind: int, sub: int, sender: int, part: int, cost: float, cap: float, rnd: int, at: tuple[float, float], c,
            cm, count: np.ndarray) -> bool:
    """:func:`post`, the part said to be at ``at`` (x, y: where the sender believes it is)."""
    x, y = at
    if c.quiet or cm.silent[sender]:
        return False  # a policy that sends nothing (the oracle) needs no messages; a mute robot's transmitter is down
    sent = cm.nmsg[nb] < c.MCAP
    if sent:
        room(cm, cm.nmsg[nb] + 1, c.MCAP)
        put(cm.msg[nb, cm.nmsg[nb]], kind, sub, sender, part, cost, cap, rnd, x, y)
        cm.nmsg[nb] += 1
        sent_as(kind, count)
    else:
        count[C_OVERFLOW] += 1
    return sent


@njit(cache=True, error_model="numpy")
def room(cm, n: int, cap: int) -> None:
    """Make the message buffers hold at least ``n`` records each (at most ``cap``, the mission's
    ``MCAP``): they start at the room a step needs without own knowledge and double, their records
    kept, when a step needs more (with own knowledge a step may tell of every obstacle, MCAP grows
    as robots times obstacles, and is seldom near full)."""
    have = cm.msg.shape[1]
    if n <= have:
        return
    rows = min(cap, max(n, 2 * have))
    msg = np.zeros((2, rows, cm.msg.shape[2]), dtype=np.float64)
    msg[:, :have] = cm.msg
    rec = np.zeros((2, rows, cm.rec.shape[2]), dtype=np.uint64)
    rec[:, :have] = cm.rec
    cm.msg = msg
    cm.rec = rec


@njit(cache=True, error_model="numpy", inline="always")
def sent_as(kind: int, count: np.ndarray) -> None:
    """Count one message queued, by kind, and its bytes."""
    count[MSG_COUNTER[kind]] += 1
    count[C_BYTES] += MSG_BYTES[kind]


@njit(cache=True, error_model="numpy", inline="always")
def detach(r: int, j: int, c, pt) -> None:
    """Robot ``r`` lets go of part ``j``: its capacity leaves the part (all of it with the last robot)."""
    pt.att_cap[j] -= c.rcapy[r]
    pt.att_n[j] -= 1
    if pt.att_n[j] == 0:
        pt.att_cap[j] = 0.0


@njit(cache=True, error_model="numpy", inline="always")
def remember(r: int, j: int, x: float, y: float, rb) -> None:
    """Robot ``r`` keeps part ``j`` in mind as free, believed at (x, y) (where it saw it, or a call
    said it was), to go for it when free itself (MODEL.md 14)."""
    rb.heard_free[r, j] = True
    rb.heard_bits[r, j >> 6] |= np.uint64(1) << np.uint64(j & 63)
    rb.heard_any[r] = True
    rb.mem_x[r, j] = x
    rb.mem_y[r, j] = y


@njit(cache=True, error_model="numpy")
def announce_free(r: int, j: int, nb: int, t: int, c, rb, pt, cm, sc: np.ndarray, count: np.ndarray, log) -> None:
    """Robot ``r`` has let go of part ``j``: if nobody holds it now (and it is not delivered) it lies
    where it is, and ``r`` announces it as free (a drop call, into buffer ``nb``)."""
    if pt.att_n[j] == 0 and pt.status[j] != DELIVERED:
        if pt.status[j] == MOVING:
            pt.status[j] = LYING
            sc[SC_LYINGVER] += 1
        if post_call(nb, CALL_DROP, r, j, c.pw[j], t, c, rb, pt, cm, count) and log.on:
            event(log, t, EV_CALL, r, j, float(CALL_DROP), c.pw[j])


@njit(cache=True, inline="always")
def map_of(r: int, c) -> int:
    """The debris map robot ``r`` acts on (MODEL.md 14): its own with ``knowledge: own``, else the team's (0)."""
    return r if c.own else 0


@njit(cache=True, inline="always")
def field_row(r: int, fi: int, c) -> int:
    """The distance-field row robot ``r`` (or the part it leads) steers by toward field ``fi`` of the
    team's map (a part, or the goal): its own row with ``knowledge: own``."""
    return r if c.own else fi


@njit(cache=True, inline="always")
def gone(r: int, j: int, c, rb, pt) -> bool:
    """Whether robot ``r`` knows part ``j`` delivered: by its own view with ``knowledge: own``
    (announcements heard, the goal seen, its own deliveries), else the truth."""
    return not rb.vrem[r, j] if c.own else pt.status[j] == DELIVERED


@njit(cache=True, inline="always")
def prio(r: int, j: int, c, rb, pt) -> float:
    """Part ``j``'s priority as robot ``r`` knows it (its own view by equation 1 with ``knowledge: own``)."""
    return rb.vprio[r, j] if c.own else pt.prio[j]


@njit(cache=True, error_model="numpy")
def learn_delivery(r: int, j: int, c, rb) -> None:
    """Robot ``r`` learns that part ``j`` is delivered (``knowledge: own``): its own view of the
    priorities flows by equation 1, in the order it learns of the deliveries."""
    if rb.vrem[r, j]:
        deliver_node(rb.vprio[r], rb.vrem[r], c.ptr, c.aidx, j)
        rb.ndlv[r] += 1


@njit(cache=True, inline="always")
def see_part(r: int, j: int, c, rb, pt) -> None:
    """Robot ``r`` sees part ``j``: with ``knowledge: own``, a part it sees delivered it knows delivered."""
    if c.own and pt.status[j] == DELIVERED:
        learn_delivery(r, j, c, rb)


@njit(cache=True, error_model="numpy", inline="always")
def go_for(r: int, j: int, state: int, t: int, x: float, y: float, rb) -> None:
    """Robot ``r`` heads for part ``j`` in ``state`` (approach or help), believed at (x, y) (where it
    saw it, or where a call said it was), its progress toward it reset."""
    rb.state[r] = state
    rb.target[r] = j
    rb.aim_x[r] = x
    rb.aim_y[r] = y
    rb.best_d[r] = np.inf
    rb.best_t[r] = t
    rb.heard_free[r, j] = False


@njit(cache=True)
def grown(buf: np.ndarray) -> np.ndarray:
    """A copy of ``buf`` (rows, columns) twice as long: a log's buffer that is full. (The caller
    stores it only when it grew: a helper that handed back the field's own array, read through a
    borrowed handle, for the caller to store again, left the buffer freed; seen, not explained.)"""
    bigger = np.empty((buf.shape[0] * 2, buf.shape[1]))
    bigger[: buf.shape[0]] = buf
    return bigger


@njit(cache=True)
def event(log, step: int, kind: int, a: int, b: int, v1: float, v2: float) -> None:
    """Append an event (step, kind, robot, part, value, value2) to the mission's log, growing its buffer when full.

    Args:
        log: The mission's :class:`~rescuebots.engine.state.Log`; called only when ``log.on``.
    """
    n = log.n
    ev = log.ev
    if n >= ev.shape[0]:
        ev = grown(ev)
        log.ev = ev
    ev[n, 0] = step
    ev[n, 1] = kind
    ev[n, 2] = a
    ev[n, 3] = b
    ev[n, 4] = v1
    ev[n, 5] = v2
    log.n = n + 1
