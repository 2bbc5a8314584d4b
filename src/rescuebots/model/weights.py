"""Weight sets of the cost function: the paper's named sets and small weight files.

A weight set is seven numbers in :data:`~rescuebots.model.cost.TERMS` order. A weight file is YAML
or JSON: either a mapping of the seven names to numbers (all seven, nothing else), or a list of
seven numbers in that order, or a mapping ``{weights: ...}`` of either form.

Every weight lies in ``[-MAX_WEIGHT, MAX_WEIGHT]`` (1000), whatever its source: a weight file, a
named set, or a file named in a preset or a study (they all go through :func:`load_weights`).
The GA and the other optimisers search ``[-1, 1]`` (the paper's range; the terms are normalised so
that weights there are comparable, MODEL.md 7), and the paper's sets lie there. Hand-made sets may
go wider, up to 1000 in magnitude: the protocol compares costs only with one another, so scaling
all seven weights by one positive factor ranks every choice the same, and within 1000 every cost
(the largest term is a few thousand: a late priority in a mission of many parts) stays a finite,
exact float64, and a finite float32 in the learning environment's observations. Beyond it a
weight such as 1e308 overflows the cost to infinity, and a robot never bids.

**The stated normalisation.** A weight set is therefore a direction: a point of the unit sphere in
seven dimensions (six degrees of freedom), and :func:`direction` gives it (the set divided by its
length). The landscape (``rescuebots landscape``) samples and reports directions; the optimisers
keep the paper's search space, the cube [-1, 1]^7, in which many points share a direction, and
the cosine between two sets (:func:`cosine`) says how alike they are whatever their lengths.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.model.cost import TERMS

#: The largest magnitude of a weight (see the module docstring); the optimisers search [-1, 1].
MAX_WEIGHT = 1000.0

#: The paper's weight sets (Tables 1, 2 and 4), by name.
NAMED: dict[str, dict[str, float]] = {
    # Table 1: the intuitive, predicted weights.
    "intuitive": {"distance": 1.0, "velocity": -0.25, "angle": 0.03, "effort": 0.2, "priority": -0.5, "cost": 0.03, "obstacles": 0.03},
    # Table 2: the best GA weights, with conflict resolution.
    "paper-ga": {"distance": 0.42, "velocity": -0.63, "angle": 0.99, "effort": -0.72, "priority": -0.15, "cost": 0.07, "obstacles": -0.44},
    # Table 4: the GA weights without conflict resolution.
    "paper-ga-nocr": {"distance": -0.77, "velocity": 0.11, "angle": -0.8, "effort": 0.99, "priority": 0.9, "cost": 0.83, "obstacles": -0.2},
}


def as_vector(mapping: Mapping[str, float]) -> np.ndarray:
    """A mapping of the seven names to a float64 vector of shape (7,)."""
    return np.array([float(mapping[t]) for t in TERMS], dtype=np.float64)


def as_mapping(vector: Any) -> dict[str, float]:
    """A vector of shape (7,) to a mapping of the seven names."""
    v = np.asarray(vector, dtype=np.float64).reshape(-1)
    if v.shape != (7,):
        raise ValueError(f"a weight set has 7 values, got {v.shape[0]}")
    return {t: float(x) for t, x in zip(TERMS, v)}


def direction(w: Any) -> np.ndarray:
    """Weight sets divided by their length: their directions, the unit vectors that make the same
    decisions.

    Args:
        w: One weight set (7,) or several (n, 7).

    Returns:
        float64 of the same shape, each row of length 1.

    Raises:
        ValueError: for a set of length 0 (all seven weights 0: no direction).
    """
    v = np.asarray(w, dtype=np.float64)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if (n == 0).any():
        raise ValueError("a weight set of all zeros has no direction")
    return v / n


def cosine(a: Any, b: Any) -> np.ndarray | float:
    """The cosine of the angle between weight sets ``a`` and ``b`` ((7,) or (n, 7) each): 1 for
    sets of one direction, -1 for opposite ones."""
    out = np.sum(direction(a) * direction(b), axis=-1)
    return float(out) if np.ndim(out) == 0 else out


def weights_from_data(data: Any, source: str) -> np.ndarray:
    """Validate plain data into a weight vector (see the module docstring for the forms)."""
    if isinstance(data, dict) and set(data) == {"weights"}:
        data = data["weights"]
    if isinstance(data, list):
        if len(data) != 7:
            raise RescueError(f"a weight list needs 7 numbers in the order {', '.join(TERMS)}; got {len(data)}", source=source)
        values = dict(zip(TERMS, data))
    elif isinstance(data, dict):
        unknown = sorted(set(map(str, data)) - set(TERMS))
        if unknown:
            raise RescueError(f"unknown weight name; use {', '.join(TERMS)}", source=source, field=unknown[0])
        missing = [t for t in TERMS if t not in data]
        if missing:
            raise RescueError("weight is missing; give all seven", source=source, field=missing[0])
        values = data
    else:
        raise RescueError(f"a weight set is a mapping of {', '.join(TERMS)} to numbers, or a list of 7 numbers", source=source)
    for i, t in enumerate(TERMS):
        x = values[t]
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise RescueError(f"must be a number (got {x!r})", source=source, field=t if isinstance(data, dict) else f"[{i}]")
        if not math.isfinite(x):
            raise RescueError(f"must be a finite number (got {x!r})", source=source, field=t if isinstance(data, dict) else f"[{i}]")
        if abs(x) > MAX_WEIGHT:
            raise RescueError(f"must be between {-MAX_WEIGHT:g} and {MAX_WEIGHT:g} (got {x!r}); the optimisers search [-1, 1], and "
                              "dividing all seven by one positive number changes no decision", source=source,
                              field=t if isinstance(data, dict) else f"[{i}]")
    return as_vector(values)


def load_weights(spec: str | Path) -> np.ndarray:
    """A weight vector from a named set (``intuitive``, ``paper-ga``, ``paper-ga-nocr``) or a file.

    Raises:
        RescueError: for an unknown name, a missing file or a malformed one.
    """
    from rescuebots.model.io import parse_text, read_text

    name = str(spec)
    if name in NAMED:
        return as_vector(NAMED[name])
    p = Path(name)
    if not p.exists() and p.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise RescueError(f"unknown weight set; use one of {', '.join(NAMED)} or a .yaml/.json file", source=name)
    return weights_from_data(parse_text(read_text(p), name), name)
