"""The compiled engine's cache folder is named by its sources: an edit anywhere means a fresh folder."""

from __future__ import annotations

import shutil

import numba

from rescuebots import _jitcache


def test_the_cache_folder_follows_every_compiled_source(tmp_path, monkeypatch):
    assert numba.config.CACHE_DIR == _jitcache.cache_dir()
    root = tmp_path / "pkg"
    for folder in _jitcache.COMPILED:
        shutil.copytree(_jitcache._ROOT / folder, root / folder)
    monkeypatch.setattr(_jitcache, "_ROOT", root)
    before = _jitcache.source_hash()
    callee = root / "model" / "geometry.py"  # a callee of the kernel, in another module
    callee.write_text(callee.read_text() + "\n# an edit\n")
    assert _jitcache.source_hash() != before
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    assert _jitcache.cache_dir().startswith(str(tmp_path / "mine"))
