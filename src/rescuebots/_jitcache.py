"""Where numba keeps the compiled engine: a folder named by a hash of every compiled source.

numba checks only the file of each cached function, so editing a callee in another module leaves
stale machine code in its callers (the engine is many modules). Pointing ``numba.config.CACHE_DIR``
at a folder named by a hash of all the compiled sources and the numba version, before any of them
is imported, makes a changed source mean a fresh folder: never stale code, and no cache to clear
by hand.

The compiled sources (:func:`compiled_sources`) are the modules of :data:`COMPILED` that define
compiled code (a numba decorator, a jitclass or a structref), and every module of the package they
import, transitively: whatever a compiled function can read (a constant, a callee) is in the hash.
The pure-Python modules beside them that no compiled module imports (the checker, the benchmark,
the trace writer, the Python API, the scenario schema) are not, so editing them recompiles nothing. The folder lies under ``$NUMBA_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/rescuebots``
(``~/.cache/rescuebots``). Imported first by :mod:`rescuebots.model` and :mod:`rescuebots.engine` (which
:mod:`rescuebots.env.kernel` imports before it compiles anything).
"""

from __future__ import annotations

import hashlib
import os
import re
from pathlib import Path

import numba

_ROOT = Path(__file__).parent
#: The folders (and single modules) that hold compiled (cached) functions.
COMPILED = ("engine", "model", "env/kernel.py")


#: Words that mark a module as defining compiled code (a decorator, a jitclass, a structref): a
#: module whose text has one is a compiled source (one that merely mentions one is hashed too, harmlessly).
_COMPILES = ("njit", "@jit", "jit(", "jitclass", "structref", "overload", "intrinsic", "register_jitable", "vectorize", "cfunc")
#: The package's imports: ``from X import a, b`` (absolute or relative, parenthesised or not) and ``import X``.
_FROM = re.compile(r"^[ \t]*from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n]*)", re.M)
_IMPORT = re.compile(r"^\s*import\s+(rescuebots[\w.]*)", re.M)


def _modules() -> dict[str, Path]:
    """Every module of the package by its dotted name (``rescuebots.engine.kernel``; a package by its own name)."""
    out = {}
    for dirpath, dirs, files in os.walk(_ROOT):
        dirs[:] = [d for d in dirs if d not in ("__pycache__", "data")]  # no module lives in the shipped scenario files
        rel = os.path.relpath(dirpath, _ROOT)
        pkg = "rescuebots" if rel == "." else "rescuebots." + rel.replace(os.sep, ".")
        for name in files:
            if name.endswith(".py"):
                out[pkg if name == "__init__.py" else f"{pkg}.{name[:-3]}"] = Path(dirpath, name)
    return out


def _imports(text: str, dotted: str, is_package: bool, modules: dict[str, Path]) -> set[str]:
    """The package's modules that a module (``dotted``, its source ``text``) names in its imports:
    ``from rescuebots.a.b import c`` names ``a/b.py``, and ``a/b/c.py`` if ``c`` is a module. The
    packages on the way (``a/__init__.py``) are imported too, but compiled code cannot read their
    names unless it imports from them, which names them."""
    here = dotted.split(".") + (["_"] if is_package else [])  # relative imports start from the module's package
    found: set[str] = set(_IMPORT.findall(text))
    for src, names in _FROM.findall(text):
        if src.startswith("."):
            dots = len(src) - len(src.lstrip("."))
            src = ".".join(here[:-dots] + ([src.lstrip(".")] if src.lstrip(".") else []))
        if not src.startswith("rescuebots"):
            continue
        found.add(src)
        for name in re.findall(r"[A-Za-z_]\w*", re.sub(r"#[^\n]*", "", names)):
            found.add(f"{src}.{name}")  # a name may be a module: ``from rescuebots.engine import kernel``
    return {m for m in found if m in modules}


def _compiled() -> dict[Path, bytes]:
    """Each compiled source (see :func:`compiled_sources`) and its bytes, each file read once."""
    modules = _modules()
    roots = tuple(str(_ROOT / e) for e in COMPILED)
    raw = {m: f.read_bytes() for m, f in modules.items() if str(f).startswith(roots)}
    text = {m: b.decode("utf-8") for m, b in raw.items()}
    todo = [m for m, s in text.items() if any(w in s for w in _COMPILES)]
    seen: set[str] = set()
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        if m not in text:  # a module outside the compiled folders that a compiled one imports
            raw[m] = modules[m].read_bytes()
            text[m] = raw[m].decode("utf-8")
        todo.extend(_imports(text[m], m, modules[m].name == "__init__.py", modules) - seen)
    return {modules[m]: raw[m] for m in sorted(seen, key=lambda m: modules[m])}


def compiled_sources() -> list[Path]:
    """The files whose text names the cache folder: the modules of :data:`COMPILED` that define
    compiled code, and every module of the package they import, transitively; sorted."""
    return list(_compiled())


def source_hash() -> str:
    """A short hash of the numba version, this module and every compiled source (:func:`compiled_sources`)."""
    h = hashlib.sha256(numba.__version__.encode())
    h.update((_ROOT / "_jitcache.py").read_bytes())  # this module changes how numba compiles (one_compilation_per_type)
    for f, data in _compiled().items():
        h.update(f.relative_to(_ROOT).as_posix().encode())
        h.update(data)
    return h.hexdigest()[:16]


def cache_dir() -> str:
    """The cache folder for these sources."""
    base = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "rescuebots")
    return os.path.join(base, f"numba-{source_hash()}")


numba.config.CACHE_DIR = cache_dir()


def _plain(t):
    """Type ``t`` as compiled code receives it: a literal (a constant passed, ``EV_DROP``, ``-1``,
    ``True``) as its plain type; a string literal (an allocation policy's key,
    :mod:`rescuebots.engine.phases.allocation`) kept, since the engine is compiled per key."""
    from numba.core import types

    return t if isinstance(t, types.StringLiteral) else types.unliteral(t)


def one_compilation_per_type() -> bool:
    """Make numba compile each of the package's functions once per set of argument types, not once
    per constant a caller passes.

    numba types an integer or boolean constant passed to a compiled function as a literal, and
    compiles the function again for each literal: measured on a first ``run_mission``, the event
    logger was compiled 20 times and 15 more functions twice (a transport helper of 52 s among
    them), about 35 compilations of 193 for nothing (the values are the same either way, so no
    result changes). Called at import; returns False (and changes nothing) if numba's dispatcher
    moved. Functions outside the package are left as numba compiles them.
    """
    from numba.core import dispatcher

    orig = getattr(dispatcher.Dispatcher, "get_call_template", None)
    if orig is None:
        return False
    if getattr(orig, "_one_per_type", False):
        return True

    def get_call_template(self, args, kws):
        if (getattr(self.py_func, "__module__", None) or "").startswith("rescuebots."):
            args = tuple(_plain(a) for a in args)
            kws = {k: _plain(v) for k, v in kws.items()}
        return orig(self, args, kws)

    get_call_template._one_per_type = True
    dispatcher.Dispatcher.get_call_template = get_call_template
    return True


one_compilation_per_type()
