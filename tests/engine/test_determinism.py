"""Same inputs and seed, same result: alone or in a batch, whatever the thread count."""

from __future__ import annotations

import numba
import numpy as np

from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.pack import pack
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite


def test_a_mission_is_the_same_alone_and_inside_a_larger_batch():
    suite = load_suite("smoke").scenarios
    w = np.stack([load_weights("intuitive"), load_weights("paper-ga")])
    big = evaluate(list(suite) + [load_named_scenario("cart")], w, trials=3, seed=11)
    for wi in range(2):
        for t in range(3):
            for si, s in enumerate(suite):
                alone = run_mission(s, w[wi], seed=11, trial=t)
                assert alone.score == big.scores[wi, t, si] and alone.steps == big.steps[wi, t, si]
    small = evaluate([suite[2]], w[1], trials=3, seed=11)
    assert np.array_equal(small.scores[0, :, 0], big.scores[1, :, 2])


def test_one_and_two_threads_give_identical_results():
    p = pack(list(load_suite("paper50").scenarios))
    w = load_weights("intuitive")
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = evaluate(p, w, trials=2, seed=5)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = evaluate(p, w, trials=2, seed=5)
    finally:
        numba.set_num_threads(before)
    assert np.array_equal(one.scores, two.scores) and np.array_equal(one.counters, two.counters)


def test_seed_and_trial_change_the_mission_and_repeat_exactly():
    s = load_named_scenario("cart")
    w = load_weights("intuitive")
    a = run_mission(s, w, seed=1, trace=True)
    b = run_mission(s, w, seed=1, trace=True)
    assert a.to_dict() == b.to_dict()
    assert np.array_equal(a.trace.robots, b.trace.robots) and np.array_equal(a.trace.events, b.trace.events)
    others = {run_mission(s, w, seed=sd).steps for sd in range(2, 8)}
    assert len(others) > 1
    # tracing changes nothing in the result
    assert run_mission(s, w, seed=1).to_dict() == a.to_dict()


def test_chunked_evaluation_equals_one_call():
    p = pack(list(load_suite("smoke").scenarios))
    w = load_weights("paper-ga")
    seen = []
    a = evaluate(p, w, trials=5, seed=2, chunk=3, progress=lambda d, n: seen.append((d, n)))
    b = evaluate(p, w, trials=5, seed=2)
    assert np.array_equal(a.scores, b.scores)
    assert seen[-1] == (20, 20) and len(seen) == 7
