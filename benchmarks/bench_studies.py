"""What a study costs beside its missions, and how fast its cells run by team size (run by hand; figures in the issue notes).

    python benchmarks/bench_studies.py [--study team-size] [--trials 4] [--json]

For a shipped study (or a file), times the check of the whole file (every cell's scenarios built
and validated, as ``rescuebots study`` does before anything runs), then each cell's build
(scenarios and packing) and its missions on all cores at ``--trials`` trials, and prints, per
cell, missions per second and robot-steps per second, and the share of the wall time that is
not the engine's.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default="team-size")
    ap.add_argument("--trials", type=int, default=4)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()

    from rescuebots.engine.api import evaluate, warm_up
    from rescuebots.engine.pack import pack
    from rescuebots.experiment.study.design import base_suite, cell_label, cell_scenarios, cells, run_of
    from rescuebots.experiment.study.spec import load_study

    warm_up()
    t0 = time.perf_counter()
    settings = load_study(a.study)
    check_s = time.perf_counter() - t0
    base = base_suite(settings)
    cache: dict = {}
    rows = []
    for levels in cells(settings):
        t1 = time.perf_counter()
        scen = cell_scenarios(settings, base, levels, cache=cache)
        packed = pack(scen)
        t2 = time.perf_counter()
        allocator, w, conflicts = run_of(settings, levels)
        ev = evaluate(packed, w, trials=a.trials, seed=settings["seed"], conflicts=conflicts, allocator=allocator)
        t3 = time.perf_counter()
        robots = np.array([len(s.robots) for s in scen])
        n = ev.steps[0].size
        rows.append({"cell": cell_label(levels), "build_s": round(t2 - t1, 3), "run_s": round(t3 - t2, 3),
                     "missions_per_s": round(n / (t3 - t2), 1),
                     "robot_steps_per_s": round(float((ev.steps[0] * robots[None, :]).sum()) / (t3 - t2))})
    total_build = sum(r["build_s"] for r in rows)
    total_run = sum(r["run_s"] for r in rows)
    out = {"study": a.study, "trials": a.trials, "check_s": round(check_s, 2), "build_s": round(total_build, 2), "run_s": round(total_run, 2),
           "not_engine_share": round((check_s + total_build) / (check_s + total_build + total_run), 3), "cells": rows}
    if a.json:
        print(json.dumps(out, indent=2))
        return
    print(f"{a.study}: check {check_s:.1f} s, build {total_build:.1f} s, missions {total_run:.1f} s "
          f"({100 * out['not_engine_share']:.0f}% of the wall time is not the engine's), {a.trials} trials per cell")
    print(f"{'cell':<40} {'build s':>8} {'run s':>8} {'missions/s':>11} {'robot-steps/s':>14}")
    for r in rows:
        print(f"{r['cell']:<40} {r['build_s']:>8.2f} {r['run_s']:>8.2f} {r['missions_per_s']:>11,.0f} {r['robot_steps_per_s']:>14,}")


if __name__ == "__main__":
    main()
