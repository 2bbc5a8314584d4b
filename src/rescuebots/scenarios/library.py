"""The shipped scenarios and suites, and how a name or a path on the command line is resolved.

Shipped (in ``rescuebots/scenarios/data``), each suite a folder with a ``suite.yaml`` manifest
that records the generator's seed and configuration:

* ``paper50``: fifty generated scenarios, as in the paper (its first is a cart, like section 3.2);
* ``test50``: fifty more from another seed and the same generator settings, held out: the
  optimisers never see it (the robust preset scores its weight sets on it to measure overfitting);
* ``smoke``: four small scenarios, fast, for tests and demos;
* ``cart``: the paper's cart example alone (also a suite of one).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rescuebots.errors import RescueError
from rescuebots.model.io import load_scenario, parse_text, read_text
from rescuebots.model.scenario import Scenario
from rescuebots.scenarios.generator import GeneratorConfig, generate_suite, make_cart

DATA = Path(__file__).parent / "data"
SCENARIO_SUFFIXES = (".yaml", ".yml", ".json")

#: The shipped generated suites: name -> (seed, count, config).
SUITES: dict[str, tuple[int, int, GeneratorConfig]] = {
    "paper50": (2013, 50, GeneratorConfig()),
    "test50": (5081, 50, GeneratorConfig()),
    "smoke": (7, 4, GeneratorConfig(team=(3, 4), parts=(3, 4), obstacles=(0, 3), dynamic=(0, 1), shapes=("chain", "tree", "star", "none"))),
}


#: Shipped suites held out for testing: no optimiser may train on them.
HELD_OUT = ("test50",)


def held_out_hashes() -> dict[str, str]:
    """The suite hashes of the held-out suites, by hash: their names."""
    from rescuebots.engine.pack import suite_hash

    return {suite_hash(load_suite(name).scenarios): name for name in HELD_OUT}


@dataclass(frozen=True)
class Suite:
    """An ordered set of scenarios scored together (a suite's score is the sum over them)."""

    name: str
    scenarios: tuple[Scenario, ...]

    def __len__(self) -> int:
        return len(self.scenarios)

    @property
    def names(self) -> list[str]:
        """The scenarios' names, in order."""
        return [s.name for s in self.scenarios]


def build_suite(name: str) -> list[Scenario]:
    """Generate a shipped suite afresh from its recorded seed (what its files must equal)."""
    if name == "cart":
        return [make_cart()]
    seed, count, cfg = SUITES[name]
    return generate_suite(seed, count, cfg, prefix=name)


def shipped_suites() -> list[str]:
    """Names of the shipped suites."""
    return [*SUITES, "cart"]


def _suite_files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.suffix.lower() in SCENARIO_SUFFIXES and p.stem != "suite")


def load_suite(spec: str | Path) -> Suite:
    """A suite by shipped name (``paper50``, ``smoke``, ``cart``), folder of scenario files, or one file.

    Raises:
        RescueError: when ``spec`` is neither a shipped suite nor a readable file or folder, or
            when its scenarios together cannot run in one batch (too many capabilities).
    """
    from rescuebots.model.scenario import check_suite_capabilities

    suite = _load_suite(spec)
    check_suite_capabilities(suite.scenarios, str(spec))
    return suite


def _load_suite(spec: str | Path) -> Suite:
    name = str(spec)
    if name == "cart":
        return Suite("cart", (load_scenario(DATA / "cart.yaml"),))
    if name in SUITES:
        folder = DATA / name
        return Suite(name, tuple(load_scenario(p) for p in _suite_files(folder)))
    p = Path(name)
    if p.is_dir():
        files = _suite_files(p)
        if not files:
            raise RescueError("folder holds no .yaml, .yml or .json scenario files", source=name)
        return Suite(p.name, tuple(load_scenario(f) for f in files))
    if p.is_file():
        s = load_scenario(p)
        return Suite(s.name, (s,))
    raise RescueError(f"unknown suite; use one of {', '.join(shipped_suites())}, a folder or a scenario file", source=name)


def load_named_scenario(spec: str | Path) -> Scenario:
    """One scenario: a file path, ``cart``, or the name of a scenario of a shipped suite (``paper50-07``)."""
    name = str(spec)
    p = Path(name)
    if p.suffix.lower() in SCENARIO_SUFFIXES or p.exists():
        return load_scenario(p)
    if name == "cart":
        return load_scenario(DATA / "cart.yaml")
    for suite in SUITES:
        f = DATA / suite / f"{name}.yaml"
        if f.is_file():
            return load_scenario(f)
    raise RescueError("no such scenario; give a file, 'cart', or a name from 'rescuebots scenarios list'", source=name)


def manifest(name: str) -> dict[str, object]:
    """The recorded manifest (seed, count, generator configuration) of a shipped suite."""
    return parse_text(read_text(DATA / name / "suite.yaml"), str(DATA / name / "suite.yaml"))
