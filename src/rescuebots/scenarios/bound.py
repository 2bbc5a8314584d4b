"""A lower bound on a mission's steps, from the scenario alone: no policy, however informed, does better.

For each part the bound asks how soon any team could deliver it if every robot knew everything
from the start, went straight to it through the debris and never had to do anything else, and
the part then went straight to the goal at the fastest speed any coalition of capable robots
could push it. The mission cannot end before its slowest part, so the mission bound is the
largest part bound. It holds for every allocation policy (immune, greedy, auction, CBBA, the
full-information reference, a learned one), with or without conflict resolution, in any regime,
under any message loss, faults and luck.

**The proof.** It rests on four facts of the engine, each tested on traced missions
(``tests/scenarios/test_bound.py``):

1. *A robot moves at most its reach speed per step*: its own speed (``robot.speed``, units per
   step) whatever it does, searching, going to a part, sliding along debris, or pushing (a part
   moves at its slowest pusher's speed or less, and its pushers move with it), except when it
   walks round the rim of the part it is attached to: that moves it by an angle of at most
   ``RESEAT`` (0.3 radians) round the part's centre, at its distance on attaching (at most
   ``robot.radius + part.radius + CONTACT``), a chord that may be longer than a slow robot's
   speed. So the reach speed is ``max(speed, 2 sin(RESEAT / 2) (radius + R + CONTACT))``, ``R``
   the scenario's largest part radius.
2. *A robot attaches to a part* when, at the start of its action in a step, its centre is within
   ``robot.radius + part.radius + CONTACT`` of the part's centre (``CONTACT`` = 0.5,
   :mod:`rescuebots.engine.phases.transport`). A part lies where it is until it first moves.
3. *A part moves only when the capacity attached to it reaches its weight*, all of it from robots
   with the part's capability, and then by at most ``v_min * min(1, capacity / (weight *
   effort))`` per step, ``v_min`` the slowest attached robot's speed. Robots act before parts in a
   step (:func:`rescuebots.engine.mission.advance`), so a part can move in the step its last
   needed pusher attaches.
4. *A part is delivered* in the step its centre comes within the goal's radius of the goal's centre.

Let part ``j`` start at distance ``D_j`` from the goal's centre, and robot ``r`` (capable of
``j``) at distance ``d_rj`` from ``j``. By (1) and (2), ``r`` cannot attach before step
``a_rj = 1 + max(0, ceil((d_rj - reach_rj) / u_r))``, with ``reach_rj = radius_r + radius_j +
CONTACT`` and ``u_r`` its reach speed: after ``k`` steps it has moved at most ``k * u_r``, and attaching at step ``k + 1``
needs it within reach at the end of step ``k``. By (3), the part first moves at a step ``t1`` at
which robots of total capacity at least its weight are attached, all capable; so ``t1`` is at
least the smallest ``a`` such that the capable robots with ``a_rj <= a`` have capacity at least
the weight (sort the capable robots by ``a_rj`` and add capacities until they reach it). Every
move after that is at most ``V_j``, the largest of ``s * min(1, C_s / (weight * effort))`` over
the capable robots' speeds ``s`` for which ``C_s``, the capacity of the capable robots at least
that fast, reaches the weight (any coalition that can move the part, with slowest speed ``s``, is
within those robots). By (4) the part must cover at least ``D_j - goal.radius``, which takes at
least ``ceil((D_j - goal.radius) / V_j)`` moves, the first in step ``t1``; so it cannot be
delivered before step ``t1 + ceil((D_j - goal.radius) / V_j) - 1``. If no set of capable robots
reaches the weight, no mission delivers the part: the bound is infinite, and every mission on the
scenario fails.

Straight-line distance ignores the debris (so a path round it only adds), the turn rates, the
time to find a part and to agree who takes it, and that a robot pushes one part at a time: all
of it makes real missions longer, and the bound looser, never invalid. Faults only take speed
and capacity away. A rounding guard of ``1e-9`` units keeps a distance that a robot covers
exactly from being counted as one step more.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rescuebots.model.scenario import Scenario

#: Contact tolerance of attachment (units): :data:`rescuebots.engine.phases.transport.CONTACT`,
#: repeated here so that the bound needs no compiled engine (a test keeps the two equal).
CONTACT = 0.5
#: The largest angle a pusher walks round its part's rim in a step (radians):
#: :data:`rescuebots.engine.phases.transport.RESEAT`, repeated for the same reason.
RESEAT = 0.3
#: Rounding guard (units) on distances before they are divided into steps.
EPS = 1e-9


@dataclass(frozen=True)
class MissionBound:
    """A lower bound on one mission's steps, and where it comes from.

    Attributes:
        scenario: The scenario's name.
        steps: The bound on the step at which the last part is delivered (``math.inf`` if a part
            can never move); every completed mission takes at least this many steps.
        parts: Each part's bound, by part id (steps; ``math.inf`` for a part no coalition moves).
        first_move: Each part's earliest first move, by part id (steps).
        binding: The id of the part that sets ``steps`` (the first such, in scenario order).
        step_limit: The scenario's step limit: a bound beyond it means no mission completes.
    """

    scenario: str
    steps: float
    parts: dict[str, float]
    first_move: dict[str, float]
    binding: str
    step_limit: int

    @property
    def feasible(self) -> bool:
        """Whether some mission could complete within the step limit (the bound does not rule it out)."""
        return self.steps <= self.step_limit

    def to_dict(self) -> dict[str, object]:
        """The bound as plain data (infinite values as None)."""
        fin = lambda v: None if math.isinf(v) else int(v)
        return {"scenario": self.scenario, "steps": fin(self.steps), "binding": self.binding, "step_limit": self.step_limit,
                "feasible": self.feasible, "parts": {k: fin(v) for k, v in self.parts.items()},
                "first_move": {k: fin(v) for k, v in self.first_move.items()}}


def _steps(distance: float, speed: float) -> float:
    """The fewest steps of at most ``speed`` units that cover ``distance`` (0 if nothing to cover)."""
    if distance <= EPS:
        return 0.0
    return float(math.ceil((distance - EPS) / speed))


def reach_speeds(scenario: Scenario) -> np.ndarray:
    """Each robot's reach speed (fact 1 of the proof): the most it can move in a step, units.

    Returns:
        float64 (n_robots,), in scenario order.
    """
    rmax = max(p.radius for p in scenario.parts)
    chord = 2.0 * math.sin(RESEAT / 2.0)
    return np.array([max(r.speed, chord * (r.radius + rmax + CONTACT)) for r in scenario.robots], dtype=np.float64)


def part_speed_bound(speeds: np.ndarray, capacities: np.ndarray, weight: float, load: float) -> float:
    """The fastest any coalition of these robots can push a part (units per step; 0 if none can move it).

    Args:
        speeds: float (n,) the capable robots' speeds (units per step).
        capacities: float (n,) their capacities.
        weight: The part's weight (the capacity it needs to move).
        load: Its weight times its effort factor (the capacity it needs for full speed).
    """
    best = 0.0
    for s in np.unique(speeds):
        cap = float(capacities[speeds >= s].sum())
        if cap >= weight:
            best = max(best, float(s) * min(1.0, cap / load))
    return best


def mission_bound(scenario: Scenario) -> MissionBound:
    """The lower bound of this module's docstring on any mission of ``scenario``.

    Args:
        scenario: The scenario (as loaded; apply a regime first if one is meant: no regime changes
            the bound, since it depends on none of the protocol's settings).

    Returns:
        A :class:`MissionBound`.
    """
    gx, gy = scenario.goal.position
    gr = scenario.goal.radius
    parts: dict[str, float] = {}
    first: dict[str, float] = {}
    reach = reach_speeds(scenario)
    for p in scenario.parts:
        able = [(r, float(u)) for r, u in zip(scenario.robots, reach) if p.capability in r.capabilities]
        arrive = np.array([1.0 + _steps(math.hypot(r.position[0] - p.position[0], r.position[1] - p.position[1])
                                         - (r.radius + p.radius + CONTACT), u) for r, u in able])
        caps = np.array([r.capacity for r, _ in able], dtype=np.float64)
        speeds = np.array([r.speed for r, _ in able], dtype=np.float64)
        t1 = math.inf
        total = 0.0
        for k in np.argsort(arrive, kind="stable"):
            total += caps[k]
            if total >= p.weight:
                t1 = float(arrive[k])
                break
        v = part_speed_bound(speeds, caps, p.weight, p.weight * p.effort)
        first[p.id] = t1
        if math.isinf(t1) or v <= 0.0:
            parts[p.id] = math.inf
            continue
        moves = _steps(math.hypot(p.position[0] - gx, p.position[1] - gy) - gr, v)
        parts[p.id] = t1 + max(moves, 1.0) - 1.0
    binding = max(parts, key=lambda k: parts[k])
    return MissionBound(scenario=scenario.name, steps=parts[binding], parts=parts, first_move=first, binding=binding,
                        step_limit=scenario.limits.step_limit)


def suite_bounds(scenarios) -> np.ndarray:
    """Each scenario's mission bound (steps), in order: float64 (n_scenarios,), ``inf`` where a part never moves."""
    return np.array([mission_bound(s).steps for s in scenarios], dtype=np.float64)
