"""How the engine's cost per robot-step grows with the team, at constant density.

    python benchmarks/scaling.py [--sizes 10 30 100 300 1000] [--steps 400] [--repeats 3] [--no-bodies] [--json]

Each size N is a seeded random mission with N robots (half pushers, half grippers), 2N parts (one
in ten too heavy for one robot), N/2 small debris boxes and no moving obstacles, in a square world whose area grows with N (2,500 square units
per robot: paper50's density, 4 robots in 100 x 100), a communication range of 25 units without
relay, 1% message loss, and navigation cells of 2 units or, where a distance field per part would
not fit the engine's memory bound, the smallest that fits (8.7 units at 1,000 robots). Every size runs the same number of steps (the missions
do not finish); the figure is robot-steps per second on one thread (missions one after another,
at least 200,000 robot-steps per timing), the best of ``--repeats`` timings after a warm-up, and
the cost of a robot-step relative to the smallest size.
Run by hand; the table goes in docs/architecture.md.
"""

from __future__ import annotations

import argparse
import json
import math
import time


def mission(n: int, steps: int, bodies: bool = True):  # noqa: ANN201 - a Scenario
    """The benchmark's mission with ``n`` robots (seeded; the same at every run); ``bodies``: world.robot_collisions."""
    import numpy as np

    from rescuebots.model.io import scenario_from_data
    from rescuebots.model.scenario import MAX_FIELD_CELLS

    rng = np.random.default_rng(np.random.SeedSequence([11, n]))
    side = round(50.0 * math.sqrt(n), 1)
    nav_cell = max(2.0, math.ceil(10 * side / math.sqrt(MAX_FIELD_CELLS / (2 * n + 1))) / 10)
    goal = [side / 2, side / 2]

    boxes: list[tuple[float, float, float, float]] = []
    gap = 3.0 + 2 * nav_cell  # clear of the debris as the navigation grid inflates it

    placed: dict[tuple[int, int], list[tuple[float, float, float]]] = {}  # bodies so far, binned in 2-unit cells

    def spot(margin: float, radius: float = 0.0) -> list[float]:
        """A point clear of the goal and the boxes and, for a body of ``radius``, of the bodies placed
        so far (bodies never overlap: the validator refuses it, MODEL.md 2)."""
        while True:
            p = rng.uniform(margin, side - margin, 2)
            if math.dist(p, goal) > 20.0 and all(not (x0 - gap < p[0] < x1 + gap and y0 - gap < p[1] < y1 + gap)
                                                   for x0, y0, x1, y1 in boxes):
                x, y = (round(float(v), 2) for v in p)
                if radius <= 0.0:
                    return [x, y]
                cx, cy = int(x // 2.0), int(y // 2.0)
                near = [b for i in (-1, 0, 1) for j in (-1, 0, 1) for b in placed.get((cx + i, cy + j), [])]
                if all((x - bx) ** 2 + (y - by) ** 2 >= (radius + br) ** 2 for bx, by, br in near):
                    placed.setdefault((cx, cy), []).append((x, y, radius))
                    return [x, y]

    obstacles = []
    for k in range(n // 2):  # small boxes, every one well clear of the goal and of one another
        x, y = spot(10.0)
        wd, ht = (round(float(v), 2) for v in rng.uniform(1.0, 3.0, 2))
        boxes.append((x, y, x + wd, y + ht))
        obstacles.append({"id": f"b{k}", "shape": "rect", "min": [x, y], "max": [round(x + wd, 2), round(y + ht, 2)]})
    caps = ["push", "grip"]
    robots = [{"id": f"r{k}", "position": spot(2.0, 0.5), "heading": round(float(rng.uniform(-3, 3)), 2), "speed": 1.0,
               "capabilities": [caps[k % 2]], "capacity": 2.0, "detection_range": 10.0} for k in range(n)]
    parts = [{"id": f"p{k}", "position": spot(3.0, 1.0), "radius": 1.0, "weight": 3.0 if k % 10 == 0 else 1.5, "effort": 1.0,
              "capability": caps[k % 2]} for k in range(2 * n)]
    data = {"name": f"scale-{n}", "world": {"width": side, "height": side, "robot_collisions": bodies}, "goal": {"position": goal, "radius": 5.0},
            "robots": robots, "parts": parts, "obstacles": obstacles,
            "communication": {"loss": 0.01, "range": 25.0, "relay": False},
            "protocol": {"nav_cell": nav_cell}, "limits": {"step_limit": steps}}
    return scenario_from_data(data, f"scale-{n}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 30, 100, 300, 1000])
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--no-bodies", action="store_true", help="world.robot_collisions off (robots pass through one another)")
    a = ap.parse_args()
    import numba

    numba.set_num_threads(1)
    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights

    w = load_weights("intuitive")
    rows = []
    for n in a.sizes:
        s = mission(n, a.steps, bodies=not a.no_bodies)
        run_mission(s, w, seed=1)  # warm-up (and compile)
        k = max(1, math.ceil(200_000 / (n * a.steps)))  # missions per timing: at least 200,000 robot-steps
        best = math.inf
        for rep in range(a.repeats):
            t = time.perf_counter()
            work = 0
            for trial in range(k):
                r = run_mission(s, w, seed=1 + rep, trial=trial)
                work += r.steps * n
            best = min(best, (time.perf_counter() - t) / work)
        rows.append({"robots": n, "parts": 2 * n, "world": s.world.width, "steps": r.steps,
                     "robot_steps_per_s": 1.0 / best, "us_per_robot_step": best * 1e6})
    base = rows[0]["us_per_robot_step"]
    for row in rows:
        row["cost_vs_smallest"] = row["us_per_robot_step"] / base
    if a.json:
        print(json.dumps(rows, indent=2))
        return
    print(f"{'robots':>7} {'parts':>6} {'world':>7} {'robot-steps/s':>14} {'us/robot-step':>14} {'x smallest':>10}")
    for row in rows:
        print(f"{row['robots']:>7} {row['parts']:>6} {row['world']:>7.0f} {row['robot_steps_per_s']:>14,.0f} "
              f"{row['us_per_robot_step']:>14.2f} {row['cost_vs_smallest']:>10.2f}")


if __name__ == "__main__":
    main()
