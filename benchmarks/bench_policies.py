"""Each allocation policy's speed on paper50, beside the immune protocol's (run by hand; figures in docs/performance.md).

    python benchmarks/bench_policies.py [--trials 20] [--repeats 3] [--threads N] [--json]

Times ``evaluate`` on ``paper50`` with the intuitive weights (what the policies other than immune
ignore) for every policy, on all cores and on one thread, each the best of ``--repeats`` timings
after a warm-up, and prints robot-steps per second and missions per second.
"""

from __future__ import annotations

import argparse
import json
import os
import time


def rate(suite, allocator: str, trials: int, repeats: int) -> dict[str, float]:
    from rescuebots.engine.api import evaluate
    from rescuebots.model.weights import load_weights

    w = load_weights("intuitive")
    evaluate(suite, w, trials=1, seed=0, allocator=allocator)  # warm-up: load the compiled code
    best = None
    for k in range(repeats):
        t = time.perf_counter()
        ev = evaluate(suite, w, trials=trials, seed=k, allocator=allocator)
        dt = time.perf_counter() - t
        r = {"robot_steps_per_s": ev.robot_steps / dt, "missions_per_s": ev.scores.size / dt, "median_S": float(
            __import__("numpy").median(ev.suite_scores[0]))}
        if best is None or r["robot_steps_per_s"] > best["robot_steps_per_s"]:
            best = r
    assert best is not None
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    import numba

    from rescuebots.engine.api import ALLOCATORS
    from rescuebots.scenarios.library import load_suite

    suite = load_suite("paper50")
    out: dict[str, dict[str, float]] = {}
    for threads in (os.cpu_count() or 1, 1):
        numba.set_num_threads(threads)
        for alloc in ALLOCATORS:
            out[f"{alloc}@{threads}"] = rate(suite, alloc, a.trials, a.repeats)
    if a.json:
        print(json.dumps(out, indent=2))
        return
    print(f"{'policy':<10} {'threads':>7} {'robot-steps/s':>14} {'missions/s':>11} {'vs immune':>9}")
    for key, r in out.items():
        alloc, threads = key.split("@")
        ref = out[f"immune@{threads}"]["robot_steps_per_s"]
        print(f"{alloc:<10} {threads:>7} {r['robot_steps_per_s']:>14,.0f} {r['missions_per_s']:>11,.0f} {r['robot_steps_per_s'] / ref:>9.2f}")


if __name__ == "__main__":
    main()
