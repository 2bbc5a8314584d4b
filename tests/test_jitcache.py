"""The compiled engine's cache folder is named by its sources: an edit anywhere means a fresh folder."""

from __future__ import annotations

import shutil

import numba

from rescuebots import _jitcache


def test_the_cache_folder_follows_every_compiled_source(tmp_path, monkeypatch):
    assert numba.config.CACHE_DIR == _jitcache.cache_dir()
    root = tmp_path / "pkg"
    for entry in _jitcache.COMPILED:
        src = _jitcache._ROOT / entry
        (root / entry).parent.mkdir(parents=True, exist_ok=True)
        if src.is_file():
            shutil.copy(src, root / entry)
        else:
            shutil.copytree(src, root / entry)
    monkeypatch.setattr(_jitcache, "_ROOT", root)
    before = _jitcache.source_hash()
    callee = root / "model" / "geometry.py"  # a callee of the kernel, in another module
    callee.write_text(callee.read_text() + "\n# an edit\n")
    assert _jitcache.source_hash() != before
    again = _jitcache.source_hash()
    env = root / "env" / "kernel.py"  # the learning environment's compiled core, a module on its own
    env.write_text(env.read_text() + "\n# an edit\n")
    assert _jitcache.source_hash() != again
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    assert _jitcache.cache_dir().startswith(str(tmp_path / "mine"))
