"""The learning environment's speed against the batch size and the team size, beside the engine's own (run by hand; its table in docs/guide/learning.md).

    python benchmarks/bench_env.py [--envs 1,16,256,4096] [--teams 4,16,64] [--seconds 3] [--json]

For each team size, the first eight paper50 sites get a team of that size (the studies' team
builder, :func:`rescuebots.experiment.study.design.build_team`); the environment cycles through them.
Each row times :class:`rescuebots.env.BatchedRescueEnv` for about ``--seconds`` after a warm-up,
in the allocation mode with ``allocator="immune"`` and every action ``KEEP`` (so that the
missions are the engine's own, and the rates compare like with like), and reports environment
steps per second (batch steps x environments), the engine steps they ran per second and
robot-steps per second; the last column is the engine's own rate (``evaluate``, no environment)
on the same missions, in robot-steps per second.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np


def sites(team: int) -> list:
    from rescuebots.experiment.study.spec import DEFAULT_TEAM
    from rescuebots.experiment.study.design import build_team
    from rescuebots.model.io import scenario_from_data, to_data
    from rescuebots.scenarios.library import load_suite

    out = []
    for i, s in enumerate(load_suite("paper50").scenarios[:8]):
        robots = build_team(s, i, DEFAULT_TEAM, team, DEFAULT_TEAM["composition"], seed=0)
        out.append(scenario_from_data(to_data(s) | {"name": f"{s.name}-t{team}", "robots": robots}, "bench"))
    return out


def env_rate(suite: list, num_envs: int, seconds: float) -> dict[str, float]:
    from rescuebots.env import BatchedRescueEnv
    from rescuebots.model.weights import load_weights

    env = BatchedRescueEnv(suite, num_envs=num_envs, allocator="immune", weights=load_weights("intuitive"))
    env.reset(seed=0)
    keep = np.zeros((num_envs, env.max_robots), dtype=np.int64)
    env.step(keep)  # warm-up
    n = 0
    ran = 0
    robot_steps = 0
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        _, _, _, _, info = env.step(keep)
        n += 1
        ran += int(info["steps"].sum())
        robot_steps += int((info["steps"] * env.robots_per_env).sum())
    dt = time.perf_counter() - t0
    return {"env_steps_per_s": n * num_envs / dt, "engine_steps_per_s": ran / dt, "robot_steps_per_s": robot_steps / dt,
            "batch_steps": n}


def engine_rate(suite: list, trials: int) -> float:
    from rescuebots.engine.api import evaluate
    from rescuebots.model.weights import load_weights

    w = load_weights("intuitive")
    evaluate(suite, w, trials=1, seed=0)
    t = time.perf_counter()
    ev = evaluate(suite, w, trials=trials, seed=0)
    return ev.robot_steps / (time.perf_counter() - t)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", default="1,16,256,4096")
    ap.add_argument("--teams", default="4,16,64")
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    rows = []
    for team in [int(x) for x in a.teams.split(",")]:
        suite = sites(team)
        eng = engine_rate(suite, trials=64)  # 512 missions: a batch the engine runs at its full rate
        for e in [int(x) for x in a.envs.split(",")]:
            r = env_rate(suite, e, a.seconds) | {"team": team, "num_envs": e, "engine_robot_steps_per_s": eng}
            rows.append(r)
            if not a.json:
                print(f"team {team:>3}  envs {e:>5}  env-steps/s {r['env_steps_per_s']:>10,.0f}  engine steps/s {r['engine_steps_per_s']:>9,.0f}"
                      f"  robot-steps/s {r['robot_steps_per_s']:>11,.0f}  engine alone {eng:>11,.0f}", flush=True)
    if a.json:
        print(json.dumps({"cores": os.cpu_count(), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
