"""NSGA-II's quality on ZDT1, the reason pymoo's replaced an in-house one (run by hand; figures in
docs/guide/optimise.md).

    python benchmarks/bench_nsga2_zdt1.py [--seeds 10] [--generations 60] [--population 40] [--against OLD.py]

Runs :class:`rescuebots.optim.nsga2.NSGA2` (pymoo's, behind our ask/tell) on ZDT1 over the
weights' box, plain and with parents scored again (``reevaluate``; ZDT1 is noiseless, so this only
changes the scheme), and prints the mean and standard deviation over seeds of the last front's
hypervolume (pymoo's indicator, reference point (1.1, 1.1); the true front's is about 0.87) and
the wall time. ``--against`` also runs another implementation with the same constructor, e.g.
the earlier in-house one: ``git show bbd97aa:src/rescuebots/optim/nsga2.py > /tmp/old_nsga2.py``.
"""

from __future__ import annotations

import argparse
import importlib.util
import time

import numpy as np


def zdt1(W: np.ndarray) -> np.ndarray:
    """ZDT1's two objectives of weight sets in [-1, 1]^7 (mapped to [0, 1]^7), shape (n, 2)."""
    x = (W + 1) / 2
    g = 1 + 9 * x[:, 1:].mean(axis=1)
    return np.stack([x[:, 0], g * (1 - np.sqrt(x[:, 0] / g))], axis=1)


def measure(cls: type, seeds: int, generations: int, population: int, reevaluate: bool) -> tuple[float, float, float]:
    """Mean and standard deviation of the hypervolume over seeds, and the seconds it all took."""
    from pymoo.indicators.hv import HV

    hv = HV(ref_point=np.array([1.1, 1.1]))
    vals = []
    t = time.perf_counter()
    for seed in range(seeds):
        opt = cls(seed=seed, population=population, reevaluate=reevaluate)
        for _ in range(generations):
            opt.tell(zdt1(opt.ask()))
        vals.append(hv(opt.front()[1]))
    return float(np.mean(vals)), float(np.std(vals, ddof=1)), time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--generations", type=int, default=60)
    ap.add_argument("--population", type=int, default=40)
    ap.add_argument("--against", help="a Python file defining another NSGA2 with the same constructor")
    a = ap.parse_args()
    from rescuebots.optim.nsga2 import NSGA2

    impls = {"pymoo (rescuebots)": NSGA2}
    if a.against:
        spec = importlib.util.spec_from_file_location("other_nsga2", a.against)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)  # type: ignore[union-attr]
        impls[a.against] = mod.NSGA2
    for name, cls in impls.items():
        for reevaluate in (False, True):
            m, sd, wall = measure(cls, a.seeds, a.generations, a.population, reevaluate)
            print(f"{name:<28} {'reevaluate' if reevaluate else 'plain':<10} hypervolume {m:.4f} (sd {sd:.4f}) in {wall:.2f} s")


if __name__ == "__main__":
    main()
