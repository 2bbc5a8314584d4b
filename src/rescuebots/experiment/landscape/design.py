"""A landscape's weight sets: the map's directions, the references, the confirmation's choice and
the slice's grid.

Only a weight set's direction matters (scaling all seven weights by one positive number changes
no decision: :mod:`rescuebots.model.cost`), so the landscape is a function on the unit sphere of
seven dimensions, and every point it scores is a unit vector (the references excepted: they run
exactly as the paper gives them, the same missions as their unit vectors').

* The map's directions are a scrambled Sobol sequence in the unit cube of seven dimensions
  (``scipy.stats.qmc.Sobol``, seeded), taken through the normal quantile function and divided by
  their length: a normal vector's direction is uniform on the sphere, and the Sobol points cover
  the cube more evenly than random ones (balanced when their number is a power of two).
* The references are the paper's named sets (:data:`REFERENCES`), the intuitive weights first:
  every stage scores them beside its directions, on the same trials (common random numbers).
* The confirmation takes the map's best directions by mean suite score on the training suite
  alone (:func:`best_directions`); the held-out suites choose nothing.
* The slice is a square grid in the plane tangent to the sphere at the best confirmed direction
  ``b`` (a gnomonic chart: the point ``(x, y)`` is the direction of ``b + x e1 + y e2``, ``x`` and
  ``y`` from -1 to 1, so its edges lie 45 degrees from ``b`` along each axis): ``e1`` points to the
  intuitive weights, and ``e2`` is the direction orthogonal to both in which the map's best tenth
  of directions spread most (:func:`slice_axes`).
"""

from __future__ import annotations

import numpy as np

from rescuebots.model.weights import NAMED, as_vector, direction

#: The paper's weight sets scored in every stage beside the directions, the reference first.
REFERENCES = ("intuitive", "paper-ga", "paper-ga-nocr")


def reference_weights() -> np.ndarray:
    """The references' weights as the paper gives them, float64 (len(REFERENCES), 7)."""
    return np.array([as_vector(NAMED[n]) for n in REFERENCES])


def directions(n: int, seed: int) -> np.ndarray:
    """The map's ``n`` directions, float64 (n, 7), each of length 1 (see the module docstring).

    The same ``n`` and ``seed`` give the same directions on any machine; the first ``m`` of
    ``n`` are the directions of ``m``.
    """
    import warnings

    from scipy.stats import norm, qmc

    with warnings.catch_warnings():  # scipy warns when n is not a power of two; the settings say so
        warnings.simplefilter("ignore", UserWarning)
        u = qmc.Sobol(d=7, scramble=True, seed=np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, 38])))).random(n)
    return direction(norm.ppf(np.clip(u, 1e-12, 1 - 1e-12)))


def best_directions(mean_S: np.ndarray, k: int) -> np.ndarray:
    """The indices of the ``k`` lowest mean suite scores (the best), best first; ties by index.

    Args:
        mean_S: Each direction's mean suite score on the training suite, (n,).
        k: How many to take (at most n).

    Returns:
        int64 (k,).
    """
    return np.lexsort((np.arange(len(mean_S)), np.asarray(mean_S, dtype=np.float64)))[:k].astype(np.int64)


def _unit_orthogonal(v: np.ndarray, basis: list[np.ndarray]) -> np.ndarray | None:
    for b in basis:
        v = v - (v @ b) * b
    n = float(np.linalg.norm(v))
    return None if n < 1e-9 else v / n


def slice_axes(best: np.ndarray, reference: np.ndarray, spread: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The slice's two axes at the unit direction ``best`` (7,).

    Args:
        best: The slice's centre, a unit vector.
        reference: The intuitive weights (any length): ``e1`` is their part orthogonal to ``best``.
        spread: Directions (m, 7) whose spread orthogonal to ``best`` and ``e1`` sets ``e2`` (its
            first principal axis).

    Returns:
        ``(e1, e2)``, unit vectors orthogonal to ``best`` and to each other. Where ``reference`` or
        ``spread`` leaves an axis undefined (the reference is ``best``'s direction, the spread is
        nil), the coordinate axis least aligned with those chosen is taken.
    """
    chosen = [best]
    axes = np.eye(7)
    e1 = _unit_orthogonal(np.asarray(reference, dtype=np.float64), chosen)
    if e1 is None:
        e1 = _unit_orthogonal(axes[int(np.argmin(np.abs(best)))], chosen)
    chosen.append(e1)
    e2 = None
    s = np.asarray(spread, dtype=np.float64).reshape(-1, 7)
    if s.shape[0] >= 2:
        r = s - np.outer(s @ best, best) - np.outer(s @ e1, e1)
        r = r - r.mean(axis=0)
        if float(np.abs(r).max()) > 1e-9:
            top = np.linalg.svd(r, full_matrices=False)[2][0]
            e2 = _unit_orthogonal(top * (1.0 if top[int(np.argmax(np.abs(top)))] > 0 else -1.0), chosen)
    if e2 is None:
        scores = np.abs(axes @ best) + np.abs(axes @ e1)
        e2 = _unit_orthogonal(axes[int(np.argmin(scores))], chosen)
    return e1, e2  # type: ignore[return-value]


def slice_grid(best: np.ndarray, e1: np.ndarray, e2: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The slice's ``n`` x ``n`` directions.

    Returns:
        ``(W, xy)``: the unit directions, float64 (n * n, 7), row by row (``y`` slowest), and each
        one's chart coordinates ``(x, y)``, float64 (n * n, 2).
    """
    c = np.linspace(-1.0, 1.0, n)
    xy = np.array([(x, y) for y in c for x in c])
    return direction(best[None, :] + xy[:, :1] * e1[None, :] + xy[:, 1:] * e2[None, :]), xy


def chart(point: np.ndarray, best: np.ndarray, e1: np.ndarray, e2: np.ndarray) -> tuple[float, float] | None:
    """Where the direction of ``point`` lies on the slice's chart, or None when it is 90 degrees or
    more from ``best`` (off the chart's hemisphere)."""
    p = direction(np.asarray(point, dtype=np.float64))
    h = float(p @ best)
    if h <= 1e-9:
        return None
    return float(p @ e1) / h, float(p @ e2) / h
