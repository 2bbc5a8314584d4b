"""Writing files atomically: a partial file is never left where a finished one belongs."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable

from rescuebots.errors import RescueError


def atomic_write(path: str | Path, write: Callable[[Path], None], suffix: str = "") -> Path:
    """Call ``write(tmp)`` on a temporary file beside ``path``, then move it into place.

    Args:
        path: The file to produce.
        write: Writes the whole content to the path it is given.
        suffix: Appended to the temporary name (for writers that look at the suffix).

    Raises:
        RescueError: naming ``path`` when the folder cannot be written (full, read-only, missing).
    """
    p = Path(path)
    tmp = p.with_name(p.name + ".part" + suffix)
    try:
        write(tmp)
        os.replace(tmp, p)
    except OSError as e:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise RescueError(f"cannot be written ({e.strerror or e})", source=str(p)) from None
    return p
