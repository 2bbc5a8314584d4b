"""Fuzz the readers, the validator, the engine and the command line with random and mutated inputs
(hand-run; docs/reliability.md). Anything but the package's own one-line error is a finding, and so is
an input that validates and then fails to run.

    python -m reliability.fuzz_inputs [--inputs 100000] [--cli 3000] [--seed 0] [--kinds bounds,structure,run]

Kinds (round-robin over ``--kinds``): ``text`` (random YAML/JSON text), ``mutated`` (the cart
scenario with random mutations), ``weights`` (random weight data), ``bounds`` (a scenario with one
to three fields at or one step beyond a bound of the schema, plus a random mutation; a valid one is
then run), ``structure`` (nesting, long literals, complex keys, aliases, non-text keys and tags,
through the scenario, weight and preset readers), ``run`` (mutated scenarios; every one that
validates is run to the end) and ``specs`` (the shipped quick studies and the compare and reproduce
presets, mutated, written as a file and loaded by the loader the command line uses: it loads, or
it gives our one-line error; a comparison that loads has distinct arms and condition labels, a
study distinct cells; nothing is simulated) and ``outputs`` (a random output folder state beside a
victim folder of the user's: foreign, edited, deleted and linked files, links out, forged and stale
markers, nested outputs, ``.``; then an output folder of some kind is written over it; anything but
the command's own unedited files changed or removed is a finding; see
:mod:`reliability.output_attacks`).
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
import time
import traceback
from pathlib import Path

from rescuebots.cli.main import main as cli
from rescuebots.errors import RescueError
from rescuebots.model.io import parse_text, scenario_from_data, to_data
from rescuebots.model.weights import weights_from_data
from rescuebots.scenarios.generator import make_cart
from reliability.attacks import beyond, bounds, full_data, structure_attack

ATOMS = [None, True, False, 0, -1, 1, 2.5, -3.7, 1e308, -1e308, float("nan"), float("inf"), "", "push", "x" * 40, "grip", [], {}, [1, 2], {"a": 1}]
WORDS = ["run", "evaluate", "scenarios", "validate", "show", "schema", "list", "runs", "report", "cart", "smoke-00",
         "smoke", "nope", "--suite", "--weights", "--trials", "--seed", "--json", "--store", "--out", "--no-conflicts",
         "intuitive", "-1", "0", "2", "x.yaml", "--bogus", "--count", "--help", "generate", "export", "--no-python",
         "--trial", "2147483648", "9223372036854775808", "--dask", "nonsense", "--experiment"]
KINDS = ("text", "mutated", "weights", "bounds", "structure", "run", "specs", "outputs")
#: Values a study or preset file might plausibly hold by mistake (pairs out of order, empty lists,
#: markup, names with spaces, the held-out suite, factor names as values).
SPEC_ATOMS = ["abc", "x y", "[/b]", "[bold]x", [5, 2], [3, 3], [0, 0], [1, 1000], [], [None], [0.1, 0.1000001], ["chain"],
              ["nosuch"], {"pusher": 1}, {"pusher": 1, "gripper": 0}, "smoke", "test50", "paper50", "cart", "intuitive", "greedy",
              "team.size", "communication.range", "compare-paper", "quick", 10**6, 2**63, 1e6, 0.5, 25, 3]
WEIGHT_BASE = {"distance": 1, "velocity": 0, "angle": 0, "effort": 0, "priority": 0, "cost": 0, "obstacles": 0}


def paths(d, prefix=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield (*prefix, k)
            yield from paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield (*prefix, i)
            yield from paths(v, (*prefix, i))


def mutate(rng, d, all_paths, times=(1, 4), atoms=None):
    atoms = atoms or ATOMS
    d = copy.deepcopy(d)
    for _ in range(rng.randint(*times)):
        path = rng.choice(all_paths)
        node = d
        try:
            for p in path[:-1]:
                node = node[p]
            op = rng.random()
            if op < 0.3:
                del node[path[-1]]
            elif op < 0.8:
                node[path[-1]] = copy.deepcopy(rng.choice(atoms)) if rng.random() < 0.7 else rng.uniform(-1e3, 1e3)
            elif isinstance(node, list):
                node.append(copy.deepcopy(node[path[-1]]))
            elif isinstance(node, dict):
                node["extra" + str(rng.randint(0, 9))] = copy.deepcopy(rng.choice(atoms))
        except (KeyError, IndexError, TypeError):
            pass
    return d


def spec_bases():
    """The spec files the ``specs`` kind mutates: (loader, data) for every shipped quick study (the
    full ones hold the same fields, and take seconds to check) and every compare and reproduce preset
    written out whole (the full presets on the smoke suite, and cart as the held-out suite, to keep
    each load short)."""
    from rescuebots.experiment.compare import spec as compare
    from rescuebots.experiment.reproduce import spec as reproduce
    from rescuebots.experiment.study import spec as study

    out = [("study", parse_text(p.read_text(), str(p))) for name, p in study.shipped().items() if name.endswith("-quick")]
    out += [("compare", {"base": n, **v, "suite": "smoke"}) for n, v in compare.PRESETS.items()]
    out += [("reproduce", {"base": n, **v, "suite": "smoke", "test_suites": ["cart"]}) for n, v in reproduce.PRESETS.items()]
    return out


def load_spec(loader, data, folder, rng):
    """Write ``data`` as a YAML or JSON file and load it as the command line would; check what loads."""
    import yaml

    from rescuebots.experiment.compare.spec import conditions, load_compare_preset
    from rescuebots.experiment.reproduce.spec import load_preset
    from rescuebots.experiment.study.design import cells
    from rescuebots.experiment.study.spec import load_study

    if rng.random() < 0.5:
        f = folder / f"{loader}.json"
        f.write_text(json.dumps(data))
    else:
        f = folder / f"{loader}.yaml"
        f.write_text(yaml.safe_dump(data, sort_keys=False))
    if loader == "study":
        st = load_study(str(f))
        cl = cells(st)
        assert len({json.dumps(c, sort_keys=True) for c in cl}) == len(cl), "a study accepted with two equal cells"
    elif loader == "compare":
        st = load_compare_preset(str(f))
        labels = [c.label for c in conditions(st)]
        assert len(set(labels)) == len(labels) and len(set(st["arms"])) == len(st["arms"]), "a comparison accepted with repeated levels"
    else:
        load_preset(str(f))


def random_text(rng):
    alphabet = "abcdefghij:{}[],-\n \t\"'0123456789.#&*!|>%@`\\\x00é"
    return "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 200)))


class Fuzzer:
    """One seeded fuzzing session; :meth:`one` tries one input of a kind and returns a finding or None."""

    def __init__(self, seed: int, folder: Path) -> None:
        self.rng = random.Random(seed)
        self.folder = folder
        self.cart = to_data(make_cart()) | {"name": "cart"}
        self.cart_paths = list(paths(self.cart))
        self.full = full_data()
        self.full_paths = list(paths(self.full))
        self.bounds = bounds()
        self.counts = {k: 0 for k in KINDS} | {"valid": 0, "ran": 0, "our_error": 0}
        self._specs = None
        self.run_seconds = 0.0

    def _run(self, s) -> None:
        from rescuebots.engine.api import evaluate, run_mission
        from rescuebots.model.weights import load_weights

        t0 = time.perf_counter()
        w = load_weights(self.rng.choice(["intuitive", "paper-ga", "paper-ga-nocr"]))
        seed = self.rng.randrange(2**63)
        trial = self.rng.randrange(2**31)
        res = run_mission(s, w, conflicts=self.rng.random() < 0.5, seed=seed, trial=trial)
        assert res.score == (res.steps if res.completed else s.limits.penalty)
        if self.rng.random() < 0.05:
            evaluate([s, s], w, trials=2, seed=seed)
        self.counts["ran"] += 1
        self.run_seconds += time.perf_counter() - t0

    def _validate(self, data, source) -> None:
        s = scenario_from_data(data, source)
        self.counts["valid"] += 1
        return s

    def one(self, kind: str):
        rng = self.rng
        self.counts[kind] += 1
        try:
            if kind == "text":
                name = rng.choice(["f.yaml", "f.json"])
                scenario_from_data(parse_text(random_text(rng), name), name)
                self.counts["valid"] += 1
            elif kind == "mutated":
                self._validate(mutate(rng, self.cart, self.cart_paths), "m.yaml")
            elif kind == "weights":
                weights_from_data(rng.choice([mutate(rng, WEIGHT_BASE, [(k,) for k in WEIGHT_BASE]),
                                              [rng.choice(ATOMS) for _ in range(rng.randint(0, 9))], rng.choice(ATOMS)]), "w.yaml")
                self.counts["valid"] += 1
            elif kind == "bounds":
                d = copy.deepcopy(self.full)
                for _ in range(rng.randint(1, 3)):
                    path, kw, limit, typ = rng.choice(self.bounds)
                    beyond(d, path, kw, limit, typ, at=rng.random() < 0.5)
                if rng.random() < 0.3:
                    d = mutate(rng, d, self.full_paths, times=(1, 1))
                text = json.dumps(d)
                s = self._validate(parse_text(text, "b.json"), "b.json")
                self._run(s)
            elif kind == "structure":
                name, text = structure_attack(rng)
                reader = rng.randrange(3)
                if reader == 0:
                    scenario_from_data(parse_text(text, name), name)
                elif reader == 1:
                    weights_from_data(parse_text(text, name), name)
                else:
                    from rescuebots.experiment.reproduce.spec import load_preset

                    f = self.folder / ("p" + Path(name).suffix)
                    f.write_text(text)
                    load_preset(str(f))
                self.counts["valid"] += 1
            elif kind == "specs":
                if self._specs is None:
                    self._specs = [(loader, data, list(paths(data))) for loader, data in spec_bases()]
                loader, data, all_paths = rng.choice(self._specs)
                load_spec(loader, mutate(rng, data, all_paths, times=(1, 3), atoms=ATOMS + SPEC_ATOMS * 2), self.folder, rng)
                self.counts["valid"] += 1
            elif kind == "outputs":
                from reliability.output_attacks import attack_write_folder, random_state

                with tempfile.TemporaryDirectory(dir=self.folder) as d:
                    if attack_write_folder(Path(d), **random_state(rng)):
                        self.counts["our_error"] += 1
                    else:
                        self.counts["valid"] += 1
            else:  # run: whatever validates, runs
                s = self._validate(mutate(rng, self.cart, self.cart_paths, times=(1, 3)), "r.yaml")
                self._run(s)
        except RescueError as e:
            self.counts["our_error"] += 1
            if "\n" in str(e):
                return ("multi-line", kind, str(e)[:200])
        except Exception:  # noqa: BLE001 - a finding
            tb = traceback.format_exc().splitlines()
            where = next((ln.strip() for ln in reversed(tb) if ln.strip().startswith("File ")), "")
            return (kind, tb[-1][:300], where[-160:])
        return None

    def cli_line(self):
        argv = [self.rng.choice(WORDS) for _ in range(self.rng.randint(0, 6))]
        err, out = io.StringIO(), io.StringIO()
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
                code = cli(argv)
            if code not in (0, 1, 2) or "Traceback" in err.getvalue():
                return ("cli", " ".join(argv), code)
        except BaseException as e:  # noqa: BLE001 - a finding
            return ("cli-raised", " ".join(argv), repr(e)[:200])
        return None


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--inputs", type=int, default=100_000)
    ap.add_argument("--cli", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--kinds", default=",".join(KINDS), help=f"comma-separated, of {', '.join(KINDS)}")
    a = ap.parse_args()
    kinds = [k for k in a.kinds.split(",") if k]
    findings = []
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as d:
        fz = Fuzzer(a.seed, Path(d))
        for i in range(a.inputs):
            f = fz.one(kinds[i % len(kinds)])
            if f is not None:
                findings.append(f)
        cwd = os.getcwd()
        os.chdir(d)
        try:
            for _ in range(a.cli):
                f = fz.cli_line()
                if f is not None:
                    findings.append(f)
        finally:
            os.chdir(cwd)
    counts = fz.counts | {"cli": a.cli, "findings": len(findings), "seconds": round(time.perf_counter() - t0, 1),
                          "run_seconds": round(fz.run_seconds, 1)}
    print(json.dumps({"counts": counts, "findings": findings[:20]}, indent=1))


if __name__ == "__main__":
    main()
