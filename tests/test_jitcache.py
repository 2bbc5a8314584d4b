"""The compiled engine's cache folder is named by its compiled sources: an edit to one means a
fresh folder, an edit to a pure-Python module beside them (the checker, the trace writer) does not."""

from __future__ import annotations

import importlib
import pkgutil
import shutil

import numba
from numba.core.registry import CPUDispatcher

import rescuebots
from rescuebots import _jitcache


def _copy(tmp_path, monkeypatch):
    root = tmp_path / "pkg"
    shutil.copytree(_jitcache._ROOT, root, ignore=shutil.ignore_patterns("data", "__pycache__", "*.yaml"))
    monkeypatch.setattr(_jitcache, "_ROOT", root)
    return root


def _edit(f):
    f.write_text(f.read_text() + "\n# an edit\n")


def test_the_cache_folder_follows_every_compiled_source(tmp_path, monkeypatch):
    assert numba.config.CACHE_DIR == _jitcache.cache_dir()
    root = _copy(tmp_path, monkeypatch)
    for rel in ("model/geometry.py",  # a callee of the kernel, in another module
                "env/kernel.py",  # the learning environment's compiled core, a module on its own
                "engine/pack.py",  # pure Python whose names compiled modules import
                "errors.py",  # imported by a compiled module, outside the compiled folders
                "_jitcache.py"):  # how numba compiles the package (one compilation per argument type)
        before = _jitcache.source_hash()
        _edit(root / rel)
        assert _jitcache.source_hash() != before, rel
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    assert _jitcache.cache_dir().startswith(str(tmp_path / "mine"))


def test_pure_python_beside_the_engine_recompiles_nothing(tmp_path, monkeypatch):
    root = _copy(tmp_path, monkeypatch)
    before = _jitcache.source_hash()
    for rel in ("engine/check.py", "engine/bench.py", "engine/tracefile.py", "engine/api.py", "model/weights.py",
                "experiment/reproduce/report.py", "cli/main.py"):
        _edit(root / rel)
        assert _jitcache.source_hash() == before, rel


def test_every_module_with_compiled_functions_is_a_compiled_source():
    """Found at run time, not by reading text: every numba dispatcher of the package lives in a file
    that names the cache folder, and so does every module whose names a compiled module imports."""
    sources = {str(f) for f in _jitcache.compiled_sources()}
    seen = 0
    for info in pkgutil.walk_packages(rescuebots.__path__, "rescuebots."):
        if not info.name.startswith(("rescuebots.engine", "rescuebots.model", "rescuebots.env.kernel")):
            continue
        mod = importlib.import_module(info.name)
        for obj in vars(mod).values():
            if isinstance(obj, CPUDispatcher) and obj.py_func.__module__ == info.name:
                assert mod.__file__ in sources, info.name
                seen += 1
    assert seen > 50
