"""Fuzz the scenario and weight loaders and the command line with random and mutated inputs
(hand-run; RELIABILITY.md). Anything but the package's own one-line error is a finding.

    python reliability/fuzz_inputs.py [--inputs 100000] [--cli 3000] [--seed 0]
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import io
import json
import os
import random
import tempfile
import traceback

from rescuebots.cli.main import main as cli
from rescuebots.errors import RescueError
from rescuebots.model.io import parse_text, scenario_from_data, to_data
from rescuebots.model.weights import weights_from_data
from rescuebots.scenarios.generator import make_cart

ATOMS = [None, True, False, 0, -1, 1, 2.5, -3.7, 1e308, -1e308, float("nan"), float("inf"), "", "push", "x" * 40, "grip", [], {}, [1, 2], {"a": 1}]
WORDS = ["run", "evaluate", "scenarios", "validate", "show", "schema", "list", "runs", "report", "cart", "smoke-00",
         "smoke", "nope", "--suite", "--weights", "--trials", "--seed", "--json", "--store", "--out", "--no-conflicts",
         "intuitive", "-1", "0", "2", "x.yaml", "--bogus", "--count", "--help", "generate", "export", "--no-python"]


def paths(d, prefix=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield (*prefix, k)
            yield from paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield (*prefix, i)
            yield from paths(v, (*prefix, i))


def mutate(rng, d, all_paths):
    d = copy.deepcopy(d)
    for _ in range(rng.randint(1, 4)):
        path = rng.choice(all_paths)
        node = d
        try:
            for p in path[:-1]:
                node = node[p]
            op = rng.random()
            if op < 0.3:
                del node[path[-1]]
            elif op < 0.8:
                node[path[-1]] = rng.choice(ATOMS) if rng.random() < 0.7 else rng.uniform(-1e3, 1e3)
            elif isinstance(node, list):
                node.append(copy.deepcopy(node[path[-1]]))
            elif isinstance(node, dict):
                node["extra" + str(rng.randint(0, 9))] = rng.choice(ATOMS)
        except (KeyError, IndexError, TypeError):
            pass
    return d


def random_text(rng):
    alphabet = "abcdefghij:{}[],-\n \t\"'0123456789.#&*!|>%@`\\\x00é"
    return "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 200)))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--inputs", type=int, default=100_000)
    ap.add_argument("--cli", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    cart = to_data(make_cart()) | {"name": "cart"}
    all_paths = list(paths(cart))
    counts = {"text": 0, "mutated": 0, "weights": 0, "cli": 0, "valid": 0, "our_error": 0, "findings": 0}
    findings = []
    for i in range(a.inputs):
        kind = ("text", "mutated", "mutated", "weights")[i % 4]
        counts[kind] += 1
        try:
            if kind == "text":
                name = rng.choice(["f.yaml", "f.json"])
                scenario_from_data(parse_text(random_text(rng), name), name)
            elif kind == "mutated":
                scenario_from_data(mutate(rng, cart, all_paths), "m.yaml")
            else:
                weights_from_data(rng.choice([mutate(rng, {"distance": 1, "velocity": 0, "angle": 0, "effort": 0, "priority": 0,
                                                          "cost": 0, "obstacles": 0}, [(k,) for k in "distance velocity angle effort priority cost obstacles".split()]),
                                              [rng.choice(ATOMS) for _ in range(rng.randint(0, 9))], rng.choice(ATOMS)]), "w.yaml")
            counts["valid"] += 1
        except RescueError as e:
            counts["our_error"] += 1
            if "\n" in str(e):
                findings.append(("multi-line", str(e)[:200]))
        except Exception:  # noqa: BLE001 - a finding
            findings.append((kind, traceback.format_exc().splitlines()[-1]))
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as d:
        os.chdir(d)
        for _ in range(a.cli):
            argv = [rng.choice(WORDS) for _ in range(rng.randint(0, 6))]
            counts["cli"] += 1
            err, out = io.StringIO(), io.StringIO()
            try:
                with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
                    code = cli(argv)
                if code not in (0, 1, 2) or "Traceback" in err.getvalue():
                    findings.append(("cli", " ".join(argv), code))
            except BaseException as e:  # noqa: BLE001 - a finding
                findings.append(("cli-raised", " ".join(argv), repr(e)[:200]))
        os.chdir(cwd)
    counts["findings"] = len(findings)
    print(json.dumps({"counts": counts, "findings": findings[:20]}, indent=1))


if __name__ == "__main__":
    main()
