"""What a replay shows, as plain data: the site, the bodies, sampled frames of a trace, and what the
trace tells about the mission beyond them (each robot's states over time, who heard which message,
which parts each robot knows of, why a failed mission failed).

Shared by the animated replays (:mod:`.replay`) and the HTML viewer (:mod:`.viewer`), so both
show the same thing. Everything here is derived from a :class:`~rescuebots.engine.api.Trace` and
the scenario; nothing reads the engine's internal state.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import MissionResult, Trace
from rescuebots.model.scenario import Scenario

#: Colours of the robot states (search, approach, help, wait, push, failed).
STATE_COLOURS = ("#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#d62728", "#7f7f7f")
#: Events drawn as messages of their step (the GIF's words and rings).
MESSAGE_EVENTS = (K.EV_CALL, K.EV_BID, K.EV_CLAIM)
#: Decimals kept of positions (units) and headings (radians) in a frame, and of priorities.
POS_DECIMALS, PRIORITY_DECIMALS = 2, 4
#: Why a robot left its part (``leave`` events' ``reason``) that counts as giving up on the timeline.
GIVE_UPS = ("gave up", "out of patience")


def sample_steps(steps: int, max_frames: int) -> np.ndarray:
    """Steps to draw: all of 0..steps when they fit, else evenly spaced ones, the last included.

    Args:
        steps: The mission's last step.
        max_frames: Frames at most.

    Returns:
        int64 (n,), ascending, starting at 0 and ending at ``steps``.
    """
    if steps + 1 <= max_frames:
        return np.arange(steps + 1)
    return np.unique(np.round(np.linspace(0, steps, max_frames)).astype(int))


def message_events(allocator: str) -> tuple[int, ...]:
    """The event kinds that are messages sent under the allocation policy ``allocator``.

    A call is always a message. A bid is one under the immune protocol and the auction (under CBBA
    a ``bid`` event is a robot's own bundle choice; its entries go out unlogged). A claim is one
    under the immune protocol only (elsewhere a ``claim`` event is a robot's decision to go, after
    an award, a matching or a consensus).
    """
    kinds = [K.EV_CALL]
    if allocator in ("immune", "auction"):
        kinds.append(K.EV_BID)
    if allocator == "immune":
        kinds.append(K.EV_CLAIM)
    return tuple(kinds)


#: The message kind (``MSG_*``) of each message event kind, as ``lost`` events name it.
_MSG_OF_EVENT = {K.EV_CALL: K.MSG_CALL, K.EV_BID: K.MSG_BID, K.EV_CLAIM: K.MSG_CLAIM}


def _silent(tr: Trace, s: Scenario) -> np.ndarray:
    """Which robots' transmitters are down at each step (a ``mute`` fault), bool (steps + 1, R)."""
    T, R = tr.robots.shape[:2]
    out = np.zeros((T, R), dtype=bool)
    if s.faults.kind != "mute":
        return out
    for step, kind, r, *_ in tr.events:
        if int(kind) == K.EV_FAIL:
            out[int(step):, int(r)] = True
        elif int(kind) == K.EV_RECOVER:
            out[int(step):, int(r)] = False
    return out


def _components(x: np.ndarray, y: np.ndarray, working: np.ndarray, silent: np.ndarray, crange: float) -> np.ndarray:
    """Each robot's relay component, as the engine finds it (breadth first from the lowest id; a mute
    robot joins the first component that reaches it, as a leaf; one nobody reaches is alone).

    Args:
        x, y: float64 (R,), the robots' positions (units).
        working: bool (R,), not failed.
        silent: bool (R,), transmitter down.
        crange: The communication range (units).

    Returns:
        int64 (R,): each robot's component (the id of the robot it was reached from); -1 failed.
    """
    R = x.shape[0]
    comp = np.full(R, -1, dtype=np.int64)
    for r0 in range(R):
        if comp[r0] >= 0 or not working[r0] or silent[r0]:
            continue
        comp[r0] = r0
        queue = [r0]
        while queue:
            q = queue.pop(0)
            for r in range(R):
                if comp[r] < 0 and working[r] and math.sqrt((x[r] - x[q]) * (x[r] - x[q]) + (y[r] - y[q]) * (y[r] - y[q])) <= crange:
                    comp[r] = r0
                    if not silent[r]:
                        queue.append(r)
    for r in range(R):
        if comp[r] < 0 and working[r]:
            comp[r] = r
    return comp


def addressed(tr: Trace, s: Scenario, step: int, sender: int, silent: np.ndarray | None = None) -> list[int]:
    """The robots a message sent by ``sender`` at ``step`` reaches before loss, as the engine
    addresses it (MODEL.md 6: every working robot; within ``communication.range``; with ``relay``,
    every one connected to the sender through robots within range), from the positions and states
    the trace records for that step (the engine addresses a step's messages after everyone moved).

    Args:
        tr: The trace.
        s: The scenario.
        step: The step the message was sent in.
        sender: The sender's index.
        silent: bool (steps + 1, R), mute transmitters (:func:`_silent`; computed when None).

    Returns:
        The recipients' indices, ascending.
    """
    rob = tr.robots[step]
    working = rob[:, 3] != K.FAILED
    R = rob.shape[0]
    crange = s.communication.range
    if crange is None:
        return [r for r in range(R) if r != sender and working[r]]
    x, y = rob[:, 0], rob[:, 1]
    if s.communication.relay:
        sil = (_silent(tr, s) if silent is None else silent)[step]
        comp = _components(x, y, working, sil, float(crange))
        return [r for r in range(R) if r != sender and comp[r] == comp[sender] and comp[r] >= 0]
    return [r for r in range(R) if r != sender and working[r]
            and math.sqrt((x[r] - x[sender]) * (x[r] - x[sender]) + (y[r] - y[sender]) * (y[r] - y[sender])) <= crange]


def hearing(tr: Trace, s: Scenario, allocator: str) -> tuple[dict[int, list[int]], dict[int, list[int]]]:
    """Who each message the trace records reached, and who heard it.

    A message sent at step ``t`` is addressed then (:func:`addressed`), each recipient may lose it
    (a ``lost`` event of step ``t`` names recipient, sender, part and kind), and it is heard at the
    start of step ``t + 1`` by every recipient that has not failed (stopped) by then; a message of
    the mission's last step is heard by nobody.

    Args:
        tr: The trace.
        s: The scenario.
        allocator: The allocation policy (which events are messages: :func:`message_events`).

    Returns:
        ``(addressed, heard)``: by event index (of ``tr.events``), the recipients before loss and
        those that heard the message, as robot indices.
    """
    ev = tr.events
    kinds = message_events(allocator)
    silent = _silent(tr, s) if s.communication.relay else None
    lost: dict[tuple[int, int, int, int, int], int] = {}
    stopped: set[tuple[int, int]] = set()
    for step, kind, r, j, v1, v2 in ev:
        if int(kind) == K.EV_LOST:
            key = (int(step), int(r), int(j), int(v1), int(v2))
            lost[key] = lost.get(key, 0) + 1
        elif int(kind) == K.EV_FAIL and s.faults.kind == "stop":
            stopped.add((int(step), int(r)))
    last = tr.robots.shape[0] - 1
    to: dict[int, list[int]] = {}
    heard: dict[int, list[int]] = {}
    for i, (step, kind, r, j, _v1, _v2) in enumerate(ev):
        k = int(kind)
        if k not in kinds or r < 0:
            continue
        t, sender, part = int(step), int(r), int(j)
        rec = addressed(tr, s, t, sender, silent)
        to[i] = rec
        got = []
        for q in rec:
            key = (t, q, part, sender, _MSG_OF_EVENT[k])
            if lost.get(key, 0) > 0:
                lost[key] -= 1
                continue
            if t < last and (t + 1, q) not in stopped:
                got.append(q)
        heard[i] = got
    return to, heard


def knowledge(tr: Trace, s: Scenario, heard: dict[int, list[int]]) -> list[list[list[Any]]]:
    """Which parts each robot knows of, and since when.

    A robot knows of a part from the step it found it (a ``found`` event), heard a message about it
    (a call, bid or claim: ``heard``, from :func:`hearing`; heard the step after it was sent), went
    for it (its target in the trace) or first kept it in mind (its first belief of the part in
    ``tr.beliefs``: a busy robot noting a part it passes, a searching robot's second choices, a
    claim that says the part is taken), whichever came first.

    Args:
        tr: The trace.
        s: The scenario.
        heard: By event index, the robots that heard that message.

    Returns:
        By robot, ``[part, step, how, event]`` rows in order of step: the part's index, the step
        since which the robot knows of it, ``found``, ``heard``, ``went for`` or ``in mind``, and the
        event's index (-1 for ``went for`` and ``in mind``).
    """
    R, P = tr.robots.shape[1], tr.parts.shape[1]
    first: list[dict[int, list[Any]]] = [{} for _ in range(R)]

    def note(r: int, j: int, step: int, how: str, i: int) -> None:
        if j < 0 or j >= P:
            return
        old = first[r].get(j)
        if old is None or step < old[1]:
            first[r][j] = [j, step, how, i]

    for i, (step, kind, r, j, _v1, _v2) in enumerate(tr.events):
        if int(kind) == K.EV_FOUND and r >= 0:
            note(int(r), int(j), int(step), "found", i)
    for i, who in heard.items():
        step, j = int(tr.events[i, 0]), int(tr.events[i, 3])
        for q in who:
            note(q, j, step + 1, "heard", i)
    targets = tr.robots[:, :, 4].astype(np.int64)
    for r in range(R):
        col = targets[:, r]
        for j in np.unique(col[col >= 0]):
            note(r, int(j), int(np.argmax(col == j)), "went for", -1)
    for step, r, j, code, *_ in tr.beliefs:
        if int(code) != K.KNOW_NAMES.index("nothing"):
            note(int(r), int(j), int(step), "in mind", -1)
    return [sorted(f.values(), key=lambda row: (row[1], row[0])) for f in first]


def beliefs(tr: Trace) -> list[list[list[float]]]:
    """What each robot believed of each part, as the changes the trace records.

    Returns:
        By robot, ``[step, part, code, x, y, priority]`` rows in order of step (``code`` an index of
        :data:`~rescuebots.engine.kernel.KNOW_NAMES`; where it believes the part lies, 0, 0 when it
        has no place in mind; the priority it believes, -1 for the team's, the truth): from ``step``
        on, until its next row for that part, that is what the robot believes.
    """
    R = tr.robots.shape[1]
    out: list[list[list[float]]] = [[] for _ in range(R)]
    d = POS_DECIMALS
    for step, r, j, code, x, y, pr in tr.beliefs:
        out[int(r)].append([int(step), int(j), int(code), _round(x, d), _round(y, d), _round(pr, PRIORITY_DECIMALS)])
    return out


def mute_runs(tr: Trace, s: Scenario) -> list[list[int]]:
    """The steps each robot's transmitter is down (a ``mute`` fault), as ``[from, to]`` step
    ranges (``to`` excluded), by robot: what a viewer needs to address messages as the engine does."""
    sil = _silent(tr, s)
    out: list[list[int]] = []
    for r in range(sil.shape[1]):
        col = np.concatenate([[False], sil[:, r], [False]]).astype(np.int8)
        d = np.diff(col)
        out.append([int(v) for pair in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)) for v in pair])
    return out


