"""A second lower bound on a mission's steps: the exact optimum of a stated relaxation, by MILP.

The bound of :mod:`rescuebots.scenarios.bound` lets every robot serve every part at once. This
one keeps the rule that binds small teams: **a robot is attached to one part at a time** (it has
one target, :data:`rescuebots.engine.api.Trace` column 4), so a lone pusher of two parts pushes
them one after the other. Everything else it relaxes: a robot may leave a part and be at another
one with no travel, parts may be pushed part way by one coalition and finished by another, and
nothing has to be found, agreed on, steered round debris or turned to.

**The relaxed problem.** Steps ``t = 1, 2, ...``. In each step each part ``j`` is pushed by at
most one coalition ``C`` (a set of robots capable of ``j`` whose capacities add to at least its
weight), each robot is in at most one coalition, and a robot ``r`` may be in a coalition of ``j``
only from step ``e_rj`` on (below); no part is pushed before its earliest first move ``t1_j``
(:func:`rescuebots.scenarios.bound.mission_bound`). A push of ``j`` by ``C`` in a step moves it
by ``v(C) = min(speed over C) * min(1, capacity(C) / (weight * effort))``; part ``j`` is delivered
in the step its pushes add up to ``D_j``, the distance from its start to the goal's rim (at least
one push, as in the first bound). The objective is the step at which the last part is delivered
(the makespan). Its optimum, ``relaxed_bound``, is found exactly by a mixed-integer programme
(HiGHS through :func:`scipy.optimize.milp`, time-indexed: one binary per part, coalition and step)
and checked against an exhaustive search on tiny instances (``tests/scenarios/test_relaxation.py``).

**Why it is a bound.** Take any mission of any policy that completes. Record, for every step ``t``
and part ``j``, the set ``S_jt`` of robots attached to ``j`` in that step. This record is a
schedule of the relaxed problem that ends when the mission does:

* a robot has one target, so it is in at most one ``S_jt`` in a step;
* a part moves only when the capacity attached reaches its weight, all from capable robots, and
  then by at most ``v(S_jt)`` (facts 3 of the first bound); the steps in which ``j`` does not move
  are simply not pushes of the schedule;
* ``j`` does not move before ``t1_j`` (the first bound's proof);
* ``r`` is attached to ``j`` no earlier than ``e_rj``: at the end of step ``k`` the robot has moved
  at most ``k * u_r`` (its reach speed, fact 1) and the part at most ``max(0, k - t1_j + 1) * V_j``
  (``V_j`` the fastest any coalition pushes it, fact 3), so their centres are still farther apart
  than contact, ``radius_r + radius_j + CONTACT``, while ``d_rj - k u_r - max(0, k - t1_j + 1) V_j``
  exceeds it; attaching in step ``k + 1`` needs contact at the end of step ``k`` (fact 2);
* the part is delivered when its centre is within the goal's radius (fact 4), so its moves add up
  to at least ``D_j``.

So the mission's steps are at least the schedule's makespan, which is at least the optimum. The
first bound's argument holds inside the relaxation too, so ``relaxed_bound >= mission_bound``;
where they differ, the difference is robots that had to push one part after another.

**Size.** One binary per (part, useful coalition, step up to a feasible schedule's makespan): a
few thousand for the ``small`` suite (two to four robots, one to four parts). A scenario with
more robots than :data:`MAX_ROBOTS` capable of one part, or a model of more than
:data:`MAX_VARIABLES` binaries, is refused (:class:`TooLarge`) rather than left to run for hours:
the relaxation is for small teams, the first bound for every scenario.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.model.scenario import Scenario
from rescuebots.scenarios.bound import (CONTACT, EPS, MissionBound, _steps, mission_bound, part_speed_bound, reach_speeds,
                                        suite_bounds)

#: The most robots capable of one part for which coalitions are enumerated (2**12 subsets).
MAX_ROBOTS = 12
#: The most binaries of a relaxation's MILP (about a minute of HiGHS on two cores at worst).
MAX_VARIABLES = 40_000
#: HiGHS's time limit per relaxation (s); a solve that reaches it is reported as not proved.
TIME_LIMIT = 600.0


class TooLarge(RescueError):
    """The relaxation of a scenario is too large to solve exactly here."""


@dataclass(frozen=True)
class Relaxation:
    """The data of a relaxed problem (this module's docstring): R robots, P parts.

    Attributes:
        name: The scenario's name.
        speed: float64 (R,) each robot's speed (units per step): a coalition pushes at most its
            slowest member's.
        capacity: float64 (R,) each robot's capacity (weight units).
        contact: float64 (R, P) ``e_rj``, the first step robot ``r`` may be attached to part ``j``
            (``inf`` where ``r`` lacks ``j``'s capability).
        first_move: float64 (P,) ``t1_j``, the first step part ``j`` may move.
        weight: float64 (P,) the capacity a part needs to move.
        load: float64 (P,) weight times effort: the capacity it needs for full speed.
        distance: float64 (P,) ``D_j``, units from the part's start to the goal's rim (>= 0).
    """

    name: str
    speed: np.ndarray
    capacity: np.ndarray
    contact: np.ndarray
    first_move: np.ndarray
    weight: np.ndarray
    load: np.ndarray
    distance: np.ndarray

    @property
    def n_robots(self) -> int:
        return int(self.speed.shape[0])

    @property
    def n_parts(self) -> int:
        return int(self.weight.shape[0])

    def push_speed(self, j: int, members: "tuple[int, ...]") -> float:
        """``v(C)``: how far coalition ``members`` moves part ``j`` in a step (0 if it cannot move it)."""
        if not members or any(math.isinf(self.contact[r, j]) for r in members):
            return 0.0
        cap = float(sum(self.capacity[r] for r in members))
        if cap < self.weight[j]:
            return 0.0
        return min(float(self.speed[r]) for r in members) * min(1.0, cap / float(self.load[j]))

    def need(self, j: int) -> float:
        """The pushes' total a part needs (units): ``D_j`` less the rounding guard, and above 0 (one push at least)."""
        return max(float(self.distance[j]) - EPS, 1e-12)


def relaxation(scenario: Scenario, first: MissionBound | None = None) -> Relaxation:
    """The relaxed problem of a scenario (this module's docstring); ``first``, the scenario's
    :func:`~rescuebots.scenarios.bound.mission_bound`, if the caller has it."""
    first = mission_bound(scenario) if first is None else first
    reach = reach_speeds(scenario)
    gx, gy = scenario.goal.position
    R, P = len(scenario.robots), len(scenario.parts)
    contact = np.full((R, P), math.inf)
    t1 = np.zeros(P)
    dist = np.zeros(P)
    for j, p in enumerate(scenario.parts):
        t1[j] = first.first_move[p.id]
        dist[j] = max(0.0, math.hypot(p.position[0] - gx, p.position[1] - gy) - scenario.goal.radius)
        able = [r for r in scenario.robots if p.capability in r.capabilities]
        vmax = part_speed_bound(np.array([r.speed for r in able]), np.array([r.capacity for r in able]), p.weight,
                                p.weight * p.effort)
        for i, r in enumerate(scenario.robots):
            if p.capability not in r.capabilities:
                continue
            gap = math.hypot(r.position[0] - p.position[0], r.position[1] - p.position[1]) - (r.radius + p.radius + CONTACT)
            contact[i, j] = _contact_step(gap, float(reach[i]), vmax, t1[j])
    return Relaxation(name=scenario.name, speed=np.array([r.speed for r in scenario.robots], dtype=np.float64),
                      capacity=np.array([r.capacity for r in scenario.robots], dtype=np.float64), contact=contact,
                      first_move=t1, weight=np.array([p.weight for p in scenario.parts], dtype=np.float64),
                      load=np.array([p.weight * p.effort for p in scenario.parts], dtype=np.float64), distance=dist)


def _contact_step(gap: float, u: float, v: float, t1: float) -> float:
    """``e_rj``: 1 + the fewest steps ``k`` after which a robot ``gap`` units beyond contact, moving
    ``u`` a step, can touch a part that lies until step ``t1`` and then moves ``v`` a step."""
    k = _steps(gap, u)  # the part lying still
    if math.isinf(t1) or k <= t1 - 1 or v <= 0.0:
        return 1.0 + k
    # after step t1 - 1 both close the gap: gap <= k u + (k - t1 + 1) v
    return 1.0 + max(t1 - 1.0, _steps(gap + (t1 - 1.0) * v, u + v))


def coalitions(problem: Relaxation, j: int) -> list[tuple[tuple[int, ...], float, int]]:
    """The useful coalitions of part ``j``: (members, push speed, first step it may push), fastest
    first. A coalition that has a smaller one at least as fast is left out: that one is free
    whenever it is (its members are among its own) and pushes as far a step, so every schedule
    that uses it has one as short without it.

    Raises:
        TooLarge: More than :data:`MAX_ROBOTS` robots can push the part.
    """
    able = [r for r in range(problem.n_robots) if not math.isinf(problem.contact[r, j])]
    if len(able) > MAX_ROBOTS:
        raise TooLarge(f"{problem.name}: {len(able)} robots can push a part; the exact relaxation enumerates coalitions "
                       f"of at most {MAX_ROBOTS} (use the first bound, 'rescuebots scenarios bound' without --exact)")
    found: dict[tuple[int, ...], float] = {}
    for k in range(1, len(able) + 1):
        for c in itertools.combinations(able, k):
            v = problem.push_speed(j, c)
            if v > 0.0:
                found[c] = v
    useful = [c for c, v in found.items()
              if not any(found.get(s, 0.0) >= v for k in range(1, len(c)) for s in itertools.combinations(c, k))]
    out = [(c, found[c], int(max(problem.first_move[j], max(problem.contact[r, j] for r in c)))) for c in useful]
    return sorted(out, key=lambda x: (-x[1], x[2], x[0]))


def sequential_makespan(problem: Relaxation, useful: "list[list] | None" = None) -> int:
    """A feasible schedule's makespan (an upper bound on the optimum, the MILP's horizon): the parts
    one after another, in the best order (all orders for up to six parts), each by the coalition
    that finishes it soonest. ``useful``: each part's :func:`coalitions`, if the caller has them.

    Raises:
        RescueError: A part that no coalition can move (no schedule exists).
    """
    options = []
    for j in range(problem.n_parts):
        cs = coalitions(problem, j) if useful is None else useful[j]
        if not cs:
            raise RescueError(f"{problem.name}: part {j} cannot be moved by any coalition (no relaxed schedule)")
        options.append([(start, _moves(problem, j, v)) for _, v, start in cs])
    orders = itertools.permutations(range(problem.n_parts)) if problem.n_parts <= 6 else [tuple(range(problem.n_parts))]
    best = math.inf
    for order in orders:
        end = 0
        for j in order:
            end = min(max(end + 1, start) + n - 1 for start, n in options[j])
        best = min(best, end)
    return int(best)


def _moves(problem: Relaxation, j: int, v: float) -> int:
    return max(1, int(math.ceil(problem.need(j) / v)))


@dataclass(frozen=True)
class RelaxedBound:
    """The relaxation's optimum for one scenario.

    Attributes:
        scenario: The scenario's name.
        steps: The optimum makespan (steps): every completed mission takes at least this many.
        first_bound: :func:`rescuebots.scenarios.bound.mission_bound`'s steps, for comparison (never above ``steps``).
        horizon: The feasible sequential schedule's makespan the MILP started from.
        variables: The MILP's binaries.
        seconds: HiGHS's time.
        schedule: Per part id, the pushes of one optimal schedule: (step, robot ids), in step order.
    """

    scenario: str
    steps: int
    first_bound: int
    horizon: int
    variables: int
    seconds: float
    schedule: dict[str, list[tuple[int, tuple[str, ...]]]]

    def to_dict(self) -> dict[str, object]:
        """Plain data."""
        return {"scenario": self.scenario, "steps": self.steps, "first_bound": self.first_bound, "horizon": self.horizon,
                "variables": self.variables, "seconds": round(self.seconds, 3),
                "schedule": {k: [[t, list(c)] for t, c in v] for k, v in self.schedule.items()}}


def solve(problem: Relaxation) -> tuple[int, list[list[tuple[int, tuple[int, ...]]]], int, int, float]:
    """The relaxed problem's optimum by MILP.

    Returns:
        (optimum makespan, per part its pushes as (step, members), horizon, binaries, seconds).

    Raises:
        TooLarge: The model would have more than :data:`MAX_VARIABLES` binaries.
        RescueError: HiGHS did not prove optimality within :data:`TIME_LIMIT`.
    """
    import time

    from scipy.optimize import LinearConstraint, milp
    from scipy.sparse import coo_matrix

    useful = [coalitions(problem, j) for j in range(problem.n_parts)]
    H = sequential_makespan(problem, useful)
    cols: list[tuple[int, tuple[int, ...], float, int]] = []  # (part, members, speed, step)
    for j in range(problem.n_parts):
        for c, v, start in useful[j]:
            cols.extend((j, c, v, t) for t in range(start, H + 1))
    n = len(cols)
    if n > MAX_VARIABLES:
        raise TooLarge(f"{problem.name}: the exact relaxation needs {n:,} binaries (at most {MAX_VARIABLES:,} here); "
                       "use the first bound, 'rescuebots scenarios bound' without --exact")
    M = n  # the makespan's column
    rows, cidx, vals, lo, hi = [], [], [], [], []

    def row(entries, lower, upper):
        r = len(lo)
        for col, val in entries:
            rows.append(r)
            cidx.append(col)
            vals.append(val)
        lo.append(lower)
        hi.append(upper)

    for j in range(problem.n_parts):  # each part covers its distance
        row([(k, v) for k, (jj, _, v, _) in enumerate(cols) if jj == j], problem.need(j), math.inf)
    slots: dict[tuple[str, int, int], list[int]] = {}
    for k, (j, c, _, t) in enumerate(cols):
        slots.setdefault(("part", j, t), []).append(k)
        for r in c:
            slots.setdefault(("robot", r, t), []).append(k)
    for ks in slots.values():  # one coalition per part, one part per robot, in a step
        if len(ks) > 1:
            row([(k, 1.0) for k in ks], -math.inf, 1.0)
    for k, (_, _, _, t) in enumerate(cols):  # the makespan is at least every push's step
        row([(k, float(t)), (M, -1.0)], -math.inf, 0.0)
    A = coo_matrix((vals, (rows, cidx)), shape=(len(lo), n + 1)).tocsr()
    cost = np.zeros(n + 1)
    cost[M] = 1.0
    integrality = np.ones(n + 1)
    integrality[M] = 0
    lb = np.zeros(n + 1)
    ub = np.ones(n + 1)
    lb[M], ub[M] = float(mission_bound_steps(problem, useful)), float(H)
    clock = time.perf_counter()
    res = milp(cost, integrality=integrality, bounds=(lb, ub), constraints=LinearConstraint(A, lo, hi),
               options={"time_limit": TIME_LIMIT, "mip_rel_gap": 0.0, "disp": False})
    seconds = time.perf_counter() - clock
    if res.status != 0 or res.x is None:
        raise RescueError(f"{problem.name}: HiGHS did not prove the relaxation's optimum ({res.message})")
    x = res.x
    pushes: list[list[tuple[int, tuple[int, ...]]]] = [[] for _ in range(problem.n_parts)]
    for k, (j, c, _, t) in enumerate(cols):
        if x[k] > 0.5:
            pushes[j].append((t, c))
    steps = max(t for p in pushes for t, _ in p)
    return steps, [sorted(p) for p in pushes], H, n, seconds


def mission_bound_steps(problem: Relaxation, useful: "list[list] | None" = None) -> int:
    """The first bound's makespan in the relaxation's terms: every part's first move plus its fewest
    pushes at its fastest coalition, less one (``useful``: each part's :func:`coalitions`, if the caller has them)."""
    out = 0
    for j in range(problem.n_parts):
        cs = coalitions(problem, j) if useful is None else useful[j]
        out = max(out, int(problem.first_move[j]) + _moves(problem, j, cs[0][1]) - 1)
    return out


def exhaustive(problem: Relaxation, limit: int = 200) -> int:
    """The relaxed problem's optimum by exhaustive search over steps (for tiny instances: checks the MILP).

    Step by step, every way of placing each robot at a part it may push (or at none) is tried from
    every state kept, a state being how far each part has been pushed (capped at its need); a state
    that another covers in every part is dropped (it cannot finish sooner).

    Returns:
        The first step at which every part can have been delivered.

    Raises:
        RescueError: Not done within ``limit`` steps.
    """
    need = np.array([problem.need(j) for j in range(problem.n_parts)])
    states = {tuple(0.0 for _ in range(problem.n_parts))}
    choices = list(itertools.product(range(-1, problem.n_parts), repeat=problem.n_robots))
    for t in range(1, limit + 1):
        nxt = set()
        for s in states:
            for a in choices:
                prog = list(s)
                for j in range(problem.n_parts):
                    members = tuple(r for r in range(problem.n_robots) if a[r] == j and problem.contact[r, j] <= t)
                    if t >= problem.first_move[j] and len(members) == sum(1 for r in range(problem.n_robots) if a[r] == j):
                        prog[j] = min(need[j], prog[j] + problem.push_speed(j, members))
                nxt.add(tuple(prog))
        if any(all(p >= need[j] for j, p in enumerate(s)) for s in nxt):
            return t
        states = _pareto(nxt)
    raise RescueError(f"{problem.name}: not finished within {limit} steps")


def _pareto(states: "set[tuple[float, ...]]") -> "set[tuple[float, ...]]":
    ordered = sorted(states, reverse=True)
    kept: list[tuple[float, ...]] = []
    for s in ordered:
        if not any(all(a >= b for a, b in zip(k, s)) for k in kept):
            kept.append(s)
    return set(kept)


def relaxed_bound(scenario: Scenario) -> RelaxedBound:
    """The relaxation's optimum on ``scenario`` (this module's docstring).

    Raises:
        TooLarge: The scenario is too large for the exact relaxation.
    """
    first = mission_bound(scenario)
    problem = relaxation(scenario, first)
    steps, pushes, H, n, seconds = solve(problem)
    rid = [r.id for r in scenario.robots]
    schedule = {p.id: [(t, tuple(rid[r] for r in c)) for t, c in pushes[j]] for j, p in enumerate(scenario.parts)}
    return RelaxedBound(scenario=scenario.name, steps=steps, first_bound=int(first.steps), horizon=H,
                        variables=n, seconds=seconds, schedule=schedule)


#: A scenario of at most this many robots and parts gets the exact relaxation in reports
#: (:func:`best_bounds`): the ``small`` suite's ranges; every such scenario of the shipped suites
#: solves in seconds.
SMALL = (4, 4)


def best_bounds(scenarios) -> tuple[np.ndarray, np.ndarray]:
    """Each scenario's best bound in reports: the exact relaxation's optimum where the scenario is
    small (at most :data:`SMALL` robots and parts), the first bound elsewhere.

    Returns:
        (bounds, exact): float64 (n_scenarios,) steps (``inf`` where a part never moves), and bool
        (n_scenarios,) whether the bound is the relaxation's.
    """
    first = suite_bounds(scenarios)
    exact = np.zeros(first.shape, dtype=bool)
    out = first.copy()
    for i, s in enumerate(scenarios):
        if len(s.robots) <= SMALL[0] and len(s.parts) <= SMALL[1] and np.isfinite(first[i]):
            out[i] = relaxed_bound(s).steps
            exact[i] = True
    return out, exact
