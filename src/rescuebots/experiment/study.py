"""Studies (``rescuebots study``): the paper's open questions, as experiments anyone can rerun,
change and extend.

A study names a *base* (a suite, or generator settings; weights, allocation policy, conflict
switch; optionally a rebuilt team and settings for every scenario), the *factors* it varies with
their levels, the trials per cell and the measures. Every combination of levels is a *cell*
(the full factorial, in the order the factors are listed). Every cell runs the same missions:
one seed, trials 0 .. trials - 1, and a scenario's luck comes from its name, the seed and the
trial, never from a level (common random numbers, MODEL.md 16). Each chunk of trials of a cell is
committed to the store before the next begins, so a killed study resumes where it stopped and
finishes with the same numbers; the report is built from the store alone
(:mod:`rescuebots.experiment.study_report`).

Factors:

- ``SECTION.FIELD``, any field of a scenario's ``communication``, ``limits``, ``protocol`` or
  ``faults`` (e.g. ``communication.range``, ``protocol.wait_patience``, ``faults.count``): every
  level is checked against the field's own bounds, and every cell's scenarios are validated as
  strictly as a scenario file.
- ``team.size`` and ``team.composition``: the team rebuilt from robot types (:func:`build_team`).
- ``allocator``, ``weights``, ``conflicts``: how the robots decide. A weights level is a named
  set, a weight file, or a named set with terms changed, ``NAME:TERM=VALUE[,TERM=VALUE]``
  (``intuitive:distance=0`` is the intuitive weights without the distance term: an ablation).

A study file (YAML or JSON)::

    name: patience
    description: ...
    base: {suite: paper50, weights: intuitive, allocator: immune, conflicts: true}
    factors: {protocol.wait_patience: [50, 100, 200, null], conflicts: [true, false]}
    series: conflicts    # optional: the factor drawn as lines in every other factor's figure
    regime: paper        # optional (default extended): the regime every cell runs in (MODEL.md 17)
    trials: 10

The regime is applied to the base scenarios first; the study's ``base.scenario`` settings and its
levels after, so a study of patience in the paper regime still varies patience. It is part of the
settings: a study in another regime is another experiment.
"""

from __future__ import annotations

import copy
import itertools
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.formatting import level_text
from rescuebots.model.scenario import Scenario
from rescuebots.scenarios.regimes import LEGACY, get_regime, regime_names

#: The scenario sections whose fields a study may vary.
SECTIONS: tuple[str, ...] = ("communication", "limits", "protocol", "faults")
#: Factors about how the robots decide, and about the team.
RUN_FACTORS: tuple[str, ...] = ("allocator", "weights", "conflicts")
TEAM_FACTORS: tuple[str, ...] = ("team.size", "team.composition")
#: Extra analyses a study's report can add (``analysis``).
ANALYSES: tuple[str, ...] = ("none", "team-size", "composition", "failures")
#: What a study can measure: each mission's time (its score: steps, or the penalty), completion,
#: messages broadcast, parts delivered, ended in a deadlock (everyone waiting), waits given up.
MEASURES: tuple[str, ...] = ("time", "completed", "messages", "delivered", "deadlocked", "waits_abandoned")
_TOP = ("name", "description", "question", "base", "factors", "trials", "chunk_trials", "seed", "measures", "analysis",
        "cost_per_robot", "series", "regime")
_BASE = ("suite", "generate", "weights", "allocator", "conflicts", "team", "scenario")
_TEAM = ("size", "composition", "lead", "detection")
#: A rebuilt team's settings when the study does not give them: the four types in equal shares,
#: with a lead all-rounder (see :func:`build_team`).
DEFAULT_TEAM: dict[str, Any] = {"size": 8, "composition": {"pusher": 0.25, "gripper": 0.25, "lifter": 0.25, "allround": 0.25},
                                "lead": True, "detection": [6.0, 14.0]}
#: Where the shipped studies live.
STUDY_DIR = Path(__file__).with_name("studies")


def shipped() -> dict[str, Path]:
    """The shipped studies, by name."""
    return {p.stem: p for p in sorted(STUDY_DIR.glob("*.yaml"))}


def _err(msg: str, source: str, field: str | None = None) -> RescueError:
    return RescueError(msg, source=source, field=field)


def _int(v: Any, lo: int, hi: int, source: str, field: str) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
        raise _err(f"must be a whole number from {lo:,} to {hi:,} (got {v!r})", source, field)
    return v


