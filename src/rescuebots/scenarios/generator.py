"""A seeded generator of varied scenarios, and the paper's cart example.

Every scenario comes from its own ``np.random.Generator`` built from ``SeedSequence([seed,
index])``, so scenario ``index`` of a suite depends on the seed and its index alone. Values are
rounded to two decimals so that the files are readable and round-trip exactly.

What varies (see :class:`GeneratorConfig`): the team (size and robot types: pushers, grippers,
lifters, all-rounders), the parts (count, weight, effort, capability; a share too heavy for one
robot, a share hard to push: weight times effort far above a robot's capacity), the debris (circles and rectangles, sometimes a U-shaped wall between parts and the goal),
dynamic obstacles, detection ranges, and the task graph's shape (the cart of the paper's section
3.2, chain, tree, star, random, none; a suite cycles through them). Each scenario is checked to be
valid and solvable: every robot and part can reach the goal on the navigation grid.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any

import numpy as np

from rescuebots.model.geometry import point_obstacle_distance
from rescuebots.errors import RescueError
from rescuebots.model.io import scenario_from_data
from rescuebots.model.scenario import Scenario

SHAPES: tuple[str, ...] = ("cart", "chain", "tree", "star", "random", "none")

#: Robot types: capabilities, capacity range, speed range, detection range.
ROBOT_TYPES: dict[str, tuple[list[str], tuple[float, float], tuple[float, float]]] = {
    "pusher": (["push"], (2.0, 4.0), (0.8, 1.3)),
    "gripper": (["grip"], (1.0, 2.0), (1.0, 1.6)),
    "lifter": (["lift", "push"], (3.0, 6.0), (0.6, 1.0)),
    "allround": (["push", "grip", "lift"], (2.0, 3.5), (0.8, 1.2)),
}

#: The cart of the paper's section 3.2: (id, capability, weight, effort, radius).
CART_PARTS: tuple[tuple[str, str, float, float, float], ...] = (
    ("wheel-1", "push", 2.0, 1.2, 1.5),
    ("wheel-2", "push", 2.0, 1.2, 1.5),
    ("wheel-3", "push", 2.0, 1.2, 1.5),
    ("wheel-4", "push", 2.0, 1.2, 1.5),
    ("shaft-1", "lift", 3.0, 1.5, 1.2),
    ("shaft-2", "lift", 3.0, 1.5, 1.2),
    ("bed", "push", 6.0, 2.0, 2.5),
    ("handle", "grip", 1.0, 1.0, 0.8),
    ("screw-1", "grip", 0.5, 0.6, 0.5),
    ("screw-2", "grip", 0.5, 0.6, 0.5),
)
CART_EDGES: tuple[tuple[str, str], ...] = (
    ("wheel-1", "shaft-1"), ("wheel-2", "shaft-1"), ("wheel-3", "shaft-2"), ("wheel-4", "shaft-2"),
    ("shaft-1", "screw-1"), ("shaft-2", "screw-2"), ("screw-1", "bed"), ("screw-2", "bed"), ("bed", "handle"),
)


@dataclass(frozen=True)
class GeneratorConfig:
    """Ranges the generator draws from (inclusive)."""

    team: tuple[int, int] = (3, 10)
    parts: tuple[int, int] = (3, 12)
    obstacles: tuple[int, int] = (0, 12)
    dynamic: tuple[int, int] = (0, 3)
    heavy_share: float = 0.25
    hard_share: float = 0.2
    concave_share: float = 0.2
    world: tuple[float, float] = (100.0, 100.0)
    detection: tuple[float, float] = (6.0, 14.0)
    shapes: tuple[str, ...] = SHAPES

    def to_dict(self) -> dict[str, Any]:
        """Plain data (for a suite's manifest)."""
        d = asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "GeneratorConfig":
        """Inverse of :meth:`to_dict`."""
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


def _r(x: float) -> float:
    return float(round(float(x), 2))


@dataclass
class _Builder:
    rng: np.random.Generator
    W: float
    H: float
    obstacles: list[dict[str, Any]] = field(default_factory=list)
    bodies: list[tuple[float, float, float]] = field(default_factory=list)

    def free_point(self, radius: float, margin: float, avoid: tuple[float, float, float] | None = None) -> list[float]:
        obs = _pack(self.obstacles)
        for _ in range(2000):
            x = _r(self.rng.uniform(radius + 1, self.W - radius - 1))
            y = _r(self.rng.uniform(radius + 1, self.H - radius - 1))
            if any(point_obstacle_distance(x, y, obs[k]) < radius + margin for k in range(obs.shape[0])):
                continue
            if avoid is not None and math.hypot(x - avoid[0], y - avoid[1]) < avoid[2]:
                continue
            if any(math.hypot(x - bx, y - by) < radius + br + 0.5 for bx, by, br in self.bodies):
                continue
            self.bodies.append((x, y, radius))
            return [x, y]
        raise RuntimeError("no free point found")  # pragma: no cover - the world is mostly free


def _pack(obstacles: list[dict[str, Any]]) -> np.ndarray:
    rows = np.zeros((len(obstacles), 5))
    for k, ob in enumerate(obstacles):
        if ob["shape"] == "circle":
            rows[k] = (0, ob["position"][0], ob["position"][1], ob["radius"], 0)
        else:
            rows[k] = (1, ob["min"][0], ob["min"][1], ob["max"][0], ob["max"][1])
    return rows


def _graph(shape: str, ids: list[str], rng: np.random.Generator) -> list[list[str]]:
    n = len(ids)
    if shape == "chain":
        return [[ids[i], ids[i + 1]] for i in range(n - 1)]
    if shape == "tree":
        return [[ids[int(rng.integers(0, i))], ids[i]] for i in range(1, n)]
    if shape == "star":
        return [[ids[0], ids[i]] for i in range(1, n)]
    if shape == "random":
        edges = [[ids[int(rng.integers(0, i))], ids[i]] for i in range(1, n)]
        seen = {frozenset(e) for e in edges}
        for _ in range(n // 2):
            a, b = (int(v) for v in rng.choice(n, 2, replace=False))
            if frozenset((ids[a], ids[b])) not in seen:
                seen.add(frozenset((ids[a], ids[b])))
                edges.append([ids[a], ids[b]])
        return edges
    return []


def _solvable(data: dict[str, Any]) -> bool:
    """Whether a draft is a valid scenario (validation refuses any body cut off from the goal) in
    which every body's own cell reaches the goal: stricter than validation, which also lets a body
    standing in the inflated margin of debris back out (:func:`rescuebots.model.grid.unreachable`),
    so that the generator's scenarios, and the shipped suites, are what they always were."""
    from rescuebots.model.grid import unreachable

    try:
        s = scenario_from_data(data, "<generated>")
    except RescueError:
        return False
    return unreachable(s, back_out=False) is None


def generate_scenario(seed: int, index: int, config: GeneratorConfig | None = None, name: str | None = None) -> Scenario:
    """Make scenario ``index`` of the suite with ``seed``.

    Args:
        seed: The suite's seed.
        index: The scenario's index; its graph shape is ``config.shapes[index % len(shapes)]``.
        config: The ranges to draw from.
        name: The scenario's name (default ``gen-{seed}-{index:02d}``).
    """
    cfg = config or GeneratorConfig()
    shape = cfg.shapes[index % len(cfg.shapes)]
    name = name or f"gen-{seed}-{index:02d}"
    for attempt in range(100):
        rng = np.random.default_rng(np.random.SeedSequence([seed, index, attempt]))
        try:
            # after fifty crowded failures, try without debris (it always fits)
            data = _draw(rng, cfg if attempt < 50 else replace(cfg, obstacles=(0, 0), concave_share=0.0), shape, name)
        except RuntimeError:  # no free place left in a crowded world
            continue
        if data is not None and _solvable(data):
            return scenario_from_data(data, name)
    raise RuntimeError(f"could not generate a solvable scenario for seed {seed} index {index}")  # pragma: no cover


def _draw(rng: np.random.Generator, cfg: GeneratorConfig, shape: str, name: str) -> dict[str, Any] | None:
    W, H = cfg.world
    b = _Builder(rng, W, H)
    goal = [_r(rng.uniform(0.3 * W, 0.7 * W)), _r(rng.uniform(0.3 * H, 0.7 * H))]
    goal_r = _r(rng.uniform(5.0, 8.0))
    # Debris.
    n_obs = int(rng.integers(cfg.obstacles[0], cfg.obstacles[1] + 1))
    if rng.random() < cfg.concave_share and n_obs >= 1:
        # A U-shaped wall opening away from the goal: three rectangles.
        cx = _r(rng.uniform(0.15 * W, 0.85 * W))
        cy = _r(rng.uniform(0.15 * H, 0.85 * H))
        if math.hypot(cx - goal[0], cy - goal[1]) > goal_r + 20:
            s, t = _r(rng.uniform(8, 14)), 1.5
            side = 1.0 if goal[1] > cy else -1.0  # the closed side faces the goal
            base_y = cy + side * s
            b.obstacles += [
                {"id": "u-base", "shape": "rect", "min": [_r(cx - s), _r(min(base_y, base_y + side * t))], "max": [_r(cx + s), _r(max(base_y, base_y + side * t))]},
                {"id": "u-left", "shape": "rect", "min": [_r(cx - s - t), _r(cy - s)], "max": [_r(cx - s), _r(cy + s + t)]},
                {"id": "u-right", "shape": "rect", "min": [_r(cx + s), _r(cy - s)], "max": [_r(cx + s + t), _r(cy + s + t)]},
            ]
            b.obstacles = [o for o in b.obstacles if 0 <= o["min"][0] and o["max"][0] <= W and 0 <= o["min"][1] and o["max"][1] <= H]
            n_obs = max(0, n_obs - 3)
    for k in range(n_obs):
        if rng.random() < 0.5:
            r = _r(rng.uniform(2.0, 6.0))
            pos = [_r(rng.uniform(r, W - r)), _r(rng.uniform(r, H - r))]
            if math.hypot(pos[0] - goal[0], pos[1] - goal[1]) < goal_r + r + 4:
                continue
            b.obstacles.append({"id": f"c{k}", "shape": "circle", "position": pos, "radius": r})
        else:
            w, h = _r(rng.uniform(2.0, 14.0)), _r(rng.uniform(2.0, 14.0))
            x0, y0 = _r(rng.uniform(0, W - w)), _r(rng.uniform(0, H - h))
            box = np.array([1, x0, y0, x0 + w, y0 + h])
            if point_obstacle_distance(goal[0], goal[1], box) < goal_r + 4:
                continue
            b.obstacles.append({"id": f"b{k}", "shape": "rect", "min": [x0, y0], "max": [_r(x0 + w), _r(y0 + h)]})
    # Team.
    n_team = int(rng.integers(cfg.team[0], cfg.team[1] + 1))
    types = list(ROBOT_TYPES)
    kinds = [types[i % 4] for i in range(min(n_team, 4))]  # every capability present
    kinds += [types[int(rng.integers(0, 4))] for _ in range(n_team - len(kinds))]
    rng.shuffle(kinds)
    det = cfg.detection
    robots = []
    for i, kind in enumerate(kinds):
        caps, capr, spr = ROBOT_TYPES[kind]
        robots.append({
            "id": f"{kind}-{i}",
            "position": b.free_point(0.5, 1.0),
            "heading": _r(rng.uniform(-math.pi, math.pi)),
            "speed": _r(rng.uniform(*spr)),
            "turn_rate": _r(rng.uniform(0.3, 0.8)),
            "capabilities": list(caps),
            "capacity": _r(rng.uniform(*capr)),
            "operating_cost": _r(len(caps) * rng.uniform(0.8, 1.2)),
            "detection_range": _r(rng.uniform(*det)),
        })
    # Parts.
    if shape == "cart":
        specs = [(pid, cap, w, e, rad) for pid, cap, w, e, rad in CART_PARTS]
    else:
        n_parts = int(rng.integers(cfg.parts[0], cfg.parts[1] + 1))
        specs = []
        present = [c for c in ("push", "grip", "lift") if any(c in r["capabilities"] for r in robots)]
        for j in range(n_parts):
            cap = ["push", "grip", "lift"][int(rng.integers(0, 3))]
            if cap not in present:  # small teams lack a capability: use one they have
                cap = present[0]
            capable = sorted((r["capacity"] for r in robots if cap in r["capabilities"]), reverse=True)
            if len(capable) >= 2 and rng.random() < cfg.heavy_share:
                w = _r(rng.uniform(capable[0] + 0.1, capable[0] + capable[1]))
            else:
                w = _r(rng.uniform(0.3, capable[0]))
            e = _r(rng.uniform(0.5, 2.0))
            if rng.random() < cfg.hard_share:
                # hard to push (MODEL.md 4): weight x effort 2.5 to 4 times a typical capable robot's
                # capacity, so that it moves alone below the difficulty threshold and aid speeds it up
                typical = float(np.median(capable))
                e = _r(max(e, rng.uniform(2.5, 4.0) * typical / w))
            specs.append((f"p{j}", cap, w, e, _r(rng.uniform(0.5, 2.0))))
    parts = []
    for pid, cap, w, e, rad in specs:
        capable = sum(r["capacity"] for r in robots if cap in r["capabilities"])
        if w > capable:
            return None
        parts.append({
            "id": pid, "position": b.free_point(rad, 1.5, (goal[0], goal[1], goal_r + 6)),
            "radius": rad, "weight": w, "effort": e, "capability": cap,
        })
    edges = [list(e) for e in CART_EDGES] if shape == "cart" else _graph(shape, [p["id"] for p in parts], rng)
    dyn = []
    for k in range(int(rng.integers(cfg.dynamic[0], cfg.dynamic[1] + 1))):
        rad = _r(rng.uniform(1.0, 2.5))
        dyn.append({
            "id": f"d{k}", "position": b.free_point(rad, 1.0), "radius": rad,
            "speed": _r(rng.uniform(0.2, 0.8)), "heading": _r(rng.uniform(-math.pi, math.pi)),
            "motion": "bounce" if rng.random() < 0.5 else "random_walk",
        })
    return {
        "name": name,
        "description": f"generated: graph {shape}, {len(robots)} robots, {len(parts)} parts, {len(b.obstacles)} obstacles, {len(dyn)} moving",
        "world": {"width": W, "height": H},
        "goal": {"position": goal, "radius": goal_r},
        "obstacles": b.obstacles, "dynamic_obstacles": dyn, "robots": robots, "parts": parts, "edges": edges,
    }


def generate_suite(seed: int, count: int, config: GeneratorConfig | None = None, prefix: str | None = None) -> list[Scenario]:
    """Make ``count`` scenarios; scenario ``i`` is :func:`generate_scenario` ``(seed, i)``.

    Args:
        seed: The suite's seed.
        count: How many scenarios.
        config: The ranges to draw from.
        prefix: Names are ``{prefix}-{i:02d}`` (default ``gen-{seed}``).
    """
    prefix = prefix or f"gen-{seed}"
    return [generate_scenario(seed, i, config, f"{prefix}-{i:02d}") for i in range(count)]


def make_cart() -> Scenario:
    """The paper's example (section 3.2): a cart to be assembled from wheels, shafts, a bed, a
    handle and screws, by a team of which two robots can only push large parts."""
    robots = [
        {"id": "pusher-1", "position": [8.0, 8.0], "heading": 0.78, "speed": 1.0, "capabilities": ["push"], "capacity": 3.0, "detection_range": 10.0},
        {"id": "pusher-2", "position": [92.0, 8.0], "heading": 2.36, "speed": 1.1, "capabilities": ["push"], "capacity": 3.5, "detection_range": 10.0},
        {"id": "gripper-1", "position": [8.0, 92.0], "heading": -0.78, "speed": 1.4, "capabilities": ["grip"], "capacity": 1.5, "detection_range": 12.0},
        {"id": "gripper-2", "position": [92.0, 92.0], "heading": -2.36, "speed": 1.3, "capabilities": ["grip"], "capacity": 1.2, "detection_range": 12.0},
        {"id": "lifter-1", "position": [50.0, 5.0], "heading": 1.57, "speed": 0.8, "capabilities": ["lift", "push"], "capacity": 5.0, "detection_range": 8.0},
        {"id": "allround-1", "position": [5.0, 50.0], "heading": 0.0, "speed": 1.0, "capabilities": ["push", "grip", "lift"], "capacity": 3.0, "detection_range": 10.0},
    ]
    where = {
        "wheel-1": [20.0, 75.0], "wheel-2": [80.0, 78.0], "wheel-3": [25.0, 20.0], "wheel-4": [78.0, 25.0],
        "shaft-1": [35.0, 85.0], "shaft-2": [65.0, 15.0], "bed": [85.0, 50.0], "handle": [15.0, 40.0],
        "screw-1": [60.0, 88.0], "screw-2": [40.0, 12.0],
    }
    parts = [
        {"id": pid, "position": where[pid], "radius": rad, "weight": w, "effort": e, "capability": cap}
        for pid, cap, w, e, rad in CART_PARTS
    ]
    obstacles = [
        {"id": "rubble-1", "shape": "circle", "position": [30.0, 60.0], "radius": 5.0},
        {"id": "rubble-2", "shape": "circle", "position": [70.0, 35.0], "radius": 4.0},
        {"id": "wall-1", "shape": "rect", "min": [45.0, 70.0], "max": [60.0, 73.0]},
        {"id": "wall-2", "shape": "rect", "min": [62.0, 55.0], "max": [65.0, 68.0]},
        {"id": "slab", "shape": "rect", "min": [20.0, 28.0], "max": [32.0, 32.0]},
    ]
    return scenario_from_data({
        "name": "cart",
        "description": "The paper's example (section 3.2): assemble a cart from wheels, shafts, a bed, a handle and screws. "
        "Pushers move only large parts; grippers the small ones; the bed needs two robots.",
        "goal": {"position": [50.0, 50.0], "radius": 6.0},
        "obstacles": obstacles,
        "dynamic_obstacles": [{"id": "dog", "position": [50.0, 30.0], "radius": 1.5, "speed": 0.5, "heading": 0.5, "motion": "random_walk"}],
        "robots": robots, "parts": parts, "edges": [list(e) for e in CART_EDGES],
    }, "cart")