def involved(tr: Trace, s: Scenario) -> list[int]:
    """The robots a failed mission's end involves: at the last step, those waiting at, pushing or
    heading for a part not delivered (a deadlock's waiters first), as robot indices."""
    last = tr.robots[-1]
    left = tr.parts[-1, :, 2] != K.DELIVERED
    st, tg = last[:, 3].astype(np.int64), last[:, 4].astype(np.int64)
    rows = [r for r in range(len(s.robots)) if st[r] not in (K.SEARCH, K.FAILED) and 0 <= tg[r] < left.size and left[tg[r]]]
    return sorted(rows, key=lambda r: (st[r] != K.WAIT, r))


def state_runs(tr: Trace) -> list[list[int]]:
    """Each robot's state over every step of the trace, run-length coded.

    Returns:
        By robot, a flat list ``[step0, state0, step1, state1, ...]``: from ``step_k`` on (until the
        next run's step) the robot is in state ``state_k`` (an index of ``STATE_NAMES``).
    """
    states = tr.robots[:, :, 3].astype(np.int64)
    out = []
    for r in range(states.shape[1]):
        col = states[:, r]
        at = np.concatenate([[0], np.flatnonzero(np.diff(col)) + 1])
        out.append([int(v) for pair in zip(at, col[at]) for v in pair])
    return out


