"""Golden digests: every shipped mission's result and whole trace, frozen.

The model changes only on purpose. This test holds a SHA-256 (:func:`rescuebots.engine.check.result_digest`)
of the traced result of every shipped scenario of the model's suites (paper50, smoke, cart) under
the three named weight sets, conflicts on and off, two seeds; and of batch evaluations of each
shipped suite, the held-out test50 included (:func:`~rescuebots.engine.check.evaluation_digest`),
which go through the parallel batch call; and batches of paper50 and smoke under every other
allocation policy (greedy, auction, oracle, CBBA). The held-out suites and the small family are
frozen by their batches alone: their scenarios come from the same generator, so tracing them too
would double this test's time and freeze nothing the others do not.
A restructuring of the engine must keep every digest. A commit that means to change the model
renews them, with its reason, by

    python -m tests.engine.test_golden --renew "the reason"

and the reason and date are kept in ``golden.json`` beside this file.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
from pathlib import Path

from rescuebots.engine.api import ALLOCATORS, evaluate, run_mission
from rescuebots.engine.check import evaluation_digest, result_digest
from rescuebots.model.weights import NAMED, load_weights
from rescuebots.scenarios.library import HELD_OUT, load_suite, shipped_suites

GOLDEN = Path(__file__).with_name("golden.json")
SEEDS = (0, 2013)
WEIGHTS = tuple(NAMED)  # intuitive, paper-ga, paper-ga-nocr
BATCH_TRIALS = 3
#: Suites on which every allocation policy other than the immune protocol is frozen too (two trials, intuitive weights).
POLICY_SUITES = ("paper50", "smoke")
#: Suites frozen by their batches alone (no traced missions).
BATCH_ONLY = (*HELD_OUT, "small")


def compute() -> dict[str, dict[str, str]]:
    """Every digest, by a key naming the scenario (or suite), weights, switch and seed."""
    missions: dict[str, str] = {}
    batches: dict[str, str] = {}
    import numpy as np

    W = np.stack([load_weights(w) for w in WEIGHTS])
    for suite_name in shipped_suites():
        suite = load_suite(suite_name)
        for seed in SEEDS:
            for conflicts in (True, False):
                sw = "cr" if conflicts else "nocr"
                for s in () if suite_name in BATCH_ONLY else suite.scenarios:
                    for wname, w in zip(WEIGHTS, W):
                        r = run_mission(s, w, conflicts=conflicts, seed=seed, trial=seed % 7, trace=True)
                        missions[f"{s.name}|{wname}|{sw}|{seed}"] = result_digest(r)
                ev = evaluate(suite, W, conflicts=conflicts, trials=BATCH_TRIALS, seed=seed)
                batches[f"{suite_name}|{'+'.join(WEIGHTS)}|{sw}|{seed}"] = evaluation_digest(ev)
    for suite_name in POLICY_SUITES:  # every other allocation policy, by its batches
        suite = load_suite(suite_name)
        for policy in ALLOCATORS:
            if policy != "immune":
                ev = evaluate(suite, W[:1], conflicts=True, trials=2, seed=0, allocator=policy)
                batches[f"{suite_name}|{WEIGHTS[0]}|{policy}|0"] = evaluation_digest(ev)
    return {"missions": missions, "batches": batches}


def test_every_shipped_mission_is_bit_identical_to_its_golden_digest():
    golden = json.loads(GOLDEN.read_text())
    got = compute()
    for kind in ("missions", "batches"):
        assert set(got[kind]) == set(golden[kind]), f"the {kind} covered changed: renew the digests on purpose"
        wrong = sorted(k for k in golden[kind] if got[kind][k] != golden[kind][k])
        assert not wrong, (f"{len(wrong)} of {len(golden[kind])} {kind} differ from the golden digests (first: {wrong[:5]}); "
                           "if the model changed on purpose, renew them with a reason (see this module's docstring)")
    assert len(golden["missions"]) == 55 * len(WEIGHTS) * 2 * len(SEEDS)


def main() -> None:
    ap = argparse.ArgumentParser(description="Renew the golden digests (only when the model changes on purpose).")
    ap.add_argument("--renew", metavar="REASON", required=True, help="Why the model's results change.")
    a = ap.parse_args()
    history = json.loads(GOLDEN.read_text()).get("history", []) if GOLDEN.exists() else []
    history.append({"date": datetime.date.today().isoformat(), "reason": a.renew})
    data = compute() | {"history": history}
    if GOLDEN.exists():  # say what the renewal changes
        old = json.loads(GOLDEN.read_text())
        for kind in ("missions", "batches"):
            changed = sum(old[kind].get(k) != v for k, v in data[kind].items() if k in old[kind])
            added = len(set(data[kind]) - set(old[kind]))
            print(f"{kind}: {changed} changed, {added} added, {len(set(old[kind]) - set(data[kind]))} gone", file=sys.stderr)
    GOLDEN.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    print(f"wrote {len(data['missions'])} mission and {len(data['batches'])} batch digests to {GOLDEN}", file=sys.stderr)


if __name__ == "__main__":
    main()
