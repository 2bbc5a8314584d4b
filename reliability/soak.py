"""Soak: many missions in one process, resident memory sampled (hand-run; docs/reliability.md).

    python reliability/soak.py [--missions 200000]
"""

from __future__ import annotations

import argparse
import json
import resource
import time
from pathlib import Path

from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import pack
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite


def rss_kib() -> int:
    return int(Path("/proc/self/statm").read_text().split()[1]) * (resource.getpagesize() // 1024)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--missions", type=int, default=200_000)
    a = ap.parse_args()
    p = pack(list(load_suite("paper50").scenarios))
    w = load_weights("intuitive")
    evaluate_packed(p, w, trials=100, seed=0)  # warm-up: compile, first allocations
    base = rss_kib()
    t0 = time.perf_counter()
    done, k, peak = 0, 1, base
    samples = []
    while done < a.missions:
        evaluate_packed(p, w, trials=100, seed=k)
        done += 100 * len(p.names)
        k += 1
        peak = max(peak, rss_kib())
        samples.append(rss_kib())
    out = {"missions": done, "seconds": round(time.perf_counter() - t0, 1), "rss_after_warmup_kib": base,
           "rss_end_kib": samples[-1], "rss_peak_kib": peak, "growth": round(samples[-1] / base - 1, 4)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
