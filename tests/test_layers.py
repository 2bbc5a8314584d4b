"""Data flows one way: scenario -> engine -> scores -> optimiser / experiment -> report. No module
imports a layer above its own, at the top of the file or inside a function."""

from __future__ import annotations

import ast
from pathlib import Path

import rescuebots

SRC = Path(rescuebots.__file__).parent

#: What each layer may import of the package (beyond itself and the leaves: errors, fileio, _jitcache).
ALLOWED = {
    "model": set(),
    "scenarios": {"model"},
    "engine": {"model"},
    "env": {"model", "engine", "scenarios"},
    "store": {"model"},
    "optim": {"model", "scenarios", "engine", "store"},
    "formatting": {"scenarios"},
    "viz": {"model", "scenarios", "engine", "formatting"},
    "experiment": {"model", "scenarios", "engine", "store", "optim", "formatting", "viz"},
}
LEAVES = {"errors", "fileio", "_jitcache"}
#: The engine's tools that load the shipped scenarios by name (the determinism checker, the benchmark's suites).
ENGINE_TOOLS = {"engine/check.py", "engine/bench.py"}


def _imports():
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC)
        layer = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("rescuebots."):
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names if a.name.startswith("rescuebots.")]
            for name in names:
                yield rel.as_posix(), layer, name.split(".")[1], node.lineno


def test_no_layer_imports_one_above_it():
    seen = list(_imports())
    assert any(layer == "experiment" and other == "engine" for _, layer, other, _ in seen)  # the scan sees imports
    against = []
    for where, layer, other, line in seen:
        if layer not in ALLOWED or other == layer or other in LEAVES:
            continue
        if where in ENGINE_TOOLS and other == "scenarios":
            continue
        if other not in ALLOWED[layer]:
            against.append(f"{where}:{line} imports rescuebots.{other}")
    assert not against, "imports against the flow: " + "; ".join(against)
