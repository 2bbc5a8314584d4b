"""The cost function of a robot for a part (the paper's section 3.3, equations 2 and 3).

``Cost = wd*d + wv*v + wth*theta + we*e + wp*p + wr*r + wb*b``, lower is better. Equation 2 (with
priority and obstacles) is what a busy robot uses to weigh a new part against its current one;
equation 3 sets ``p = 0`` and ``b = 0`` and is the bid a robot broadcasts.

Normalisation (ours, part of the model): each raw term is divided by a per-scenario reference so
that all terms are about [0, 1] and weights in [-1, 1] are comparable (:func:`normalisation`):

===========  =========================================  ===================================
term         raw value                                  divided by
===========  =========================================  ===================================
distance     straight distance robot centre to part     the world's diagonal
velocity     the robot's maximum speed                  the fastest robot's speed
angle        angle between heading and the part, [0,pi]  pi
effort       the part's weight times its effort factor  the largest such product in the scenario
priority     the part's current priority                the initial priority P (1 at start)
cost         the robot's operating cost                 the largest operating cost (or 1)
obstacles    obstacles crossing the line robot-part     :data:`OBSTACLE_REF` (4)
             within the detection range
===========  =========================================  ===================================

The priority term starts at 1 for every part and grows as neighbours are delivered, so it may
exceed 1 late in a mission: that is how priority comes to dominate an in-bound decision.

Only the weights' direction matters: every use of the cost compares two costs (one robot's for two
parts, or two bidders' for one part) and the cost is linear in the weights, so scaling all seven
by a positive constant leaves every mission identical (``tests/engine/test_invariants.py``); a
weight set has six degrees of freedom. Some terms are constant within a decision and cannot matter
to it: bidders for one part see the same effort (and equation 3 drops priority and obstacles), and
a robot choosing between parts has one speed and one operating cost.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

if TYPE_CHECKING:
    from rescuebots.model.scenario import Scenario

#: Term order used everywhere (weight vectors, normalisation, raw terms).
TERMS: tuple[str, ...] = ("distance", "velocity", "angle", "effort", "priority", "cost", "obstacles")
#: Obstacle counts are divided by this.
OBSTACLE_REF = 4.0


def normalisation(s: "Scenario") -> np.ndarray:
    """The divisors of the seven terms for a scenario.

    Returns:
        float64 array of shape (7,), in :data:`TERMS` order.
    """
    diag = math.hypot(s.world.width, s.world.height)
    vmax = max(r.speed for r in s.robots)
    emax = max(p.weight * p.effort for p in s.parts)
    cmax = max(r.cost for r in s.robots)
    return np.array([diag, vmax, math.pi, emax, s.priority, cmax if cmax > 0 else 1.0, OBSTACLE_REF])


@njit(cache=True)
def cost(
    w: np.ndarray,
    norm: np.ndarray,
    d: float,
    v: float,
    theta: float,
    e: float,
    p: float,
    r: float,
    b: float,
    with_priority: bool,
) -> float:
    """Cost of one robot for one part.

    Args:
        w: The seven weights, shape (7,), in :data:`TERMS` order.
        norm: The divisors from :func:`normalisation`, shape (7,).
        d: Distance robot to part (units).
        v: The robot's maximum speed (units per step).
        theta: Angle between the robot's heading and the direction of the part (radians, [0, pi]).
        e: The part's effort: its weight times its effort factor (MODEL.md 7: shapes, weights and softness).
        p: The part's current priority.
        r: The robot's operating cost.
        b: Number of obstacles between robot and part within detection range.
        with_priority: True for equation 2; False for equation 3 (``p`` and ``b`` ignored).
    """
    c = w[0] * d / norm[0] + w[1] * v / norm[1] + w[2] * theta / norm[2] + w[3] * e / norm[3] + w[5] * r / norm[5]
    if with_priority:
        c += w[4] * p / norm[4] + w[6] * b / norm[6]
    return c


def eq2(w: np.ndarray, norm: np.ndarray, d: float, v: float, theta: float, e: float, p: float, r: float, b: float) -> float:
    """Equation 2: the cost with priority and obstacles (see :func:`cost`)."""
    return float(cost(np.asarray(w, float), np.asarray(norm, float), d, v, theta, e, p, r, b, True))


def eq3(w: np.ndarray, norm: np.ndarray, d: float, v: float, theta: float, e: float, r: float) -> float:
    """Equation 3: the bid, without priority and obstacles (see :func:`cost`)."""
    return float(cost(np.asarray(w, float), np.asarray(norm, float), d, v, theta, e, 0.0, r, 0.0, False))