def load_study(spec: str, regime: str | None = None) -> dict[str, Any]:
    """A study by shipped name or from a YAML/JSON file, checked whole before anything runs.

    ``regime`` (a regime's name, from ``--regime``) replaces the file's ``regime:`` (default
    ``extended``).

    Returns:
        The study's settings, normalised (JSON-able): every key present, levels as lists.

    Raises:
        RescueError: one line naming the file and the field (``factors.team.size[3]``): an unknown
            key, factor or regime, an empty level list, a level outside its field's bounds, a level listed
            twice (or two the report writes alike), generator settings out of their bounds or that
            the generator cannot meet, a name that cannot name the generated scenarios, a cell whose
            scenarios are not valid.
    """
    from rescuebots.model.io import parse_text, read_text

    path = shipped().get(spec, Path(spec))
    source = spec if spec not in shipped() else f"{spec} (shipped study {path.name})"
    if not path.exists() and path.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise _err(f"unknown study; use one of {', '.join(shipped())} or a .yaml/.json file", spec, "STUDY")
    data = parse_text(read_text(path), str(path))
    if not isinstance(data, dict):
        raise _err("a study file is a mapping with name, base, factors and trials", source)
    for k in data:
        if k not in _TOP:
            raise _err(f"unknown key; use one of {', '.join(_TOP)}", source, str(k))
    for k in ("base", "factors"):
        if k not in data:
            raise _err("is missing", source, k)
    name = data.get("name", path.stem)
    if not isinstance(name, str) or not 0 < len(name) <= 100:
        raise _err("must be a short name", source, "name")
    for k in ("description", "question"):
        if not isinstance(data.get(k, ""), (str, type(None))):
            raise _err("must be text", source, k)
    st: dict[str, Any] = {
        "name": name, "description": data.get("description") or "", "question": data.get("question") or "",
        "trials": _int(data.get("trials", 10), 1, 100_000, source, "trials"),
        "seed": _int(data.get("seed", 2027), 0, 2**63 - 1, source, "seed"),
        "analysis": data.get("analysis", "none"),
        "cost_per_robot": data.get("cost_per_robot", 10.0),
    }
    st["chunk_trials"] = _int(data.get("chunk_trials", st["trials"]), 1, 100_000, source, "chunk_trials")
    r = data.get("regime", LEGACY)
    if not isinstance(r, str):
        raise _err(f"must name one regime ({', '.join(regime_names())}): a study runs in one", source, "regime")
    st["regime"] = get_regime(r, source=source, field="regime").name
    if regime is not None:
        st["regime"] = get_regime(regime).name
    if st["analysis"] not in ANALYSES:
        raise _err(f"must be one of {', '.join(ANALYSES)}", source, "analysis")
    c = st["cost_per_robot"]
    if isinstance(c, bool) or not isinstance(c, (int, float)) or not 0 <= c <= 1e6:
        raise _err("must be a number of steps from 0 to 1,000,000: what one more robot must save to be worth adding", source, "cost_per_robot")
    st["cost_per_robot"] = float(c)
    measures = data.get("measures", ["time", "completed", "messages"])
    if not isinstance(measures, list) or not measures or not all(isinstance(m, str) and m in MEASURES for m in measures):
        raise _err(f"must be a list of measures from {', '.join(MEASURES)}", source, "measures")
    st["measures"] = list(dict.fromkeys(["time", "completed", "messages", *measures]))
    st["base"] = _check_base(data["base"], source)
    if "generate" in st["base"]:
        _check_prefix(st, source, "name" in data)
    st["factors"] = _check_factors(data["factors"], st["base"], source)
    st["order"] = list(st["factors"])  # the store sorts mapping keys: the factors' order is kept as a list
    if st["base"]["team"] is None and any(f.startswith("team.") for f in st["factors"]):
        st["base"]["team"] = copy.deepcopy(DEFAULT_TEAM)  # a team factor rebuilds the teams
    st["series"] = data.get("series")
    if st["series"] is not None and (not isinstance(st["series"], str) or st["series"] not in st["factors"]):
        raise _err("must be one of the factors: the one drawn as a line of its own in every other factor's figure", source, "series")
    if st["analysis"] == "team-size" and "team.size" not in st["factors"]:
        raise _err("the team-size analysis needs the factor team.size", source, "analysis")
    if st["analysis"] == "composition" and "team.composition" not in st["factors"]:
        raise _err("the composition analysis needs the factor team.composition", source, "analysis")
    if st["analysis"] == "failures" and "faults.count" not in st["factors"]:
        raise _err("the failures analysis needs the factor faults.count", source, "analysis")
    if st["analysis"] == "failures" and 0 not in st["factors"]["faults.count"]:
        raise _err("the failures analysis needs the level 0 (no failure) to measure the time lost against", source, "factors.faults.count")
    base = base_suite(st, source)
    cache: dict[Any, Any] = {}
    for levels in cells(st):  # every cell's scenarios are valid, or the study is refused here
        cell_scenarios(st, base, levels, source, cache)
    return st


