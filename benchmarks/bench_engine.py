"""Engine speed against the reference ceiling, in one run (see ../shared/bench/README.md).

    python benchmarks/bench_engine.py [--trials 40] [--json] [--limit-kernel PATH]

Measures robot-steps per second of ``evaluate`` on ``paper50`` with the intuitive weights (all
cores), then the bare ``limit_kernel.py`` of the shared benchmarks in the same process, and prints
both and their ratio. Run by hand; the figures go in docs/performance.md.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import time
from pathlib import Path


def limit_kernel_rate(path: Path) -> float:
    """robot-steps/s of the shared limit kernel, as its own __main__ measures it."""
    import numba

    spec = importlib.util.spec_from_file_location("limit_kernel", path)
    mod = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    # numba cannot reload the cached code of a module loaded from a path ("No module named
    # '<dynamic>'"): give it an empty cache folder of its own, so it compiles afresh each run
    import tempfile

    saved, numba.config.CACHE_DIR = numba.config.CACHE_DIR, tempfile.mkdtemp(prefix="limit-kernel-")
    try:
        spec.loader.exec_module(mod)
    finally:
        numba.config.CACHE_DIR = saved
    mod.set_num_threads(os.cpu_count() or 1)
    mod.batch(4, 10, 20, 10)
    n, steps = 2000, 1000
    t = time.perf_counter()
    mod.batch(n, 10, 20, steps)
    return n * steps * 10 / (time.perf_counter() - t)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=40)
    ap.add_argument("--repeats", type=int, default=3, help="take the best of this many timings of each")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--limit-kernel", type=Path, default=Path(__file__).resolve().parents[2] / "shared" / "bench" / "limit_kernel.py")
    a = ap.parse_args()
    from rescuebots.engine.bench import measure

    engine = max((measure(trials=a.trials, seed=k) for k in range(a.repeats)), key=lambda r: r["robot_steps_per_s"])
    ceiling = max(limit_kernel_rate(a.limit_kernel) for _ in range(a.repeats))
    out = {
        "engine_robot_steps_per_s": engine["robot_steps_per_s"], "engine_missions_per_s": engine["missions_per_s"],
        "limit_kernel_robot_steps_per_s": ceiling, "ratio": engine["robot_steps_per_s"] / ceiling,
        "first_call_s": engine["first_call_s"], "threads": engine["threads"], "trials": a.trials,
    }
    if a.json:
        print(json.dumps(out, indent=2))
        return
    print(f"engine  (paper50, intuitive, {a.trials} trials): {out['engine_robot_steps_per_s']:,.0f} robot-steps/s, "
          f"{out['engine_missions_per_s']:,.0f} missions/s")
    print(f"ceiling (limit_kernel.py):                  {ceiling:,.0f} robot-steps/s")
    print(f"ratio engine / ceiling: {out['ratio']:.3f}")


if __name__ == "__main__":
    main()
