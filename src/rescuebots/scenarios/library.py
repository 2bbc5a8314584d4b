"""The shipped scenarios and suites, and how a name or a path on the command line is resolved.

Shipped (in ``rescuebots/scenarios/data``), each suite a folder with a ``suite.yaml`` manifest
that records the generator's seed and configuration:

* ``paper50``: fifty generated scenarios, as in the paper (its first is a cart, like section 3.2);
* ``test50``: fifty more from another seed and the same generator settings, held out: the
  optimisers never see it (the robust preset scores its weight sets on it to measure overfitting);
* ``test50b`` to ``test50e``: four more held-out suites of fifty, each from its own seed (6151,
  7219, 8387, 9463: chosen once, never tuned) and the same generator settings, so that a finding
  on held-out missions rests on more than one draw of fifty scenarios;
* ``smoke``: four small scenarios, fast, for tests and demos;
* ``small``: twenty scenarios of two to four robots and one to four parts (seed 11), the family on
  which the relaxation of :mod:`rescuebots.scenarios.relaxation` is solved exactly: a bound each
  policy's steps can be measured against where the first bound is loose;
* ``cart``: the paper's cart example alone (also a suite of one).
"""

from __future__ import annotations

import functools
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
    "test50b": (6151, 50, GeneratorConfig()),
    "test50c": (7219, 50, GeneratorConfig()),
    "test50d": (8387, 50, GeneratorConfig()),
    "test50e": (9463, 50, GeneratorConfig()),
    "smoke": (7, 4, GeneratorConfig(team=(3, 4), parts=(3, 4), obstacles=(0, 3), dynamic=(0, 1), shapes=("chain", "tree", "star", "none"))),
    "small": (11, 20, GeneratorConfig(team=(2, 4), parts=(1, 4), obstacles=(0, 3), dynamic=(0, 1), shapes=("chain", "tree", "star", "none"))),
}


#: Shipped suites held out for testing: no optimiser may train on them.
HELD_OUT = ("test50", "test50b", "test50c", "test50d", "test50e")


def held_out_hashes() -> dict[str, str]:
    """The suite hashes of the held-out suites, by hash: their names."""
    return dict(_held_out_hashes())


@functools.lru_cache(maxsize=1)
def _held_out_hashes() -> tuple[tuple[str, str], ...]:
    # once a process: loading test50 takes a second, and a reproduction asks before every optimiser
    from rescuebots.model.io import suite_hash

    return tuple((suite_hash(load_suite(name).scenarios), name) for name in HELD_OUT)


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


def check_distinct_names(files: "list[Path] | tuple[Path, ...]", scenarios: "list[Scenario] | tuple[Scenario, ...]") -> None:
    """Refuse two scenario files of one suite that give the same scenario ``name``.

    A suite's scenarios are told apart by name: an export writes one file per name (one of the two
    would be lost), and a mission's random streams are keyed by it (MODEL.md 16: the two would
    share their luck). ``files[i]`` holds ``scenarios[i]``.

    Raises:
        RescueError: naming the second file, its ``name`` field and the first file.
    """
    seen: dict[str, Path] = {}
    for f, s in zip(files, scenarios):
        if s.name in seen:
            raise RescueError(f"scenario name {s.name!r} is also the name in {seen[s.name]}; the scenarios of a suite need distinct "
                              "names (an export writes one file per name, and names key the random streams): rename one",
                              source=str(f), field="name")
        seen[s.name] = f


def _folder_suite(name: str, folder: Path, source: str) -> Suite:
    files = _suite_files(folder)
    if not files:
        raise RescueError("folder holds no .yaml, .yml or .json scenario files", source=source)
    scenarios = tuple(load_scenario(f) for f in files)
    check_distinct_names(files, scenarios)
    return Suite(name, scenarios)


def load_suite(spec: str | Path) -> Suite:
    """A suite by shipped name (``paper50``, ``smoke``, ``cart``), folder of scenario files, or one file.

    Raises:
        RescueError: when ``spec`` is neither a shipped suite nor a readable file or folder, when
            two files of a folder give the same scenario name, or when its scenarios together
            cannot run in one batch (too many capabilities).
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
        return _folder_suite(name, DATA / name, name)
    p = Path(name)
    if p.is_dir():
        return _folder_suite(p.name, p, name)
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
