"""A study's design: its cells (the full factorial of its levels), each cell's run (policy,
weights, conflicts) and scenarios (the base with the cell's levels, the team rebuilt from robot
types where the study asks)."""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.formatting import level_text
from rescuebots.model.scenario import Scenario
from rescuebots.scenarios.regimes import LEGACY, get_regime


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


def level_key(factor: str, v: Any) -> str:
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
            raise RescueError(e.detail, source=source, field="base.suite") from None
    g = dict(b["generate"])
    seed, count = g.pop("seed"), g.pop("count")
    try:
        return generate_suite(seed, count, GeneratorConfig.from_dict(g), prefix=f"{settings['name']}-{seed}")
    except (RuntimeError, ValueError) as e:  # no room for everything it must place, say
        raise RescueError(f"the generator cannot make these scenarios ({e}); give a larger world, or fewer robots, parts or obstacles",
                          source=source, field="base.generate") from None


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
            raise RescueError(f"no place found for robot {i} in scenario {scenario.name} that reaches the goal", source=source, field="base.team")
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
            raise RescueError(f"the cell {cell_label(levels) or '(base)'} makes scenario {s.name} invalid: {e}", source=source,
                              field="factors") from None
    return out