def deadlocked_since(tr: Trace, s: Scenario) -> int | None:
    """The first step from which the team stays deadlocked to the end, by the engine's test at the
    step limit (:mod:`rescuebots.engine.phases.outcome`): some robots wait at parts, and every
    working robot able to help at any of them (it has the part's capability) waits too.

    Returns:
        The step, or None if the last step is no deadlock.
    """
    caps = sorted({p.capability for p in s.parts})
    has = np.array([[c in r.capabilities for c in caps] for r in s.robots], dtype=bool)  # (R, C)
    need = np.array([caps.index(p.capability) for p in s.parts], dtype=np.int64)  # (P,)
    st = tr.robots[:, :, 3].astype(np.int64)
    tg = tr.robots[:, :, 4].astype(np.int64)
    waiting = st == K.WAIT
    waited = np.zeros((st.shape[0], len(caps)), dtype=bool)  # (T, C): some robot waits at a part needing c
    for r in range(st.shape[1]):
        w = waiting[:, r] & (tg[:, r] >= 0)
        waited[np.flatnonzero(w), need[tg[w, r]]] = True
    free = (st != K.FAILED) & ~waiting  # (T, R)
    helpers = (free.astype(np.int64) @ has.astype(np.int64)) > 0  # (T, C): some free robot could help at c
    stuck = waited.any(axis=1) & ~(waited & helpers).any(axis=1)
    if not stuck[-1]:
        return None
    ok = np.flatnonzero(~stuck)
    return int(ok[-1] + 1) if ok.size else 0


