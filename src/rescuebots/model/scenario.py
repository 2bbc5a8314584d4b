"""The scenario format: world, goal, obstacles, robots, parts, task graph, communication, limits.

A scenario is everything one mission needs (MODEL.md sections 2 to 6 and 11). It is a strict,
validated pydantic model: unknown keys, NaN or infinite numbers, wrong types, duplicate ids, edges
to unknown parts, robots or parts outside the world or inside a static obstacle, bodies (robots
and parts) that overlap at the start, a goal too small to hold the largest part, a penalty below
the step limit, a body that cannot reach the goal, a part whose capability no robot has and a part
heavier than all capable robots together are all refused with a
:class:`~rescuebots.errors.RescueError` naming the field path.

Units: lengths in world units, time in steps, angles in radians (heading 0 points along +x,
counter-clockwise positive), speeds in units per step, turn rates in radians per step.

Defaults that are ours (the paper is silent), each documented on its field:

* world 100 x 100, goal radius 6;
* robot speed 1.0, turn rate 0.5 rad/step, radius 0.5, detection range 10, operating cost equal to
  the number of capabilities (the paper: more capabilities cost more to operate);
* part radius 1.0, weight 1.0, effort 1.0;
* communication loss 0.01 (the paper's 1%), no range limit, no relay;
* step limit 5000 and penalty 50000 (the paper's), difficulty threshold 0.5;
* protocol constants (``protocol``): re-call interval, aid interval, patience of a waiting robot
  (300 steps; ``None`` for the paper's wait without end), grid cell of the navigation map, cell of
  the exploration map, and the conflict decisions busy robots make (``protocol.conflicts``: a list
  of :data:`CONFLICT_DECISIONS`, all three by default; MODEL.md 9).

The conflict decisions a mission makes are the scenario's ``protocol.conflicts`` intersected with
the run's switch (``conflicts=`` of :func:`rescuebots.engine.api.run_mission` and the rest: True
for all three, False for none, or a list of names; :func:`conflict_mask`): ``conflicts=True`` on a
scenario that lists only ``in-bound`` makes the in-bound decision alone.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Annotated, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from rescuebots.errors import RescueError

Vec2 = Annotated[list[float], Field(min_length=2, max_length=2)]
Ident = Annotated[str, Field(pattern=r"^[A-Za-z0-9_.:-]{1,64}$")]
Capability = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_-]{0,31}$")]

#: The conflict decisions of a busy robot (MODEL.md 9), in the engine's order: decision ``k`` is bit
#: ``1 << k`` of the engine's mask (``CONF_*`` of :mod:`rescuebots.engine.phases.common`).
CONFLICT_DECISIONS: tuple[str, ...] = ("in-process", "in-bound", "aiding")
#: The mask of every decision (the switch ``True``).
ALL_CONFLICTS = (1 << len(CONFLICT_DECISIONS)) - 1
ConflictDecision = Literal[CONFLICT_DECISIONS]  # the same names, for validation and the schema


def conflict_mask(conflicts: object) -> int:
    """The engine's bit mask of a conflict switch: True (all of :data:`CONFLICT_DECISIONS`, mask 7),
    False (none, 0), or an iterable of decision names (in-process 1, in-bound 2, aiding 4; a name
    given twice counts once).

    Raises:
        RescueError: naming the field ``conflicts`` and the allowed names, for an unknown name or a
            value that is neither a switch nor a list of names.
    """
    if isinstance(conflicts, (bool, np.bool_)):
        return ALL_CONFLICTS if conflicts else 0
    allowed = ", ".join(CONFLICT_DECISIONS)
    if isinstance(conflicts, (str, bytes)) or not isinstance(conflicts, Iterable):
        raise RescueError(f"must be True or False, or a list of decision names ({allowed}), got {conflicts!r}", field="conflicts")
    mask = 0
    for name in conflicts:
        if not isinstance(name, str) or name not in CONFLICT_DECISIONS:
            raise RescueError(f"unknown decision {name!r}: the decisions are {allowed}", field="conflicts")
        mask |= 1 << CONFLICT_DECISIONS.index(name)
    return mask


def conflict_label(mask: int) -> bool | list[str]:
    """How results record a switch: True for all decisions, False for none (as before the decisions
    were split: nothing stored changes), else the list of the decisions on, in :data:`CONFLICT_DECISIONS` order."""
    mask = int(mask)
    if mask == ALL_CONFLICTS:
        return True
    if mask == 0:
        return False
    return [n for k, n in enumerate(CONFLICT_DECISIONS) if (mask >> k) & 1]


#: Default of ``protocol.wait_patience`` (steps): three calls at the default re-call interval.
WAIT_PATIENCE = 300
#: Robots per mission at most (message recipients are bitsets of any length; memory grows with robots x parts).
MAX_ROBOTS = 1000
#: Parts, static obstacles and moving obstacles per mission at most.
MAX_PARTS, MAX_OBSTACLES, MAX_DYNAMIC = 5000, 2000, 1000
#: Distinct capabilities in one mission (and in one suite) at most (the engine keeps them as bits).
MAX_CAPABILITIES = 62
#: Cells of the navigation grid at most, and cells times (parts + 1): the engine keeps a distance
#: field per part and one for the goal (4 bytes a cell), so this caps its memory (256 MiB a thread).
MAX_NAV_CELLS, MAX_FIELD_CELLS = 4_000_000, 1 << 26


def field_rows(robots: int, parts: int, knowledge: str) -> int:
    """Distance fields the engine keeps: one per part and one for the goal; with ``knowledge: own``
    also one per robot (each robot steers on its own map), whichever is more."""
    return max(parts + 1, robots) if knowledge == "own" else parts + 1


#: Cells of the exploration map at most (each robot keeps its own).
MAX_EXPLORE_CELLS = 1_000_000
#: Largest step count, interval or penalty: sums over many missions stay exact in 64 bits.
MAX_STEPS_VALUE = 10**9
#: Largest length in the world (units): the world is at most 10000 a side.
MAX_LENGTH = 20_000.0
#: Largest weight, capacity, effort, operating cost or priority.
MAX_AMOUNT = 1e6


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, validate_default=True)


class World(_Strict):
    """The site: an axis-aligned rectangle ``[0, width] x [0, height]``."""

    width: float = Field(100.0, gt=0, le=10000, description="Width of the site (units).")
    height: float = Field(100.0, gt=0, le=10000, description="Height of the site (units).")
    robot_collisions: bool = Field(True, description=(
        "Robots and pushed parts are bodies that other robots do not pass through (the paper: robots transporting parts "
        "become obstacles themselves); false lets robots pass through one another, an idealised run (ours)."))


class Goal(_Strict):
    """The assembly area: a circle. A part is delivered when its centre is inside it.

    Its radius is at least the largest part's (checked with the parts, :class:`Scenario`): a
    delivered part lies inside the assembly area (MODEL.md 2), and a goal narrower than a part
    would ask the engine to steer the part's centre into a circle smaller than the part itself.
    """

    position: Vec2 = Field(description="Centre [x, y] (units).")
    radius: float = Field(6.0, gt=0, le=MAX_LENGTH, description="Radius (units).")


class CircleObstacle(_Strict):
    """A static circular piece of debris."""

    id: Ident
    shape: Literal["circle"]
    position: Vec2 = Field(description="Centre [x, y] (units).")
    radius: float = Field(gt=0, le=MAX_LENGTH, description="Radius (units).")


class RectObstacle(_Strict):
    """A static axis-aligned rectangular piece of debris, from corner ``min`` to corner ``max``."""

    id: Ident
    shape: Literal["rect"]
    min: Vec2 = Field(description="Lower-left corner [x, y] (units).")
    max: Vec2 = Field(description="Upper-right corner [x, y] (units).")

    @model_validator(mode="after")
    def _ordered(self) -> "RectObstacle":
        if not (self.min[0] < self.max[0] and self.min[1] < self.max[1]):
            raise ValueError("min must be below and left of max (min[0] < max[0] and min[1] < max[1])")
        return self


Obstacle = Annotated[Union[CircleObstacle, RectObstacle], Field(discriminator="shape")]


class DynamicObstacle(_Strict):
    """A moving circular obstacle (the paper: the environment has dynamic obstacles).

    ``motion`` is ``bounce`` (a straight line, reflected by the walls, debris, robots and parts) or
    ``random_walk`` (each step the heading changes by a normal draw of deviation ``turn_sd``, then
    the same reflections). Its random draws come from the mission's environment stream.
    """

    id: Ident
    position: Vec2 = Field(description="Centre [x, y] at step 0 (units).")
    radius: float = Field(gt=0, le=MAX_LENGTH, description="Radius (units).")
    speed: float = Field(0.5, ge=0, le=100, description="Speed (units per step).")
    heading: float = Field(0.0, ge=-10, le=10, description="Heading at step 0 (radians).")
    motion: Literal["bounce", "random_walk"] = "bounce"
    turn_sd: float = Field(0.3, ge=0, le=math.pi, description="Random walk: heading noise per step (radians).")


class Robot(_Strict):
    """One robot (the paper, section 4.1: position, angle, velocity, capacity, capability, cost)."""

    id: Ident
    position: Vec2 = Field(description="Start position [x, y] (units).")
    heading: float = Field(0.0, ge=-10, le=10, description="Start heading (radians).")
    speed: float = Field(1.0, gt=0, le=100, description="Maximum speed (units per step).")
    turn_rate: float = Field(0.5, gt=0, le=math.pi, description="Maximum turn per step (radians).")
    radius: float = Field(0.5, gt=0, le=MAX_LENGTH, description="Body radius (units).")
    capabilities: list[Capability] = Field(min_length=1, max_length=MAX_CAPABILITIES, description="Transport types, e.g. push, grip, lift.")
    capacity: float = Field(gt=0, le=MAX_AMOUNT, description="Weight it moves alone at full speed.")
    operating_cost: float | None = Field(
        None, ge=0, le=MAX_AMOUNT, description="Operating cost; default: the number of capabilities (more capabilities cost more)."
    )
    detection_range: float = Field(10.0, ge=0, le=MAX_LENGTH, description="Range within which it senses parts and obstacles (units).")

    @property
    def cost(self) -> float:
        """The operating cost, with its default applied."""
        return float(len(self.capabilities)) if self.operating_cost is None else self.operating_cost


class Part(_Strict):
    """A part lying in the debris, to be brought to the goal."""

    id: Ident
    position: Vec2 = Field(description="Position [x, y] at step 0 (units).")
    radius: float = Field(1.0, gt=0, le=MAX_LENGTH, description="Radius (units).")
    weight: float = Field(1.0, gt=0, le=MAX_AMOUNT, description="Weight; pushers' capacities must add up to it for it to move.")
    effort: float = Field(1.0, gt=0, le=MAX_AMOUNT, description="Effort factor (shape, softness): speed scales with capacity / (weight * effort).")
    capability: Capability = Field(description="The transport type a robot needs to move it.")


class Communication(_Strict):
    """Broadcast messaging (the paper: global, each message lost with probability 1%)."""

    loss: float = Field(0.01, ge=0, le=1, description="Probability that a message misses a given recipient.")
    range: float | None = Field(None, gt=0, le=MAX_LENGTH, description="Ours: a message reaches only robots within this range (None: global).")
    relay: bool = Field(False, description="Ours: with a range, robots in range pass messages on (multi-hop, same step).")
    knowledge: Literal["own", "team"] = Field("own", description=(
        "Ours (MODEL.md 14). own: each robot keeps its own debris map and its own view of the deliveries and priorities, "
        "and learns of the others' only through messages (map updates, delivery announcements) that go through the same "
        "loss and range; team: one pooled map and the true deliveries, the idealised case of what sharing could give."))


class Limits(_Strict):
    """Mission limits and the push-with-difficulty threshold (MODEL.md sections 4 and 10)."""

    step_limit: int = Field(5000, ge=1, le=1_000_000, description="A mission not done by this step scores the penalty.")
    penalty: int = Field(50000, ge=1, le=MAX_STEPS_VALUE, description=(
        "Score of a mission that did not end in time (the paper's 50000); at least step_limit, so that a failed mission "
        "never scores better than a completed one."))
    difficulty_threshold: float = Field(
        0.5, gt=0, le=1, description="A push slower than this fraction of the pusher's own speed is a push with difficulty."
    )


class Protocol(_Strict):
    """Constants of the cooperation protocol and navigation (ours; the paper is silent)."""

    recall_interval: int = Field(100, ge=1, le=MAX_STEPS_VALUE, description="A robot waiting for helpers repeats its call this often (steps).")
    aid_interval: int = Field(50, ge=1, le=MAX_STEPS_VALUE, description="A pusher with difficulty calls for aid at most this often (steps).")
    wait_patience: int | None = Field(WAIT_PATIENCE, ge=1, le=MAX_STEPS_VALUE, description=(
        "A robot that has waited this long at a part without enough helpers leaves it, announces it as free and searches "
        "(steps; each robot's patience is drawn anew for each wait, up to half as long again, so that two robots do not "
        "leave in step). None: the paper's literal protocol, wait for ever repeating the call (MODEL.md 8.4)."))
    inbound_angle: float = Field(math.pi / 4, ge=0, le=math.pi, description=(
        "The in-bound decision weighs a part sensed on a busy robot's way only: within this angle (radians) of its "
        "heading to the goal while it pushes or waits, or to its part while on its way (MODEL.md 9)."))
    bundle_length: int = Field(3, ge=1, le=64, description=(
        "The CBBA allocator's bundle length L: the most tasks a robot plans ahead (ours; MODEL.md 15)."))
    nav_cell: float = Field(2.0, gt=0, le=MAX_LENGTH, description=(
        "Cell size of the navigation grid over sensed debris (units); at most 4,000,000 cells over the world, "
        "and 2**26 cells times the distance fields (parts + 1; with knowledge own, at least one per robot)."))
    explore_cell: float = Field(10.0, gt=0, le=MAX_LENGTH, description=(
        "Cell size of the team's exploration map (units); at most 1,000,000 cells over the world."))
    conflicts: list[ConflictDecision] = Field(default_factory=lambda: list(CONFLICT_DECISIONS), max_length=len(CONFLICT_DECISIONS), description=(
        "The conflict decisions busy robots make in this scenario (MODEL.md 9), each named once: in-process (a call for "
        "another part), in-bound (a part sensed on its way), aiding (a pusher with difficulty calls for aid, and helpers "
        "may leave their part for it). Default all three; [] none. A run's switch (conflicts=True, False or a list) "
        "intersects it: the decisions made are those both name."))

    @field_validator("conflicts")
    @classmethod
    def _conflicts_once(cls, v: list[str]) -> list[str]:
        for k, name in enumerate(v):
            if name in v[:k]:
                raise ValueError(f"lists {name!r} twice; name each decision once (of {', '.join(CONFLICT_DECISIONS)})")
        return v


#: What a failure does (``faults.kind``; the engine numbers them in this order).
FAULT_KINDS: tuple[str, ...] = ("stop", "mute", "halve")


class Faults(_Strict):
    """Ours, optional: robot failures at seeded times (the immune lineage is about fault tolerance).

    Who fails: each robot with probability ``probability``, or exactly ``count`` robots chosen at
    random (set one of the two); each at a step drawn uniformly in ``window``. What a failure is
    (``kind``): ``stop`` (the robot stops, dropping what it pushes, and neither hears nor sends),
    ``mute`` (a partial fault: its transmitter is down; it keeps moving and pushing on what it
    knows and still hears, but sends and relays nothing) or ``halve`` (a partial fault: its carrying
    capacity halves). It lasts ``duration`` steps, or for good when ``duration`` is None.
    """

    probability: float = Field(0.0, ge=0, le=1, description="Each robot fails with this probability (or use count).")
    count: int | None = Field(None, ge=0, le=MAX_ROBOTS, description=(
        "Exactly this many robots fail, chosen at random (at most the team; instead of probability)."))
    kind: Literal["stop", "mute", "halve"] = Field("stop", description=(
        "stop: the robot stops; mute: it sends and relays nothing but keeps working; halve: its capacity halves."))
    window: Annotated[list[Annotated[int, Field(ge=0, le=MAX_STEPS_VALUE)]], Field(min_length=2, max_length=2)] = Field(
        default_factory=lambda: [0, 5000])
    duration: int | None = Field(None, ge=1, le=MAX_STEPS_VALUE)

    @model_validator(mode="after")
    def _window(self) -> "Faults":
        if not (0 <= self.window[0] <= self.window[1]):
            raise ValueError("window must be [first, last] with 0 <= first <= last")
        if self.count is not None and self.probability > 0:
            raise ValueError("set either probability or count, not both")
        return self


class Scenario(_Strict):
    """One mission's setting. See the module docstring for units and defaults."""

    name: Ident
    description: str = Field("", max_length=10_000)
    world: World = Field(default_factory=World)
    goal: Goal
    obstacles: list[Obstacle] = Field(default_factory=list, max_length=MAX_OBSTACLES)
    dynamic_obstacles: list[DynamicObstacle] = Field(default_factory=list, max_length=MAX_DYNAMIC)
    robots: list[Robot] = Field(min_length=1, max_length=MAX_ROBOTS)
    parts: list[Part] = Field(min_length=1, max_length=MAX_PARTS)
    edges: list[Annotated[list[Ident], Field(min_length=2, max_length=2)]] = Field(
        default_factory=list, max_length=100_000, description="Task graph: pairs of part ids that connect."
    )
    priority: float = Field(1.0, gt=0, le=MAX_AMOUNT, description="Initial priority P of every node of the task graph.")
    communication: Communication = Field(default_factory=Communication)
    limits: Limits = Field(default_factory=Limits)
    protocol: Protocol = Field(default_factory=Protocol)
    faults: Faults = Field(default_factory=Faults)

    @model_validator(mode="after")
    def _consistent(self) -> "Scenario":
        from rescuebots.model.geometry import check_scenario_geometry

        if self.limits.penalty < self.limits.step_limit:
            raise _at(("limits", "penalty"), f"penalty {self.limits.penalty} is below step_limit {self.limits.step_limit}: a failed "
                      f"mission would score better than one completed at the limit; make the penalty at least {self.limits.step_limit}")
        widest = max(range(len(self.parts)), key=lambda j: self.parts[j].radius)
        if self.goal.radius < self.parts[widest].radius:
            p = self.parts[widest]
            raise _at(("goal", "radius"), f"goal radius {self.goal.radius:g} is smaller than part {p.id!r} (radius {p.radius:g}): a "
                      f"delivered part must fit inside the goal; make the radius at least {p.radius:g}")
        for group in ("obstacles", "dynamic_obstacles", "robots", "parts"):
            seen: dict[str, int] = {}
            for i, item in enumerate(getattr(self, group)):
                if item.id in seen:
                    raise _at((group, i, "id"), f"duplicate id {item.id!r} (also {group}[{seen[item.id]}]); ids must be unique")
                seen[item.id] = i
        part_ids = {p.id: i for i, p in enumerate(self.parts)}
        pairs: set[frozenset[str]] = set()
        for i, (a, b) in enumerate(self.edges):
            for k, pid in enumerate((a, b)):
                if pid not in part_ids:
                    raise _at(("edges", i, k), f"unknown part {pid!r}; an edge must join two ids listed under parts")
            if a == b:
                raise _at(("edges", i), f"edge joins part {a!r} to itself")
            key = frozenset((a, b))
            if key in pairs:
                raise _at(("edges", i), f"duplicate edge {a!r}-{b!r}")
            pairs.add(key)
        for j, part in enumerate(self.parts):
            capable = [r for r in self.robots if part.capability in r.capabilities]
            if not capable:
                raise _at(("parts", j, "capability"), f"no robot has capability {part.capability!r}; add it to a robot or change the part")
            total = sum(r.capacity for r in capable)
            if part.weight > total:
                raise _at(
                    ("parts", j, "weight"),
                    f"weight {part.weight:g} exceeds the capacity of all robots with {part.capability!r} together ({total:g})",
                )
        if self.faults.count is not None and self.faults.count > len(self.robots):
            raise _at(("faults", "count"), f"{self.faults.count} robots to fail, but the team has {len(self.robots)}; "
                      "at most the team can fail")
        capabilities = {c for r in self.robots for c in r.capabilities}
        if len(capabilities) > MAX_CAPABILITIES:
            raise _at(("robots",), f"{len(capabilities)} distinct capabilities; the engine takes at most {MAX_CAPABILITIES} in one mission")
        self._check_grids()
        check_scenario_geometry(self, _at)
        self._check_reachable()
        return self

    def _check_reachable(self) -> None:
        """Refuse a scenario no mission can complete: the goal in debris, a body cut off from it."""
        from rescuebots.model.geometry import pack_obstacles, point_obstacle_distance
        from rescuebots.model.grid import unreachable

        obs = pack_obstacles(self)
        gx, gy = self.goal.position
        for k in range(obs.shape[0]):
            if point_obstacle_distance(gx, gy, obs[k]) <= 0.0:
                raise _at(("goal", "position"), f"the goal centre lies inside obstacle {self.obstacles[k].id!r}; no part can be delivered")
        bad = unreachable(self)
        if bad is not None:
            group, i = bad
            body = getattr(self, group)[i]
            what = "robot" if group == "robots" else "part"
            raise _at((group, i, "position"), f"{what} {body.id!r} cannot reach the goal through the debris (on the navigation grid "
                      f"of cell {self.protocol.nav_cell:g}); open a way, move it, or make the goal larger")

    def _check_grids(self) -> None:
        """The engine's grids must fit in memory (see :data:`MAX_NAV_CELLS` and the others)."""
        W, H = self.world.width, self.world.height

        def cells(cell: float) -> float:  # in floats first: a tiny cell overflows an integer
            n = (W / cell) * (H / cell)
            return float(math.ceil(W / cell) * math.ceil(H / cell)) if n < 1e15 else n

        nav = cells(self.protocol.nav_cell)
        if nav > MAX_NAV_CELLS:
            raise _at(("protocol", "nav_cell"), f"gives {nav:,.0f} navigation cells over a {W:g} x {H:g} world (at most {MAX_NAV_CELLS:,}); "
                      f"use a cell of at least {math.sqrt(W * H / MAX_NAV_CELLS):.3g}")
        rows = field_rows(len(self.robots), len(self.parts), self.communication.knowledge)
        if nav * rows > MAX_FIELD_CELLS:
            least = math.sqrt(W * H * rows / MAX_FIELD_CELLS)
            whose = f"{len(self.parts)} parts" if rows == len(self.parts) + 1 else f"{len(self.robots)} robots' own maps"
            raise _at(("protocol", "nav_cell"), f"gives {nav:,.0f} navigation cells for {whose}: the distance fields "
                      f"would need {nav * rows * 4 / 2**20:,.0f} MiB (at most 256); use a cell of at least {least:.3g}")
        ex = cells(self.protocol.explore_cell)
        if ex > MAX_EXPLORE_CELLS:
            raise _at(("protocol", "explore_cell"), f"gives {ex:,.0f} exploration cells over a {W:g} x {H:g} world (at most "
                      f"{MAX_EXPLORE_CELLS:,}); use a cell of at least {math.sqrt(W * H / MAX_EXPLORE_CELLS):.3g}")


def check_suite_capabilities(scenarios: "list[Scenario] | tuple[Scenario, ...]", source: str | None) -> None:
    """Refuse scenarios that together use more distinct capabilities than the engine keeps as bits.

    Raises:
        RescueError: naming ``source`` (the suite).
    """
    from rescuebots.errors import RescueError

    caps = {c for s in scenarios for r in s.robots for c in r.capabilities}
    if len(caps) > MAX_CAPABILITIES:
        raise RescueError(f"its {len(scenarios)} scenarios use {len(caps)} distinct capabilities together; the engine takes at most "
                          f"{MAX_CAPABILITIES} in one suite (split it)", source=source)


class LocatedError(ValueError):
    """A validation error that carries its own field path (see :mod:`rescuebots.model.io`)."""

    def __init__(self, loc: tuple[object, ...], message: str) -> None:
        super().__init__(message)
        self.loc = loc
        self.message = message


def _at(loc: tuple[object, ...], message: str) -> LocatedError:
    return LocatedError(loc, message)
