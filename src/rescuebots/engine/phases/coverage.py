"""Each robot's own coverage map (MODEL.md 3; ours: how it is stored), in tiles allocated on first visit.

A robot counts its entries into each ``explore_cell`` cell. Dense, the maps of R robots over a world
that grows with the team are R x cells counts: at 1,000 robots on a 1,581-unit world, 25,281 cells
each, 101 MB to allocate and page in for every mission. A robot enters few of them, so each map
is cut into tiles of :data:`TILE` cells, and a tile takes room in a shared pool only when its robot
first enters one of its cells; reading a cell of a tile never entered gives 0. The counts are the
dense map's, exactly.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: Cells per tile of a coverage map.
TILE = 64


@njit(cache=True)
def tiles(cells: int) -> int:
    """Tiles a map of ``cells`` cells takes."""
    return (cells + TILE - 1) // TILE


@njit(cache=True, error_model="numpy", inline="always")
def visits(rb, r: int, cell: int) -> int:
    """How often robot ``r`` has entered ``cell``."""
    k = rb.vtile[r, cell // TILE]
    return 0 if k < 0 else rb.vpool[k * TILE + cell % TILE]


@njit(cache=True, error_model="numpy")
def enter(rb, r: int, cell: int) -> None:
    """Robot ``r`` enters ``cell``: one visit more (its tile taken from the pool on the first)."""
    tile = cell // TILE
    k = rb.vtile[r, tile]
    if k < 0:
        k = rb.vused[0]
        if (k + 1) * TILE > rb.vpool.shape[0]:
            grown = np.zeros(2 * rb.vpool.shape[0], dtype=np.int32)
            grown[: rb.vpool.shape[0]] = rb.vpool
            rb.vpool = grown
        rb.vused[0] = k + 1
        rb.vtile[r, tile] = k
    rb.vpool[k * TILE + cell % TILE] += 1
