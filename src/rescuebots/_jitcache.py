"""Where numba keeps the compiled engine: a folder named by a hash of every compiled source.

numba checks only the file of each cached function, so editing a callee in another module leaves
stale machine code in its callers (the engine is many modules). Pointing ``numba.config.CACHE_DIR``
at a folder named by a hash of all the compiled sources and the numba version, before any of them
is imported, makes a changed source mean a fresh folder: never stale code, and no cache to clear
by hand. The folder lies under ``$NUMBA_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/rescuebots``
(``~/.cache/rescuebots``). Imported first by :mod:`rescuebots.model` and :mod:`rescuebots.engine` (which
:mod:`rescuebots.env.kernel` imports before it compiles anything).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba

_ROOT = Path(__file__).parent
#: The folders (and single modules) that hold compiled (cached) functions.
COMPILED = ("engine", "model", "env/kernel.py")


def source_hash() -> str:
    """A short hash of the numba version and every module of the compiled folders and modules."""
    h = hashlib.sha256(numba.__version__.encode())
    for entry in COMPILED:
        p = _ROOT / entry
        for f in [p] if p.is_file() else sorted(p.rglob("*.py")):
            h.update(f.relative_to(_ROOT).as_posix().encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def cache_dir() -> str:
    """The cache folder for these sources."""
    base = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "rescuebots")
    return os.path.join(base, f"numba-{source_hash()}")


numba.config.CACHE_DIR = cache_dir()