def _check_prefix(st: dict[str, Any], source: str, named: bool) -> None:
    """A generated suite's scenarios are named ``NAME-SEED-NN`` (their luck comes from the name):
    the study's name must make valid scenario names, or the generator could make none."""
    import re

    g = st["base"]["generate"]
    longest = f"{st['name']}-{g['seed']}-{g['count'] - 1:02d}"
    if not re.fullmatch(r"[A-Za-z0-9_.:-]+", st["name"]) or len(longest) > 64:
        room = 64 - len(f"-{g['seed']}-{g['count'] - 1:02d}")
        raise _err(f"{st['name']!r} names the generated scenarios ({longest[:80]}), so it must be at most {room} letters, digits "
                   "and _ . : - (no spaces)" + ("" if named else "; the study has no name, so its file's name is used: add one"),
                   source, "name")


#: Bounds of the generator settings a study may give: pairs (least, most) of each range.
_GENERATE_RANGES: dict[str, tuple[type, float, float]] = {
    "team": (int, 1, 1000), "parts": (int, 1, 200), "obstacles": (int, 0, 200), "dynamic": (int, 0, 100),
    "world": (float, 20, 2000), "detection": (float, 0, 1000),
}


def _check_generate(g: dict[str, Any], source: str) -> None:
    """Every generator setting of ``base.generate`` is of its type and within its bounds."""
    from rescuebots.scenarios.generator import SHAPES

    for k, v in g.items():
        at = f"base.generate.{k}"
        if k in _GENERATE_RANGES:
            kind, lo, hi = _GENERATE_RANGES[k]
            types = (int,) if kind is int else (int, float)
            what = "whole numbers" if kind is int else "numbers"
            pair = "[width, height]" if k == "world" else "[least, most]"
            if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, types) and not isinstance(x, bool) and lo <= x <= hi for x in v)
                    and (k == "world" or v[0] <= v[1])):
                raise _err(f"must be {pair}, two {what} from {lo:g} to {hi:g}" + ("" if k == "world" else ", the least first")
                           + f" (got {v!r})", source, at)
        elif k in ("heavy_share", "hard_share", "concave_share"):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= 1:
                raise _err(f"must be a share from 0 to 1 (got {v!r})", source, at)
        elif k == "shapes":
            if not isinstance(v, list) or not v or not all(isinstance(x, str) and x in SHAPES for x in v):
                raise _err(f"must be a non-empty list of task-graph shapes from {', '.join(SHAPES)} (got {v!r})", source, at)


