"""A study file read and checked: its base, factors and levels, trials, measures and analyses
(the format is in :mod:`rescuebots.experiment.study`), every error one line naming the file and
the field."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

from rescuebots.errors import RescueError
from rescuebots.experiment.study.design import (
    base_suite,
    cell_scenarios,
    cells,
    level_key,
    study_weights,
)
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
            prev = next((c for c in checked if level_key(name, c) == level_key(name, v)), None)
            if prev is not None:  # two levels the report (and a team) cannot tell apart
                raise _err(f"level {v!r} repeats level {prev!r}: both are {level_key(name, v)} in the report"
                           + ("; a share of 0 adds no robot" if name == "team.composition" else "") + "; list each level once", source, at)
            checked.append(v)
        out[name] = checked
        n_cells *= len(checked)
    if n_cells > 10_000:
        raise _err(f"{n_cells:,} cells (the product of the level counts); a study takes at most 10,000", source, "factors")
    return out
