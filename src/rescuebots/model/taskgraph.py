"""The task graph and its priorities (the paper's section 3.2, equation 1; MODEL.md section 5).

Parts are nodes; an edge joins two parts that connect. Every node starts with priority ``P``, so
the graph holds ``N * P``. When a part is delivered it leaves the graph and each of its ``k``
remaining neighbours gets ``P_done / k`` added; a delivered node with no remaining neighbour is a
sink and its priority leaves the system. Invariant: the remaining priorities plus what the sinks
took always sum to ``N * P`` (up to floating-point rounding).

:func:`deliver` is the compiled rule the engine applies; :class:`TaskGraph` wraps it for Python.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np
from numba import njit

if TYPE_CHECKING:
    from rescuebots.model.scenario import Scenario


def adjacency(n: int, edges: Sequence[tuple[int, int]]) -> tuple[np.ndarray, np.ndarray]:
    """Compressed adjacency of an undirected graph.

    Args:
        n: Number of nodes.
        edges: Pairs of node indices.

    Returns:
        ``(ptr, idx)``: int64 arrays of shapes (n + 1,) and (2 * len(edges),); the neighbours of
        node ``j`` are ``idx[ptr[j]:ptr[j + 1]]``, in ascending order.
    """
    nbrs: list[list[int]] = [[] for _ in range(n)]
    for a, b in edges:
        nbrs[a].append(b)
        nbrs[b].append(a)
    ptr = np.zeros(n + 1, dtype=np.int64)
    for j in range(n):
        ptr[j + 1] = ptr[j] + len(nbrs[j])
    idx = np.array([b for row in nbrs for b in sorted(row)], dtype=np.int64)
    return ptr, idx


@njit(cache=True)
def deliver(priority: np.ndarray, remaining: np.ndarray, ptr: np.ndarray, idx: np.ndarray, j: int) -> float:
    """Apply equation 1 for the delivery of node ``j``, in place.

    Args:
        priority: float64 (n,), current priorities; ``priority[j]`` becomes 0.
        remaining: bool (n,), nodes still in the graph; ``remaining[j]`` becomes False.
        ptr, idx: The graph's compressed adjacency (see :func:`adjacency`).
        j: The delivered node.

    Returns:
        The priority that left the system at a sink (0.0 when it flowed to neighbours).
    """
    remaining[j] = False
    p = priority[j]
    priority[j] = 0.0
    k = 0
    for e in range(ptr[j], ptr[j + 1]):
        if remaining[idx[e]]:
            k += 1
    if k == 0:
        return p
    share = p / k
    for e in range(ptr[j], ptr[j + 1]):
        if remaining[idx[e]]:
            priority[idx[e]] += share
    return 0.0


class TaskGraph:
    """Priorities of a scenario's parts, for use from Python.

    Args:
        n: Number of parts.
        edges: Pairs of part indices.
        initial: The initial priority ``P`` of every node.
    """

    def __init__(self, n: int, edges: Sequence[tuple[int, int]], initial: float = 1.0) -> None:
        self.n = n
        self.initial = float(initial)
        self.ptr, self.idx = adjacency(n, edges)
        self.priority = np.full(n, self.initial, dtype=np.float64)
        self.remaining = np.ones(n, dtype=np.bool_)
        self.sunk = 0.0

    @classmethod
    def from_scenario(cls, s: "Scenario") -> "TaskGraph":
        """The task graph of a scenario, with its initial priority."""
        index = {p.id: j for j, p in enumerate(s.parts)}
        return cls(len(s.parts), [(index[a], index[b]) for a, b in s.edges], s.priority)

    def deliver(self, j: int) -> float:
        """Deliver part ``j``; returns the amount sunk (see :func:`deliver`)."""
        if not self.remaining[j]:
            raise ValueError(f"part {j} was already delivered")
        sunk = deliver(self.priority, self.remaining, self.ptr, self.idx, j)
        self.sunk += sunk
        return sunk

    def neighbours(self, j: int) -> np.ndarray:
        """Indices of the neighbours of ``j`` (delivered ones included)."""
        return self.idx[self.ptr[j] : self.ptr[j + 1]]

    @property
    def total(self) -> float:
        """Remaining priorities plus the sinks' take: always ``n * P``."""
        return float(self.priority[self.remaining].sum() + self.sunk)