def _check_base(b: Any, source: str) -> dict[str, Any]:
    from rescuebots.engine.api import ALLOCATORS
    from rescuebots.scenarios.generator import GeneratorConfig

    if not isinstance(b, dict):
        raise _err("must be a mapping: suite or generate, weights, allocator, conflicts, team, scenario", source, "base")
    for k in b:
        if k not in _BASE:
            raise _err(f"unknown key; use one of {', '.join(_BASE)}", source, f"base.{k}")
    out: dict[str, Any] = {"weights": b.get("weights", "intuitive"), "allocator": b.get("allocator", "immune"),
                           "conflicts": b.get("conflicts", True), "scenario": b.get("scenario", {}), "team": None}
    if ("suite" in b) == ("generate" in b):
        raise _err("give either suite (a shipped suite or a folder) or generate (generator settings)", source, "base")
    if "suite" in b:
        if not isinstance(b["suite"], str):
            raise _err("must be a suite name or a folder", source, "base.suite")
        out["suite"] = b["suite"]
    else:
        g = b["generate"]
        fields = set(GeneratorConfig.__dataclass_fields__)
        if not isinstance(g, dict) or "seed" not in g or "count" not in g:
            raise _err("must be a mapping with seed, count and any generator setting", source, "base.generate")
        for k in g:
            if k not in fields | {"seed", "count"}:
                raise _err(f"unknown generator setting; use seed, count or one of {', '.join(sorted(fields))}", source, f"base.generate.{k}")
        _int(g["seed"], 0, 2**63 - 1, source, "base.generate.seed")
        _int(g["count"], 1, 1000, source, "base.generate.count")
        _check_generate(g, source)
        try:
            GeneratorConfig.from_dict({k: v for k, v in g.items() if k not in ("seed", "count")})
        except (TypeError, ValueError) as e:
            raise _err(f"bad generator settings ({e})", source, "base.generate") from None
        out["generate"] = dict(g)
    if out["allocator"] not in ALLOCATORS:
        raise _err(f"must be one of {', '.join(ALLOCATORS)}", source, "base.allocator")
    if not isinstance(out["conflicts"], bool):
        raise _err("must be true or false", source, "base.conflicts")
    try:
        study_weights(out["weights"])
    except RescueError as e:
        raise _err(e.detail, source, "base.weights") from None
    if not isinstance(out["scenario"], dict) or any(k not in SECTIONS for k in out["scenario"]):
        raise _err(f"must be a mapping of scenario sections ({', '.join(SECTIONS)}) to their settings", source, "base.scenario")
    _check_sections(out["scenario"], source)
    if "team" in b:
        t = b["team"]
        if not isinstance(t, dict):
            raise _err("must be a mapping: size, composition, lead, detection", source, "base.team")
        for k in t:
            if k not in _TEAM:
                raise _err(f"unknown key; use one of {', '.join(_TEAM)}", source, f"base.team.{k}")
        team = {"size": _int(t.get("size", DEFAULT_TEAM["size"]), 1, 1000, source, "base.team.size"),
                "composition": _composition(t.get("composition", DEFAULT_TEAM["composition"]), source, "base.team.composition"),
                "lead": t.get("lead", DEFAULT_TEAM["lead"]), "detection": t.get("detection", DEFAULT_TEAM["detection"])}
        if not isinstance(team["lead"], bool):
            raise _err("must be true or false", source, "base.team.lead")
        d = team["detection"]
        if (not isinstance(d, list) or len(d) != 2 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in d)
                or not 0 < d[0] <= d[1] <= 1000):
            raise _err("must be [low, high], detection ranges from 0 to 1000 units", source, "base.team.detection")
        team["detection"] = [float(x) for x in d]
        out["team"] = team
    return out


def _check_sections(sections: dict[str, Any], source: str) -> None:
    """Each section of ``base.scenario`` is a mapping its own bounds allow (so that a level is never blamed for it)."""
    from pydantic import ValidationError

    from rescuebots.model import scenario as model

    classes = {"communication": model.Communication, "limits": model.Limits, "protocol": model.Protocol, "faults": model.Faults}
    for name, values in sections.items():
        if not isinstance(values, dict):
            raise _err(f"must be a mapping of {name} settings, e.g. {{loss: 0.1}} for communication", source, f"base.scenario.{name}")
        try:
            classes[name].model_validate(values)
        except ValidationError as e:  # its first error, on one line
            err = e.errors()[0]
            raise _err(f"is not allowed ({err['msg']})", source, ".".join(["base.scenario", name, *map(str, err["loc"])])) from None


def _composition(v: Any, source: str, field: str) -> dict[str, float]:
    from rescuebots.scenarios.generator import ROBOT_TYPES

    if not isinstance(v, dict) or not v:
        raise _err(f"must be a mapping of robot types ({', '.join(ROBOT_TYPES)}) to shares that sum to 1", source, field)
    for k, s in v.items():
        if k not in ROBOT_TYPES:
            raise _err(f"unknown robot type {k!r}; use {', '.join(ROBOT_TYPES)}", source, field)
        if isinstance(s, bool) or not isinstance(s, (int, float)) or not 0 <= s <= 1:
            raise _err(f"the share of {k} must be a number from 0 to 1 (got {s!r})", source, field)
    if abs(sum(v.values()) - 1.0) > 1e-6:
        raise _err(f"the shares sum to {sum(v.values()):g}; they must sum to 1", source, field)
    return {k: float(v[k]) for k in ROBOT_TYPES if k in v}  # in the types' own order, whatever the file's