def failure_info(result: MissionResult, s: Scenario, events: list[dict[str, Any]]) -> dict[str, Any] | None:
    """Why a failed mission failed, in words and steps (None if it completed).

    Returns:
        ``{"cause", "step", "since", "text", "parts", "robots"}``: the cause
        (:func:`rescuebots.engine.api.failure_cause`), the step it is marked at (the last), the step
        from which it held (a deadlock's start, else None), one line saying it, the ids of the parts
        not delivered and the robots involved (:func:`involved`, indices).
    """
    cause = result.failure
    if cause is None:
        return None
    left = [p for p, d in result.delivered.items() if d is None]
    since = None
    if cause == "deadlock" and result.trace is not None:
        since = deadlocked_since(result.trace, s)
        text = "deadlock: every robot able to help waits at a part" + (f", from step {since} on" if since is not None else "")
    elif cause == "lost in the search":
        mentioned = {e.get("part") for e in events}
        never = [p for p in left if p not in mentioned]
        n = result.counters["parts_never_found"]
        text = (f"lost in the search: {n} part{'s' if n != 1 else ''} never sensed by any robot"
                + (f" (no event names {', '.join(never)})" if never else ""))
    else:
        text = f"{cause}: parts found but not brought in by the step limit {s.limits.step_limit}"
    who = involved(result.trace, s) if result.trace is not None else []
    names = ", ".join(s.robots[r].id for r in who)
    return {"cause": cause, "step": result.steps, "since": since, "text": f"failed ({text}); not delivered: {', '.join(left)}"
            + (f"; robots at them at the end: {names}" if who else "; no robot at them at the end"), "parts": left, "robots": who}


def divergence(a: Trace, b: Trace) -> int | None:
    """The first step at which two traced missions of one scenario differ: some robot's position
    or state (or one mission has ended and the other goes on).

    Returns:
        The step, or None if the two are the same mission.
    """
    n = min(a.robots.shape[0], b.robots.shape[0])
    cols = [0, 1, 3]
    diff = np.flatnonzero(np.any(a.robots[:n][:, :, cols] != b.robots[:n][:, :, cols], axis=(1, 2)))
    if diff.size:
        return int(diff[0])
    return None if a.robots.shape[0] == b.robots.shape[0] else n


def _round(v: float, d: int) -> float:
    """``v`` as a Python float rounded to ``d`` decimals (compact JSON)."""
    return round(float(v), d)


