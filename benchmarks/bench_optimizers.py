"""What the optimisers cost beside the missions they score (run by hand; figures in docs/guide/reproduce.md).

    python benchmarks/bench_optimizers.py [--generations 50] [--population 20] [--trials 8] [--json]

For each optimiser (the paper's GA, the robust GA, CMA-ES, random search, NSGA-II), times its own
``ask()`` and ``tell()`` over ``--generations`` generations on synthetic scores, then one
generation of the robust preset's real work on ``paper50`` (population x trials suite evaluations
and one validation of 20 trials) on all cores. The optimisers' share of a generation is the
first figure over the second.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np


def optimiser_ms(kind: str, generations: int, population: int) -> float:
    """Milliseconds of ask() + tell() per generation for one optimiser, on synthetic scores."""
    from rescuebots.optim.cmaes import CMAES
    from rescuebots.optim.ga import PaperGA
    from rescuebots.optim.nsga2 import NSGA2
    from rescuebots.optim.random_search import RandomSearch

    make = {"ga": lambda: PaperGA(seed=1, population=population), "ga-robust": lambda: PaperGA(seed=1, population=population, reevaluate=True),
            "cma": lambda: CMAES(seed=1, population=population), "random": lambda: RandomSearch(seed=1, population=population),
            "nsga2": lambda: NSGA2(seed=1, population=population, reevaluate=True)}[kind]
    opt = make()
    rng = np.random.default_rng(0)
    t = time.perf_counter()
    for _ in range(generations):
        W = opt.ask()
        s = (W ** 2).sum(axis=1) + rng.normal(0, 0.1, W.shape[0])
        opt.tell(np.stack([s, np.abs(W[:, 0])], axis=1) if kind == "nsga2" else s)
    return 1000 * (time.perf_counter() - t) / generations


def generation_s(population: int, trials: int, validation: int) -> float:
    """Seconds of one robust generation's missions on paper50 (all cores), after a warm-up."""
    from rescuebots.engine.pack import pack
    from rescuebots.runs.runners import LocalRunner
    from rescuebots.scenarios.library import load_suite

    runner = LocalRunner(pack(list(load_suite("paper50").scenarios)), True)
    W = np.random.default_rng(0).uniform(-1, 1, (population, 7))
    runner(W[:1], trials=1, seed=0, trial_offset=0)
    t = time.perf_counter()
    runner(W, trials=trials, seed=1, trial_offset=0)
    runner(W[:1], trials=validation, seed=2, trial_offset=0)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generations", type=int, default=50)
    ap.add_argument("--population", type=int, default=20)
    ap.add_argument("--trials", type=int, default=8)
    ap.add_argument("--validation", type=int, default=20)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    out = {k: optimiser_ms(k, a.generations, a.population) for k in ("ga", "ga-robust", "cma", "random", "nsga2")}
    gen = generation_s(a.population, a.trials, a.validation)
    if a.json:
        print(json.dumps({"optimiser_ms_per_generation": out, "generation_s": gen}))
        return
    print(f"one robust generation on paper50 ({a.population} x {a.trials} trials + {a.validation} validation): {gen:.2f} s")
    for k, ms in out.items():
        print(f"  {k:<10} ask + tell {ms:7.3f} ms per generation ({100 * ms / 1000 / gen:.3f}% of it)")


if __name__ == "__main__":
    main()
