"""A study file read and checked: its base, factors and levels, trials, measures and analyses
(the format is in :mod:`rescuebots.experiment.study`), every error one line naming the file and
the field."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Annotated, Any, Literal, Optional, Union

from pydantic import Field, model_serializer, model_validator

from rescuebots.errors import RescueError
from rescuebots.experiment.presets import JSON_SCHEMA, Spec, as_check, check_settings, checked, names_from, number, one_of, one_regime, text, whole
from rescuebots.experiment.study.design import (
    base_suite,
    cell_scenarios,
    cells,
    level_key,
    study_weights,
)
from rescuebots.model.scenario import LocatedError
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
    st = check_settings(StudySpec, data | {"name": data.get("name", path.stem)}, source)
    if regime is not None:
        st["regime"] = get_regime(regime).name
    if st["chunk_trials"] is None:
        st["chunk_trials"] = st["trials"]
    st["measures"] = list(dict.fromkeys(["time", "completed", "messages", *st["measures"]]))
    if "generate" in st["base"]:
        _check_prefix(st, source, "name" in data)
    st["factors"] = _check_factors(st["factors"], st["base"], source)
    st["order"] = list(st["factors"])  # the store sorts mapping keys: the factors' order is kept as a list
    if st["base"]["team"] is None and any(f.startswith("team.") for f in st["factors"]):
        st["base"]["team"] = copy.deepcopy(DEFAULT_TEAM)  # a team factor rebuilds the teams
    if st["series"] is not None and st["series"] not in st["factors"]:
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


Num = Union[int, float]  # a number as the file writes it (the settings keep 100 as 100)


def _pair(key: str) -> Any:
    """A generator range ``[least, most]`` (the world: ``[width, height]``) within its bounds."""
    kind, lo, hi = _GENERATE_RANGES[key]
    types = (int,) if kind is int else (int, float)
    what = "whole numbers" if kind is int else "numbers"
    pair = "[width, height]" if key == "world" else "[least, most]"

    def check(v: Any) -> list[Any]:
        if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, types) and not isinstance(x, bool) and lo <= x <= hi for x in v)
                and (key == "world" or v[0] <= v[1])):
            raise ValueError(f"must be {pair}, two {what} from {lo:g} to {hi:g}" + ("" if key == "world" else ", the least first")
                             + f" (got {v!r})")
        return v

    item = Annotated[int if kind is int else Num, Field(ge=lo, le=hi)]
    return checked(Optional[list[item]], check, min_length=2, max_length=2, description=f"{pair} the generator draws from")


def _share(v: Any) -> Any:
    if not number(v) or not 0 <= v <= 1:
        raise ValueError(f"must be a share from 0 to 1 (got {v!r})")
    return v


def _shapes() -> tuple[str, ...]:
    from rescuebots.scenarios.generator import SHAPES

    return tuple(SHAPES)


def _boolean(v: Any) -> bool:
    if not isinstance(v, bool):
        raise ValueError("must be true or false")
    return v


def _text(v: Any) -> str:
    if not isinstance(v, (str, type(None))):
        raise ValueError("must be text")
    return v or ""


class Generate(Spec):
    """A generated suite: its seed and count, and any generator setting (the generator's default
    otherwise); the settings keep only what the file gives."""

    seed: whole(0, 2**63 - 1, "the generator's seed")
    count: whole(1, 1000, "scenarios generated")
    team: _pair("team") = None
    parts: _pair("parts") = None
    obstacles: _pair("obstacles") = None
    dynamic: _pair("dynamic") = None
    heavy_share: checked(Optional[Annotated[Num, Field(ge=0, le=1)]], _share, description="share of heavy parts") = None
    hard_share: checked(Optional[Annotated[Num, Field(ge=0, le=1)]], _share, description="share of hard-to-find parts") = None
    concave_share: checked(Optional[Annotated[Num, Field(ge=0, le=1)]], _share, description="share of concave obstacles") = None
    world: _pair("world") = None
    detection: _pair("detection") = None
    shapes: checked(Optional[list[str]], names_from(_shapes, "non-empty list of task-graph shapes", got=True), min_length=1, description="task-graph shapes drawn from") = None

    @model_validator(mode="after")
    def _meets(self) -> "Generate":
        from rescuebots.scenarios.generator import GeneratorConfig

        try:
            GeneratorConfig.from_dict({k: v for k, v in self.model_dump(exclude_unset=True).items() if k not in ("seed", "count")})
        except (TypeError, ValueError) as e:
            raise LocatedError(("base", "generate"), f"bad generator settings ({e})") from None
        return self


def _detection(v: Any) -> list[float]:
    if not isinstance(v, list) or len(v) != 2 or not all(number(x) for x in v) or not 0 < v[0] <= v[1] <= 1000:
        raise ValueError("must be [low, high], detection ranges from 0 to 1000 units")
    return [float(x) for x in v]


class Team(Spec):
    """A rebuilt team: its size, the shares of the robot types, a lead all-rounder, detection ranges."""

    size: whole(1, 1000, "robots") = DEFAULT_TEAM["size"]
    composition: checked(dict[str, Annotated[float, Field(ge=0, le=1)]], as_check(lambda v: _composition(v, "", "")),
                         description="robot type -> share of the team (the shares sum to 1)") = DEFAULT_TEAM["composition"]
    lead: checked(bool, _boolean, description="the first robot an all-rounder") = DEFAULT_TEAM["lead"]
    detection: checked(list[Annotated[float, Field(gt=0, le=1000)]], _detection, min_length=2, max_length=2,
                       description="[low, high] detection ranges, world units") = DEFAULT_TEAM["detection"]


def _allocators() -> tuple[str, ...]:
    from rescuebots.engine.api import ALLOCATORS

    return tuple(ALLOCATORS)


def _suite(v: Any) -> str:
    if not isinstance(v, str):
        raise ValueError("must be a suite name or a folder")
    return v


def _weights(v: Any) -> Any:
    study_weights(v)  # refused unless it names a weight set
    return v


def _sections(v: Any) -> dict[str, Any]:
    if not isinstance(v, dict) or any(k not in SECTIONS for k in v):
        raise ValueError(f"must be a mapping of scenario sections ({', '.join(SECTIONS)}) to their settings")
    _check_sections(v)
    return v


class Base(Spec):
    """What every cell starts from: a suite or a generated one, the weights, the policy, conflict
    resolution, a rebuilt team (none: the scenarios' own) and scenario settings."""

    suite: checked(Optional[str], _suite, description="a shipped suite or a folder") = None
    generate: Optional[Generate] = None
    weights: checked(str, as_check(_weights), description="a named weight set or file, or NAME:TERM=VALUE,...") = "intuitive"
    allocator: checked(str, one_of(_allocators), description="the allocation policy") = "immune"
    conflicts: checked(bool, _boolean, description="conflict resolution") = True
    team: Optional[Team] = None
    scenario: checked(dict[Literal[SECTIONS], dict[str, Any]], _sections, description="scenario settings by section") = {}

    @model_validator(mode="after")
    def _one_source(self) -> "Base":
        if (self.suite is None) == (self.generate is None):
            raise LocatedError(("base",), "give either suite (a shipped suite or a folder) or generate (generator settings)")
        return self

    @model_serializer(mode="wrap")
    def _plain(self, handler: Any) -> dict[str, Any]:
        out = handler(self)
        out.pop("suite" if self.suite is None else "generate")
        if self.generate is not None:  # as the file gives it
            out["generate"] = self.generate.model_dump(exclude_unset=True)
        return out


def _factors(v: Any) -> dict[str, list[Any]]:
    if not isinstance(v, dict) or not v:
        raise ValueError("must be a mapping of factors to their lists of levels, e.g. {communication.loss: [0, 0.1, 0.3]}")
    return v


def _cost(v: Any) -> float:
    if not number(v) or not 0 <= v <= 1e6:
        raise ValueError("must be a number of steps from 0 to 1,000,000: what one more robot must save to be worth adding")
    return float(v)


def _series(v: Any) -> Any:
    if v is not None and not isinstance(v, str):
        raise ValueError("must be one of the factors: the one drawn as a line of its own in every other factor's figure")
    return v


class StudySpec(Spec):
    """A study file: a base, factors and their levels, trials, measures and an analysis (see
    :mod:`rescuebots.experiment.study`)."""

    name: text("must be a short name", 100, "the study's name (default: the file's); names generated scenarios")
    description: checked(str, _text, description="what the study is") = ""
    question: checked(str, _text, description="the question it answers") = ""
    base: Base
    factors: checked(dict[str, list[Any]], _factors, description="factor -> its levels: allocator, weights, conflicts, team.size, "
                     "team.composition, or a field of a scenario section such as communication.range")
    trials: whole(1, 100_000, "trials of each cell, on common random numbers") = 10
    chunk_trials: whole(1, 100_000, "trials per stored chunk (default: trials)") = None
    seed: whole(0, 2**63 - 1, "the seed of the trials") = 2027
    measures: checked(list[Literal[MEASURES]], names_from(MEASURES, "list of measures"), min_length=1, description="what is measured") = ["time", "completed", "messages"]
    analysis: checked(Literal[ANALYSES], one_of(ANALYSES), description="an extra analysis of the report") = "none"
    cost_per_robot: checked(float, _cost, ge=0, le=1e6, description="steps one more robot must save to be worth adding") = 10.0
    series: checked(Optional[str], _series, description="the factor drawn as a line of its own in the others' figures") = None
    regime: checked(Literal[tuple(regime_names())], one_regime("a study"), description="the regime the study runs in") = LEGACY


def study_schema() -> dict[str, Any]:
    """The JSON Schema of a study file."""
    schema = StudySpec.model_json_schema()
    schema["required"] = ["base", "factors"]  # the name defaults to the file's
    return {"$schema": JSON_SCHEMA, "title": "rescuebots study"} | {k: v for k, v in schema.items() if k != "title"}


def _check_sections(sections: dict[str, Any]) -> None:
    """Each section of ``base.scenario`` is a mapping its own bounds allow (so that a level is never blamed for it)."""
    from pydantic import ValidationError

    from rescuebots.model import scenario as model

    classes = {"communication": model.Communication, "limits": model.Limits, "protocol": model.Protocol, "faults": model.Faults}
    for name, values in sections.items():
        at = ("base", "scenario", name)
        if not isinstance(values, dict):
            raise LocatedError(at, f"must be a mapping of {name} settings, e.g. {{loss: 0.1}} for communication")
        try:
            classes[name].model_validate(values)
        except ValidationError as e:  # its first error, on one line
            err = e.errors()[0]
            raise LocatedError((*at, *err["loc"]), f"is not allowed ({err['msg']})") from None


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
