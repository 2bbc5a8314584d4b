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
    "runs": {"model", "scenarios", "engine", "store"},
    "optim": {"model", "scenarios", "engine", "store", "runs"},
    "formatting": {"scenarios"},
    "viz": {"model", "scenarios", "engine", "formatting"},
    "experiment": {"model", "scenarios", "engine", "store", "runs", "optim", "formatting", "viz"},
}
LEAVES = {"errors", "fileio", "_jitcache"}
#: The engine's tools that load the shipped scenarios by name (the determinism checker, the benchmark's suites).
ENGINE_TOOLS = {"engine/check.py", "engine/bench.py"}


def _package_imports(path: Path):
    """Every module of the package that ``path`` imports (top-level or inside a function), with its line."""
    for node in ast.walk(ast.parse(path.read_text())):
        names = []
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("rescuebots."):
            names = [node.module]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names if a.name.startswith("rescuebots.")]
        for name in names:
            yield name, node.lineno


def _imports():
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC)
        layer = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        for name, line in _package_imports(path):
            yield rel.as_posix(), layer, name.split(".")[1], line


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


#: Files that import each other today, each loop with its reason (a new loop fails the test below).
KNOWN_CIRCLES = {
    frozenset({"model/geometry.py", "model/grid.py", "model/scenario.py"}),  # validation asks geometry and the grid
}


def _module_imports() -> dict[str, set[str]]:
    files = {p.relative_to(SRC).as_posix(): p for p in SRC.rglob("*.py")}
    graph: dict[str, set[str]] = {f: set() for f in files}
    for rel, path in files.items():
        for name, _ in _package_imports(path):
            target = "/".join(name.split(".")[1:]) + ".py"  # a module (a package's __init__ only hands names on)
            if target in graph and target != rel:
                graph[rel].add(target)
    return graph


def _circles(graph: dict[str, set[str]]) -> list[frozenset[str]]:
    """The strongly connected groups of more than one file (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[frozenset[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on.discard(w)
                group.add(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(frozenset(group))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_new_circle_of_imports():
    graph = _module_imports()
    assert "engine/records.py" in graph["engine/state.py"]  # the scan resolves module paths
    new = [sorted(c) for c in _circles(graph) if c not in KNOWN_CIRCLES]
    assert not new, f"files that import each other (break the loop, or list it with its reason): {new}"
