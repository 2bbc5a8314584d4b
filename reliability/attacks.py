"""Inputs at and beyond every bound, and structures that attack a reader: shared by the CI tests
(``tests/model/test_bounds.py``, ``tests/reliability/test_fuzz.py``) and the hand-run fuzzer
(``reliability/fuzz_inputs.py``).

The bounds are found by walking the scenario format's own JSON Schema, so a bound added to the
format is attacked without anyone listing it.
"""

from __future__ import annotations

import copy
import math
import random

from rescuebots.model.io import scenario_schema

BASE = {
    "name": "t",
    "goal": {"position": [80.0, 50.0], "radius": 5.0},
    "robots": [{"id": "a", "position": [20.0, 50.0], "heading": 0.0, "speed": 1.0, "capabilities": ["push"], "capacity": 2.0}],
    "parts": [{"id": "p", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"}],
    "communication": {"loss": 0.0},
}


def full_data():
    """A valid scenario with one of everything, so that every field of the schema has a place."""
    d = copy.deepcopy(BASE) | dict(
        obstacles=[{"id": "c", "shape": "circle", "position": [50.0, 20.0], "radius": 3.0},
                   {"id": "r", "shape": "rect", "min": [40.0, 80.0], "max": [45.0, 90.0]}],
        dynamic_obstacles=[{"id": "d", "position": [60.0, 70.0], "radius": 1.0, "speed": 0.5}],
        communication={"loss": 0.0, "range": 50.0, "relay": True},
        faults={"probability": 0.1, "window": [10, 100], "duration": 20},
        edges=[["p", "q"]],
    )
    d["parts"].append({"id": "q", "position": [30.0, 60.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"})
    d["robots"][0]["operating_cost"] = 1.0
    return d


def resolve(schema, node):
    if "$ref" in node:
        return schema["$defs"][node["$ref"].rsplit("/", 1)[1]]
    return node


def walk(schema, node, path, out):
    """Collect (path, keyword, limit, kind) for every bound below ``node``."""
    node = resolve(schema, node)
    for alt in node.get("anyOf", []) + node.get("oneOf", []):
        if alt.get("type") != "null":
            walk(schema, alt, path, out)
    for kw in ("maximum", "exclusiveMaximum", "minimum", "exclusiveMinimum", "maxItems", "minItems", "maxLength"):
        if kw in node:
            out.append((path, kw, node[kw], node.get("type")))
    if node.get("type") == "object" or "properties" in node:
        for k, sub in node.get("properties", {}).items():
            walk(schema, sub, (*path, k), out)
    if "items" in node:
        walk(schema, node["items"], (*path, 0), out)


def bounds():
    schema = scenario_schema()
    out = []
    walk(schema, schema, (), out)
    return out


def place(d, path, value):
    """Set ``path`` in ``d``; False when the data has no place for it (e.g. the other obstacle shape)."""
    node = d
    for p in path[:-1]:
        if isinstance(p, int):
            if not isinstance(node, list) or p >= len(node):
                return False
        elif not isinstance(node, dict):
            return False
        if isinstance(p, str) and p not in node:
            node[p] = {}
        node = node[p]
    node[path[-1]] = value
    return True


def _first_dict(items, default):
    """The first item of a list when it is a mapping, else ``default`` (an earlier attack may have emptied it)."""
    return items[0] if isinstance(items, list) and items and isinstance(items[0], dict) else default


def beyond(d, path, kw, limit, kind, at=False):
    """Put the value one step beyond the bound at ``path`` (with ``at``, on the bound itself);
    False when the data has no place for it here."""
    if path[:2] == ("obstacles", 0) and len(path) > 2 and path[2] in ("min", "max"):
        path = ("obstacles", 1, *path[2:])  # the rectangle
    cur = d
    for p in path:
        try:
            cur = cur[p]
        except (KeyError, IndexError, TypeError):
            cur = None
            break
    if kw in ("maxItems", "minItems"):
        if not isinstance(cur, list) and cur is not None:
            return False
        n = (limit + 1 if kw == "maxItems" else limit - 1) if not at else limit
        if n < 0:
            return False
        proto = (cur or [None])[0] if cur else None
        if path == ("robots",):
            robot = _first_dict(d.get("robots"), BASE["robots"][0])
            items = [dict(copy.deepcopy(robot), id=f"r{i}", position=[5.0 + (i % 20) * 4.0, 5.0 + (i // 20) * 4.0]) for i in range(n)]
        elif path == ("parts",):
            part = _first_dict(d.get("parts"), BASE["parts"][0])
            items = [dict(copy.deepcopy(part), id=f"p{i}", position=[3.0 + (i % 70) * 1.3, 3.0 + (i // 70) * 1.3]) for i in range(n)]
        elif path[-1] == "capabilities":
            items = [f"c{i}" for i in range(n)]
        elif path[-1] == "window":
            items = [1] * n
        elif path == ("protocol", "conflicts"):
            from rescuebots.model.scenario import CONFLICT_DECISIONS

            items = [CONFLICT_DECISIONS[i % len(CONFLICT_DECISIONS)] for i in range(n)]
        elif path[-1] in ("edges",) or (len(path) == 2 and path[0] == "edges"):
            items = [["p", "q"]] * n if path == ("edges",) else ["p"] * n
        elif path[:1] == ("obstacles",) and len(path) == 1:
            items = [{"id": f"o{i}", "shape": "circle", "position": [90.0, 90.0], "radius": 0.1} for i in range(n)]
        elif path[:1] == ("dynamic_obstacles",) and len(path) == 1:
            items = [dict(d["dynamic_obstacles"][0], id=f"d{i}") for i in range(n)]
        elif proto is not None:
            items = [copy.deepcopy(proto) for _ in range(n)]
        else:
            return False
        return place(d, path, items)
    if kw == "maxLength":
        return place(d, path, "x" * (limit + (0 if at else 1)))
    up = kw in ("maximum", "exclusiveMaximum")
    if kind == "integer":
        if kw in ("maximum", "minimum"):
            value = limit if at else limit + (1 if up else -1)
        else:  # exclusive: the bound itself is beyond
            value = limit + (-1 if up else 1) if at else limit
    else:
        toward = math.inf if up else -math.inf
        if kw in ("maximum", "minimum"):
            value = float(limit) if at else math.nextafter(float(limit), toward)
        else:
            value = math.nextafter(float(limit), -toward) if at else float(limit)
    return place(d, path, value)




def structure_attack(rng: random.Random) -> tuple[str, str]:
    """A file's text (and a name whose suffix says YAML or JSON) that attacks the reader's structure:
    deep nesting, long integer literals, complex keys, alias expansion, non-text keys and tags."""
    n = rng.choice([30, 33, 40, 500, 5000, 100000])
    k = rng.randrange(9)
    if k == 0:
        return "f.json", '{"name": "x", "goal": ' + "[" * n + "]" * n + "}"
    if k == 1:
        return "f.yaml", "name: x\ngoal: " + "[" * n + "]" * n + "\n"
    if k == 2:
        return "f.yaml", "".join("  " * i + f"k{i}:\n" for i in range(min(n, 3000))) + "  " * min(n, 3000) + "1\n"
    if k == 3:
        digits = rng.choice([19, 20, 40, 41, 4300, 5000, 100000])
        return rng.choice(["f.json", "f.yaml"]), '{"name": "x", "limits": {"penalty": ' + rng.choice("123456789") + "0" * (digits - 1) + "}}"
    if k == 4:
        key = rng.choice(["[a, b]", "{a: 1}", "[[1]]"])
        return "f.yaml", f"name: x\n? {key}\n: 1\n"
    if k == 5:
        width = rng.choice([2, 5, 10, 20])
        depth = rng.choice([3, 6, 9, 12])
        lines = ["a0: &a0 [" + ",".join(["x"] * width) + "]"]
        for i in range(1, depth):
            lines.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * width) + "]")
        return "f.yaml", "\n".join(lines) + "\n"
    if k == 6:
        return "f.yaml", rng.choice(["1: 2\n", "null: 1\n", "true: 1\n", "1.5: x\n"])
    if k == 7:
        return "f.yaml", "name: x\n" + rng.choice(["a: !!binary aGVsbG8=\n", "a: !!set {x, y}\n", "a: 2020-01-01\n",
                                                    "a: !!python/object:os.system {}\n", "a: !!timestamp 2001-12-14\n"])
    return "f.json", '{"a": ' + '{"b": ' * n + "1" + "}" * n + "}"