def scene(result: MissionResult, s: Scenario, max_frames: int, *, steps: np.ndarray | None = None,
          label: str | None = None) -> dict[str, Any]:
    """The site, bodies and sampled frames of a traced mission, and what the trace tells about it,
    as JSON-ready data.

    Args:
        result: A mission run with ``trace=True``.
        s: Its scenario (as run: after any regime).
        max_frames: Frames at most (ignored when ``steps`` is given).
        steps: The steps to draw, ascending (a comparison draws both missions at the same steps);
            clipped to the mission's last step, which is always drawn.
        label: What this mission is, for a comparison's header (e.g. ``allocator=greedy``).

    Returns:
        A dict: the site (``world``, ``goal``, ``obstacles``, ``dynamic_radius``), the bodies
        (``robots``, ``parts``, ``edges`` as part index pairs), the communication settings
        (``comm``), ``frames`` (each: ``step``; ``robots`` [x, y, heading, state, target] per robot;
        ``parts`` [x, y, status, priority] per part; ``dynamic`` [x, y]; ``delivered``; ``events``,
        the indices of the events since the previous frame), ``events`` (records; a message's also
        ``to`` and ``heard_by``, robot indices), ``state_runs`` (:func:`state_runs`), ``knows``
        (:func:`knowledge`), ``mute_runs`` (:func:`mute_runs`), ``beliefs`` (:func:`beliefs`) with ``belief_names``, ``map_known`` (by
        debris map, the team's or each robot's own, the step it learnt each obstacle, -1 never; in
        the order of ``obstacles``), ``priority_max`` (the top of the colour scale: the highest priority
        any part reaches) and ``failure`` (:func:`failure_info`).
    """
    tr = result.trace
    if tr is None:
        raise ValueError("the mission was run without trace=True")
    if steps is None:
        frames = sample_steps(result.steps, max_frames)
    else:
        frames = np.unique(np.append(np.minimum(np.asarray(steps, dtype=np.int64), result.steps), result.steps))
    events = tr.event_records(s)
    to, heard = hearing(tr, s, result.allocator)
    for i, e in enumerate(events):
        if i in to:
            e["to"], e["heard_by"] = to[i], heard[i]
    ev_steps = np.array([e["step"] for e in events], dtype=np.int64)
    out_frames = []
    prev = -1
    d, dp = POS_DECIMALS, PRIORITY_DECIMALS
    for t in frames:
        lo, hi = np.searchsorted(ev_steps, prev, side="right"), np.searchsorted(ev_steps, t, side="right")
        out_frames.append({
            "step": int(t),
            "robots": [[_round(v[0], d), _round(v[1], d), _round(v[2], d), int(v[3]), int(v[4])] for v in tr.robots[t]],
            "parts": [[_round(v[0], d), _round(v[1], d), int(v[2]), _round(v[3], dp)] for v in tr.parts[t]],
            "dynamic": [[_round(v[0], d), _round(v[1], d)] for v in tr.dynamic[t]],
            "delivered": int(np.sum(tr.parts[t, :, 2] == K.DELIVERED)),
            "events": [int(i) for i in range(lo, hi)],
        })
        prev = t
    obstacles = []
    for o in s.obstacles:
        obstacles.append({"id": o.id, "shape": "circle", "x": o.position[0], "y": o.position[1], "r": o.radius} if o.shape == "circle"
                         else {"id": o.id, "shape": "rect", "x0": o.min[0], "y0": o.min[1], "x1": o.max[0], "y1": o.max[1]})
    index = {p.id: j for j, p in enumerate(s.parts)}
    live = tr.parts[:, :, 3][tr.parts[:, :, 2] != K.DELIVERED]
    pmax = max(float(s.priority), float(live.max()) if live.size else 0.0)
    c = s.communication
    return {
        "scenario": s.name, "label": label or "", "seed": result.seed, "trial": result.trial, "conflicts": result.conflicts,
        "allocator": result.allocator, "steps": result.steps, "score": result.score, "completed": result.completed,
        "step_limit": s.limits.step_limit,
        "world": [s.world.width, s.world.height], "goal": [s.goal.position[0], s.goal.position[1], s.goal.radius],
        "obstacles": obstacles, "dynamic_radius": [o.radius for o in s.dynamic_obstacles],
        "dynamic": [{"id": o.id, "motion": o.motion, "speed": o.speed} for o in s.dynamic_obstacles],
        "robots": [{"id": r.id, "radius": r.radius, "capacity": r.capacity, "capabilities": r.capabilities, "speed": r.speed,
                    "detection_range": r.detection_range} for r in s.robots],
        "parts": [{"id": p.id, "radius": p.radius, "weight": p.weight, "effort": p.effort, "capability": p.capability} for p in s.parts],
        "edges": [[index[a], index[b]] for a, b in s.edges],
        "comm": {"range": c.range, "relay": c.relay, "loss": c.loss, "knowledge": c.knowledge},
        "mute_runs": mute_runs(tr, s),
        "states": list(K.STATE_NAMES), "state_colours": list(STATE_COLOURS), "initial_priority": s.priority, "priority_max": round(pmax, 4),
        "events": events, "frames": out_frames, "state_runs": state_runs(tr), "knows": knowledge(tr, s, heard),
        "beliefs": beliefs(tr), "belief_names": list(K.KNOW_NAMES), "map_known": [[int(v) for v in row] for row in tr.map_known],
        "failure": failure_info(result, s, events), "counters": result.counters,
    }
