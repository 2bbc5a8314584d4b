"""How numbers and levels read in reports and figures: below both the experiments and the pictures,
so that each imports it and neither imports the other."""

from __future__ import annotations

from typing import Any

import numpy as np


def percent(share: float, digits: int = 1) -> str:
    """A share (0 to 1) as a percentage that never rounds to a whole it is not: ``100%`` only when
    every mission counted (``share == 1``), ``0%`` only when none did; otherwise as many decimals
    beyond ``digits`` as keep it off 100 and 0 (0.9996 is "99.96%", not "100.0%")."""
    if not np.isfinite(share):
        return "nan"
    if share >= 1.0:
        return "100%"
    if share <= 0.0:
        return "0%"
    d = digits
    while d < 6 and (round(100 * share, d) >= 100 or round(100 * share, d) <= 0):
        d += 1
    return f"{100 * share:.{d}f}%"


def level_text(v: Any, factor: str | None = None) -> str:
    """A level as the report writes it (None: ``global`` for a range, else ``none``; a composition: its shares)."""
    if v is None:
        return "global" if factor == "communication.range" else "none"
    if isinstance(v, dict):  # a composition, in the types' own order (a store keeps mappings sorted)
        from rescuebots.scenarios.generator import ROBOT_TYPES

        return " ".join(f"{k} {v[k]:g}" for k in ROBOT_TYPES if k in v)
    if isinstance(v, float):
        return f"{v:g}"
    return str(v).lower() if isinstance(v, bool) else str(v)