def _check_factors(f: Any, base: dict[str, Any], source: str) -> dict[str, list[Any]]:
    from pydantic import ValidationError

    from rescuebots.engine.api import ALLOCATORS
    from rescuebots.model import scenario as model

    if not isinstance(f, dict) or not f:
        raise _err("must be a mapping of factors to their lists of levels, e.g. {communication.loss: [0, 0.1, 0.3]}", source, "factors")
    sections = {"communication": model.Communication, "limits": model.Limits, "protocol": model.Protocol, "faults": model.Faults}
    out: dict[str, list[Any]] = {}
    n_cells = 1
    for name, levels in f.items():
        where = f"factors.{name}"
        known = (*RUN_FACTORS, *TEAM_FACTORS, *(f"{s}.{k}" for s, cls in sections.items() for k in cls.model_fields))
        if not isinstance(name, str) or name not in known:
            raise _err(f"unknown factor; use allocator, weights, conflicts, team.size, team.composition, or a field of "
                       f"{', '.join(SECTIONS)} such as communication.range", source, where)
        if not isinstance(levels, list) or not levels:
            raise _err("must be a non-empty list of levels", source, where)
        checked = []
        for i, v in enumerate(levels):
            at = f"{where}[{i}]"
            if name == "allocator":
                if v not in ALLOCATORS:
                    raise _err(f"must be one of {', '.join(ALLOCATORS)}", source, at)
            elif name == "conflicts":
                if not isinstance(v, bool):
                    raise _err("must be true or false", source, at)
            elif name == "weights":
                try:
                    study_weights(v)
                except RescueError as e:
                    raise _err(e.detail, source, at) from None
            elif name == "team.size":
                v = _int(v, 1, model.MAX_ROBOTS, source, at)
            elif name == "team.composition":
                v = _composition(v, source, at)
            else:
                section, field = name.split(".", 1)
                cls = sections[section]
                current = dict(base["scenario"].get(section, {}))
                try:
                    cls.model_validate(current | {field: v})
                except ValidationError as e:  # its first error, on one line
                    raise _err(f"level {v!r} is not allowed ({e.errors()[0]['msg']})", source, at) from None
            if v in checked:
                raise _err(f"level {v!r} is listed twice", source, at)
            prev = next((c for c in checked if _level_key(name, c) == _level_key(name, v)), None)
            if prev is not None:  # two levels the report (and a team) cannot tell apart
                raise _err(f"level {v!r} repeats level {prev!r}: both are {_level_key(name, v)} in the report"
                           + ("; a share of 0 adds no robot" if name == "team.composition" else "") + "; list each level once", source, at)
            checked.append(v)
        out[name] = checked
        n_cells *= len(checked)
    if n_cells > 10_000:
        raise _err(f"{n_cells:,} cells (the product of the level counts); a study takes at most 10,000", source, "factors")
    return out


def study_weights(spec: Any) -> np.ndarray:
    """A weights level or base setting as a vector: a named set or file (:func:`~rescuebots.model.weights.load_weights`),
    or ``NAME:TERM=VALUE[,TERM=VALUE...]``, the set ``NAME`` with those terms changed.

    Returns:
        float64 (7,), in :data:`~rescuebots.model.cost.TERMS` order.

    Raises:
        RescueError: naming what is wrong and how to write it.
    """
    from rescuebots.model.cost import TERMS
    from rescuebots.model.weights import MAX_WEIGHT, load_weights

    text = str(spec)
    if ":" not in text or Path(text).exists():
        return load_weights(text)
    name, _, changes = text.partition(":")
    w = load_weights(name).copy()
    for item in changes.split(","):
        term, eq, value = item.partition("=")
        term = term.strip()
        if not eq or term not in TERMS:
            raise RescueError(f"{item!r}: write NAME:TERM=VALUE[,TERM=VALUE], TERM one of {', '.join(TERMS)}", source=text)
        try:
            x = float(value)
        except ValueError:
            raise RescueError(f"{item!r}: the value must be a number", source=text) from None
        if not (math.isfinite(x) and abs(x) <= MAX_WEIGHT):
            raise RescueError(f"{item!r}: the value must lie in [-{MAX_WEIGHT:g}, {MAX_WEIGHT:g}]", source=text)
        w[TERMS.index(term)] = x
    return w


def _level_key(factor: str, v: Any) -> str:
    """A level as the report writes it, a composition without its zero shares: two levels alike here are one."""
    if factor == "team.composition":
        v = {k: share for k, share in v.items() if share}
    return level_text(v, factor)


def factor_names(settings: dict[str, Any]) -> list[str]:
    """The study's factors, in the order its file lists them."""
    return list(settings.get("order", settings["factors"]))


def cells(settings: dict[str, Any]) -> list[dict[str, Any]]:
    """Every cell's levels, factor by factor (the full factorial; the last factor listed varies fastest)."""
    names = factor_names(settings)
    return [dict(zip(names, combo)) for combo in itertools.product(*(settings["factors"][n] for n in names))]


def cell_label(levels: dict[str, Any]) -> str:
    """A cell's label: ``factor=level, ...``."""
    return ", ".join(f"{k}={level_text(v, k)}" for k, v in levels.items())


