"""A newcomer's first run: the compilation is announced before it starts and timed after it."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

#: The repository (the subprocess runs from it).
_ROOT = Path(__file__).resolve().parents[2]
#: The CLI as a user runs it (``rescuebots run cart``); at its exit, every compiled function of the
#: package with more than one compiled signature is written to the file ``$SIGNATURES_LOG`` names.
_RUN = """
import atexit, gc, os, sys
from numba.core.registry import CPUDispatcher

def _several():
    out = []
    for o in gc.get_objects():
        if isinstance(o, CPUDispatcher) and (o.py_func.__module__ or "").startswith("rescuebots."):
            if len(o.signatures) > 1:
                out.append(o.py_func.__module__ + "." + o.py_func.__qualname__ + " " + str(len(o.signatures)))
    open(os.environ["SIGNATURES_LOG"], "w").write("\\n".join(out))

atexit.register(_several)
from rescuebots.cli.main import main
sys.exit(main(sys.argv[1:]))
"""


def test_the_first_run_says_it_compiles_and_a_later_run_does_not(tmp_path):
    """The session runs this test first (see conftest). On a fresh machine (CI) the engine's cache
    is cold: the first run compiles it into the cache every later test uses, so the suite pays
    for one compilation, not two. Where the cache is warm already, the test compiles into a cache
    of its own, to see the first run as a newcomer does. The run also shows that numba compiles each
    of the package's functions once (:func:`rescuebots._jitcache.one_compilation_per_type`)."""
    from rescuebots.engine.api import engine_compiled

    env = dict(os.environ)
    if engine_compiled():
        env["NUMBA_CACHE_DIR"] = str(tmp_path / "cache")  # an empty cache: a fresh install
    several = tmp_path / "several.txt"
    env["SIGNATURES_LOG"] = str(several)
    cmd = [sys.executable, "-c", _RUN, "run", "cart"]
    first = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900, cwd=_ROOT)
    assert first.returncode == 0, first.stderr
    # each function compiled once: a constant passed (an event's kind, -1) is no new signature; only
    # the hook a policy lacks, called with each hook's arguments, has several
    assert [n for n in several.read_text().split("\n") if n and ".allocation._nothing " not in n] == []
    assert "compiling the mission engine (first run only" in first.stderr
    assert "compiled in" in first.stderr
    assert first.stderr.index("compiling") < first.stderr.index("compiled in")
    # the notice's expectation holds: the functions it counts while compiling, against those it announced
    from rescuebots.cli.common import COMPILE_FUNCTIONS

    lines = re.findall(r"compiling: function (\d+) of about (\d+), ", first.stderr)
    assert len(lines) >= 5 and all(int(m) == COMPILE_FUNCTIONS for _, m in lines)
    assert [int(n) for n, _ in lines] == sorted(int(n) for n, _ in lines)
    n = int(re.search(r"compiled in \d+ s \((\d+) functions\)", first.stderr).group(1))
    assert 0.8 * COMPILE_FUNCTIONS <= n <= 1.25 * COMPILE_FUNCTIONS, (n, COMPILE_FUNCTIONS)
    again = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900, cwd=_ROOT)
    assert again.returncode == 0 and "compiling" not in again.stderr, again.stderr


def test_json_output_stays_machine_readable_on_a_cold_cache(monkeypatch, capsys):
    import json

    from rescuebots.cli.main import main
    from rescuebots.engine import api

    monkeypatch.setattr(api, "engine_compiled", lambda: False)  # as on a fresh install
    assert main(["run", "cart", "--json"]) == 0
    out = capsys.readouterr()
    assert out.err == "" and json.loads(out.out)["scenario"] == "cart"
    assert main(["run", "cart"]) == 0
    assert "compiling the mission engine" in capsys.readouterr().err


def test_engine_compiled_tells_a_cold_cache_from_a_warm_one(tmp_path):
    code = "from rescuebots.engine.api import engine_compiled; print(engine_compiled())"
    cold = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "empty")))
    assert cold.stdout.strip() == "False"
    from rescuebots.engine.api import engine_compiled, warm_up

    warm_up()
    assert engine_compiled()
