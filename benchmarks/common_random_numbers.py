"""The variance that common random numbers save (MODEL.md 16), measured on a suite.

    python benchmarks/common_random_numbers.py [--suite paper50] [--trials 200] [--low 0.01] [--high 0.10]

Scores every scenario of the suite at two message-loss rates over the same trials, and prints the
standard deviation across trials of the difference in the suite score S between the two rates:

* with common streams (the same seed at both rates: the same search, faults and moving obstacles,
  and nested message losses);
* with independent streams (another seed at the higher rate), as an experiment without common
  random numbers would have.

The ratio of the two variances is how many more trials the independent design needs for the same
precision of the difference. Run by hand; the figures go in docs/guide/getting-started.md.
"""

from __future__ import annotations

import argparse
import json

import numpy as np


def with_loss(scenarios, loss: float):
    """The scenarios with another message-loss rate (nothing else changes)."""
    return [s.model_copy(update={"communication": s.communication.model_copy(update={"loss": loss})}) for s in scenarios]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="paper50")
    ap.add_argument("--trials", type=int, default=200)
    ap.add_argument("--low", type=float, default=0.01)
    ap.add_argument("--high", type=float, default=0.10)
    ap.add_argument("--weights", default="intuitive")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    from rescuebots.engine.api import evaluate
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_suite

    suite = list(load_suite(a.suite).scenarios)
    w = load_weights(a.weights)
    low = evaluate(with_loss(suite, a.low), w, trials=a.trials, seed=a.seed).suite_scores[0]
    high = evaluate(with_loss(suite, a.high), w, trials=a.trials, seed=a.seed).suite_scores[0]
    high_other = evaluate(with_loss(suite, a.high), w, trials=a.trials, seed=a.seed + 1).suite_scores[0]
    common = float(np.std(high - low, ddof=1))
    independent = float(np.std(high_other - low, ddof=1))
    out = {"suite": a.suite, "trials": a.trials, "low": a.low, "high": a.high, "weights": a.weights,
           "mean_difference": float(np.mean(high - low)), "sd_difference_common": common,
           "sd_difference_independent": independent, "variance_ratio": (independent / common) ** 2 if common > 0 else float("inf")}
    if a.json:
        print(json.dumps(out, indent=2))
        return
    print(f"{a.suite}, {a.weights} weights, {a.trials} trials, loss {a.low:g} vs {a.high:g}: mean difference in S {out['mean_difference']:,.0f}")
    print(f"  SD of the difference, common streams:      {common:,.0f}")
    print(f"  SD of the difference, independent streams: {independent:,.0f}")
    print(f"  variance ratio (trials saved):             {out['variance_ratio']:.1f}x")


if __name__ == "__main__":
    main()