def base_suite(settings: dict[str, Any], source: str = "<study>") -> list[Scenario]:
    """The base scenarios: the named suite's, or the generator's."""
    from rescuebots.scenarios.generator import GeneratorConfig, generate_suite
    from rescuebots.scenarios.library import load_suite

    b = settings["base"]
    if "suite" in b:
        try:
            return list(load_suite(b["suite"]).scenarios)
        except RescueError as e:
            raise _err(e.detail, source, "base.suite") from None
    g = dict(b["generate"])
    seed, count = g.pop("seed"), g.pop("count")
    try:
        return generate_suite(seed, count, GeneratorConfig.from_dict(g), prefix=f"{settings['name']}-{seed}")
    except (RuntimeError, ValueError) as e:  # no room for everything it must place, say
        raise _err(f"the generator cannot make these scenarios ({e}); give a larger world, or fewer robots, parts or obstacles",
                   source, "base.generate") from None


def run_of(settings: dict[str, Any], levels: dict[str, Any]) -> tuple[str, list[float], bool]:
    """A cell's allocation policy, weights and conflict switch."""
    b = settings["base"]
    w = levels.get("weights", b["weights"])
    return levels.get("allocator", b["allocator"]), [float(x) for x in study_weights(w)], bool(levels.get("conflicts", b["conflicts"]))


def team_size(settings: dict[str, Any], levels: dict[str, Any], base: list[Scenario]) -> np.ndarray:
    """Robots per scenario in a cell."""
    if settings["base"]["team"] is None:
        return np.array([len(s.robots) for s in base], dtype=np.int64)
    return np.full(len(base), int(levels.get("team.size", settings["base"]["team"]["size"])), dtype=np.int64)


def _types_in_order(composition: dict[str, float], n: int) -> list[str]:
    """``n`` robot types whose every prefix follows the shares as closely as whole robots can
    (largest deficit first, ties in the order of :data:`~rescuebots.scenarios.generator.ROBOT_TYPES`):
    nested teams of one composition."""
    counts = dict.fromkeys(composition, 0)
    out = []
    for i in range(n):
        kind = max(composition, key=lambda k: composition[k] * (i + 1) - counts[k])
        counts[kind] += 1
        out.append(kind)
    return out


def build_team(scenario: Scenario, index: int, team: dict[str, Any], size: int, composition: dict[str, float], seed: int,
               source: str = "<study>") -> list[dict[str, Any]]:
    """The team of ``size`` robots for base scenario ``index`` (ours; the robots of :mod:`rescuebots.scenarios.generator`).

    Robot ``i`` of a scenario is the same in every team that has it: its place, heading and the
    quantiles of its speed, turn rate, capacity, cost and detection range come from
    ``SeedSequence([seed, index, i])``, and its type from the composition (nested, see
    :func:`_types_in_order`), so a team of ``n + 1`` is the team of ``n`` and one robot more.
    With ``lead`` (the default), robot 0 is an all-rounder with every capability the parts need
    and the capacity of the heaviest part, so that every team, down to one robot, can complete
    the mission (slowly: a part heavy or awkward for it moves at ``capacity / (weight x effort)``);
    the shares set the other robots. Places are drawn anew (up to 200 times) until the robot is
    clear of the debris, the parts, the moving obstacles and the team's earlier robots (bodies
    never overlap) and can reach the goal on the navigation grid.
    """
    from rescuebots.model.geometry import pack_obstacles, point_obstacle_distance
    from rescuebots.model.grid import cell_of, goal_field
    from rescuebots.scenarios.generator import ROBOT_TYPES

    lead = team["lead"]
    # the team's robots are 0.5 units in radius (the format's default): the clearance the validator will use
    fieldv, gcell, gny, gnx = goal_field(scenario, max([0.5] + [p.radius for p in scenario.parts]))
    kinds = (["allround"] if lead else []) + _types_in_order(composition, size - (1 if lead else 0))
    obs = pack_obstacles(scenario)
    W, H = scenario.world.width, scenario.world.height
    part_caps = sorted({p.capability for p in scenario.parts})
    heaviest = max(p.weight for p in scenario.parts)
    robots = []
    for i, kind in enumerate(kinds):
        u = np.random.default_rng(np.random.SeedSequence([seed, index, i])).random(8)
        caps, capr, spr = ROBOT_TYPES[kind]
        if lead and i == 0:
            caps = sorted(set(caps) | set(part_caps))
        capacity = capr[0] + u[0] * (capr[1] - capr[0])
        if lead and i == 0:
            capacity = max(capacity, heaviest)
        pos = None
        for attempt in range(200):
            g = np.random.default_rng(np.random.SeedSequence([seed, index, i, attempt + 1]))
            x, y = float(round(g.uniform(1.5, W - 1.5), 2)), float(round(g.uniform(1.5, H - 1.5), 2))
            if any(point_obstacle_distance(x, y, obs[k]) < 1.5 for k in range(obs.shape[0])):
                continue
            if any(math.hypot(x - p.position[0], y - p.position[1]) < p.radius + 1.0 for p in scenario.parts):
                continue
            # clear of the moving obstacles too: one that starts overlapping a robot is held by it
            # for ever, and can wedge a pushed part against it (the validator does not refuse that)
            if any(math.hypot(x - d.position[0], y - d.position[1]) < d.radius + 1.5 for d in scenario.dynamic_obstacles):
                continue
            # clear of the team's earlier robots (bodies never overlap, MODEL.md 2; the validator refuses it): robot i's
            # place depends on robots 0 .. i-1 only, the same in every team that has it, so the teams stay nested
            if any(math.hypot(x - r["position"][0], y - r["position"][1]) < 1.0 for r in robots):
                continue
            if fieldv[cell_of(x, y, gcell, gny, gnx)] >= 0:
                pos = [x, y]
                break
        if pos is None:
            raise _err(f"no place found for robot {i} in scenario {scenario.name} that reaches the goal", source, "base.team")
        robots.append({
            "id": f"{kind}-{i}", "position": pos, "heading": round(-math.pi + 2 * math.pi * u[1], 2),
            "speed": round(spr[0] + u[2] * (spr[1] - spr[0]), 2), "turn_rate": round(0.3 + 0.5 * u[3], 2),
            "capabilities": list(caps), "capacity": round(capacity, 2), "operating_cost": round(len(caps) * (0.8 + 0.4 * u[4]), 2),
            "detection_range": round(team["detection"][0] + u[5] * (team["detection"][1] - team["detection"][0]), 2),
        })
    return robots


