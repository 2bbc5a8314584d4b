"""The engine stays readable: no function over 100 lines, none with more than 12 parameters.

The mission state and the batches travel as records (:mod:`rescuebots.engine.fields`), and a
phase's helper takes the mission's handle ``mb`` rather than its groups one by one, so that a
signature says what a function needs without a list of arrays to keep in order.
"""

from __future__ import annotations

import ast
from pathlib import Path

import rescuebots

SRC = Path(rescuebots.__file__).parent
#: The compiled code: the engine and the learning environment's batch core.
CHECKED = sorted((SRC / "engine").rglob("*.py")) + [SRC / "env" / "kernel.py"]
MAX_LINES = 100
MAX_PARAMETERS = 12


def _functions():
    for path in CHECKED:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                a = node.args
                n = len(a.posonlyargs) + len(a.args) + len(a.kwonlyargs) + (a.vararg is not None) + (a.kwarg is not None)
                yield f"{path.relative_to(SRC)}:{node.name}", node.end_lineno - node.lineno + 1, n


def test_the_check_sees_the_engine():
    names = {name for name, _, _ in _functions()}
    assert "engine/state.py:new_mission" in names and "engine/mission.py:advance" in names and len(names) > 200


def test_no_engine_function_is_over_100_lines():
    long = sorted((lines, name) for name, lines, _ in _functions() if lines > MAX_LINES)
    assert not long, f"split these (lines, function): {long}"


def test_no_engine_function_takes_more_than_12_parameters():
    wide = sorted((n, name) for name, _, n in _functions() if n > MAX_PARAMETERS)
    assert not wide, f"group these arguments into a record or the mission's handle (parameters, function): {wide}"


def test_the_engine_tests_mirror_the_engine():
    """Each shipped policy's module has its test file in tests/engine/allocators/ (the driven policy, which
    defines no hook, is tested through the learning environment), and each test file in
    tests/engine/phases/ names a rule of the phases (no file of loose ends)."""
    from rescuebots.engine.allocators.registry import policies

    here = Path(__file__).parent
    modules = {p.module.rsplit(".", 1)[1] for p in policies() if p.listed}
    assert modules == {"immune", "greedy", "auction", "oracle", "cbba", "greedy_claim"}
    missing = sorted(m for m in modules if not (here / "allocators" / f"test_{m}.py").exists())
    assert not missing, f"no test file for the policies: {missing}"
    phases = {p.stem for p in (SRC / "engine" / "phases").glob("*.py")}
    for p in (here / "phases").glob("test_*.py"):
        assert p.stem[5:] in phases | {"knowledge"}, f"{p.name} names no phase module (engine/phases/)"