def cell_scenarios(settings: dict[str, Any], base: list[Scenario], levels: dict[str, Any], source: str = "<study>",
                   cache: dict[Any, Any] | None = None) -> list[Scenario]:
    """The scenarios of a cell: the base's in the study's regime, then with the base's and the
    cell's settings, and the team rebuilt when the study has one; each validated as strictly as a
    scenario file.

    Raises:
        RescueError: naming the cell and what is wrong with its first invalid scenario.
    """
    from rescuebots.model.io import scenario_from_data, to_data

    b = settings["base"]
    team = b["team"]
    regime = get_regime(settings.get("regime", LEGACY), field="regime")
    out = []
    for k, s in enumerate(base):
        data = to_data(regime.apply(s))  # the regime first, the study's own settings and levels after
        data["name"] = s.name  # the luck of a mission comes from its name: the same in every cell
        for section, values in b["scenario"].items():
            data[section] = {**data.get(section, {}), **values}
        for name, v in levels.items():
            if "." in name and not name.startswith("team."):
                section, field = name.split(".", 1)
                data[section] = {**data.get(section, {}), field: v}
        if team is not None:
            size = int(levels.get("team.size", team["size"]))
            comp = levels.get("team.composition", team["composition"])
            ck = (k, tuple(comp.items()))
            pool = None if cache is None else cache.get(ck)
            if pool is None or len(pool) < size:
                # the largest team the study needs, once: a team is a prefix of a larger one (nested)
                most = max([size, team["size"], *settings["factors"].get("team.size", [])])
                pool = build_team(s, k, team, most, comp, settings["seed"], source)
                if cache is not None:
                    cache[ck] = pool
            data["robots"] = pool[:size]
        try:
            out.append(scenario_from_data(data, s.name))
        except RescueError as e:
            raise _err(f"the cell {cell_label(levels) or '(base)'} makes scenario {s.name} invalid: {e}", source, "factors") from None
    return out


@dataclass
class Cell:
    """One cell's stored missions, each array (trials, scenarios); ``counters`` (trials, scenarios, counters)."""

    index: int
    levels: dict[str, Any]
    scores: np.ndarray
    steps: np.ndarray
    done: np.ndarray
    failures: np.ndarray
    counters: np.ndarray
    wall_s: float


def run_study(spec: str | dict[str, Any], store: Any, *, resume: bool = False, dask: str | None = None, progress: Any = None,
              command: str = "study", stop_after: Callable[[int], bool] | None = None) -> str:
    """Run (or resume) the study into ``store``; returns its key.

    Args:
        spec: A shipped name or a file (see :func:`load_study`), or settings it returned.
        store: The experiment store (:class:`rescuebots.store.Store`).
        resume: Continue the study stored in ``store``.
        dask: A Dask scheduler address, or ``local``.
        progress: :class:`rescuebots.experiment.reproduce.Progress` hooks.
        stop_after: Called with the number of chunks committed in this session; True stops the
            run there (as a kill would; for tests).
    """
    from rescuebots.engine.pack import pack, suite_hash
    from rescuebots.experiment.reproduce import Progress
    from rescuebots.optim.loop import open_experiment, settings_key
    from rescuebots.optim.runners import DaskRunner, LocalRunner

    progress = progress or Progress()
    settings = load_study(spec) if isinstance(spec, str) else dict(spec)
    settings["regime"] = get_regime(settings.get("regime", LEGACY), field="regime").name
    base = base_suite(settings)
    settings["suite_hash"] = suite_hash(base)
    settings["n_scenarios"] = len(base)
    key = settings_key(settings)
    all_cells = cells(settings)
    total, step = settings["trials"], settings["chunk_trials"]
    n_chunks = (total + step - 1) // step
    if not resume and key in store.experiments("study") and is_finished(store, key, settings):
        return key
    key = open_experiment(store, settings, resume, kind="study")
    store.add_suite(settings["suite_hash"], base)
    store.begin_session(key, command)
    done: dict[int, int] = {}
    for c in store.study_chunks(key, arrays=False):
        done[c["cell"]] = max(done.get(c["cell"], -1), c["chunk"])
    label = f"study {settings['name']}"
    progress.step(label, len(all_cells) * total)
    runner: Any = None
    cache: dict[Any, Any] = {}
    committed = 0
    try:
        for ci, levels in enumerate(all_cells):
            first = done.get(ci, -1) + 1
            progress.advance(label, min(total, first * step))
            if first >= n_chunks:
                continue
            allocator, w, conflicts = run_of(settings, levels)
            packed = pack(cell_scenarios(settings, base, levels, cache=cache))
            if runner is None:
                runner = DaskRunner(packed, conflicts, dask, allocator=allocator) if dask else LocalRunner(packed, conflicts, allocator)
            runner.packed, runner.allocator, runner.conflicts = packed, allocator, conflicts
            for ch in range(first, n_chunks):
                off = ch * step
                n = min(step, total - off)
                t0 = time.perf_counter()
                out = runner.missions_and_counters(np.array([w]), trials=n, seed=settings["seed"], trial_offset=off)
                store.add_study_chunk(key, ci, ch, levels=levels, allocator=allocator, weights=w, conflicts=conflicts,
                                      seed=settings["seed"], trial_offset=off, missions=[a[0] for a in out],
                                      wall_s=time.perf_counter() - t0)
                progress.advance(label, n)
                committed += 1
                if stop_after is not None and stop_after(committed):
                    return key
    finally:
        if runner is not None:
            runner.close()
        store.end_session()
    return key


def is_finished(store: Any, key: str, settings: dict[str, Any]) -> bool:
    """Whether every cell of the study ``key`` is stored in full."""
    got: dict[int, int] = {}
    for c in store.study_chunks(key, arrays=False):
        got[c["cell"]] = got.get(c["cell"], 0) + c["trials"]
    return all(got.get(i, 0) == settings["trials"] for i in range(len(cells(settings))))


def load_cells(store: Any, key: str, settings: dict[str, Any]) -> list[Cell]:
    """Every cell of a finished study, from the store.

    Raises:
        RescueError: when a cell is not stored in full (the study was stopped: resume it).
    """
    chunks: dict[int, list[dict[str, Any]]] = {}
    for c in store.study_chunks(key):
        chunks.setdefault(c["cell"], []).append(c)
    out = []
    for i, levels in enumerate(cells(settings)):
        got = sorted(chunks.get(i, []), key=lambda c: c["chunk"])
        if sum(c["trials"] for c in got) != settings["trials"]:
            from rescuebots.experiment.report import unfinished

            raise unfinished(store, key, "study", f"cell {cell_label(levels)}")
        arr = {k: np.concatenate([np.asarray(c[k], dtype=np.int64) for c in got]) for k in ("scores", "steps", "done", "failures", "counters")}
        out.append(Cell(i, levels, arr["scores"], arr["steps"], arr["done"].astype(bool), arr["failures"], arr["counters"],
                        float(sum(c["wall_s"] for c in got))))
    return out
