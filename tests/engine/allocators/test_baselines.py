"""What every baseline policy (the auction and the oracle, MODEL.md 15) does alike: a lone light part
delivered, two robots gathered for a heavy one, the same mission alone, in a batch, on any thread
count and stepped."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.phases.common import MSG_BYTES, MSG_DELIVERED
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data, events, heavy_scenario

INTUITIVE = load_weights("intuitive")


BASELINES = ("auction", "oracle")


@pytest.mark.parametrize("knowledge", ["team", "own"])
@pytest.mark.parametrize("alloc", BASELINES)
def test_each_baseline_delivers_a_lone_light_part(alloc, knowledge):
    d = base_data()
    d["communication"]["knowledge"] = knowledge
    res = run_mission(scenario_from_data(d, "lone"), INTUITIVE, allocator=alloc, trace=True)
    assert res.completed and res.allocator == alloc
    # nobody hears anything; with own knowledge the lone robot's only broadcast is its delivery's
    # announcement, and the oracle (which knows everything) sends nothing at all
    announced = 1 if knowledge == "own" and alloc != "oracle" else 0
    assert res.counters["messages_sent"] == 0 and res.counters["deliveries_announced"] == announced
    assert res.counters["bytes_sent"] == announced * MSG_BYTES[MSG_DELIVERED]
    assert all(res.counters[k] == 0 for k in ("calls", "bids", "claims", "awards", "map_updates"))


@pytest.mark.parametrize("alloc", BASELINES)
def test_each_baseline_gathers_two_robots_for_a_heavy_part(alloc):
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator=alloc, trace=True)
    assert res.completed
    tr = res.trace.robots
    both = np.where((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH))[0]
    assert both.size > 10, "both robots pushed the part together"
    assert events(res, K.EV_DELIVER)[0][4] == 6.0  # delivered with both capacities
    if alloc == "auction":
        assert res.counters["bids"] >= 1 and res.counters["awards"] >= 1
        assert res.state_steps["a"]["wait"] > 0  # the finder waited and auctioned
    else:
        assert res.counters["messages_sent"] == 0  # it knows: nothing is sent
        assert res.state_steps["b"]["help"] > 0  # 'b' never sensed it: the oracle sent it


@pytest.mark.parametrize("alloc", ("auction", "cbba", "oracle"))
def test_each_baseline_is_the_same_mission_alone_in_a_batch_and_on_any_thread_count(alloc):
    import numba

    from rescuebots.engine.check import evaluation_digest
    from rescuebots.scenarios.library import load_suite

    suite = load_suite("smoke")
    saved = numba.get_num_threads()
    try:
        digests = []
        for threads in (1, 2):
            numba.set_num_threads(threads)
            digests.append(evaluation_digest(evaluate(suite, INTUITIVE, trials=3, seed=5, allocator=alloc)))
    finally:
        numba.set_num_threads(saved)
    assert digests[0] == digests[1]
    ev = evaluate(suite, INTUITIVE, trials=3, seed=5, allocator=alloc)
    one = run_mission(suite.scenarios[2], INTUITIVE, seed=5, trial=1, allocator=alloc)
    assert one.score == ev.scores[0, 1, 2] and one.steps == ev.steps[0, 1, 2]
    assert one.counters["bytes_sent"] == ev.counters[0, 1, 2, K.COUNTER_NAMES.index("bytes_sent")]


@pytest.mark.parametrize("alloc", ("auction", "cbba", "oracle"))
def test_each_baseline_stepped_37_steps_at_a_time_is_the_mission_run_at_once(alloc):
    from rescuebots.engine.check import result_digest
    from rescuebots.engine.stepping import SteppedMission

    s = load_named_scenario("paper50-05")
    m = SteppedMission(s, INTUITIVE, seed=3, trace=True, allocator=alloc)
    while not m.done:
        m.step(37)
    assert result_digest(m.result()) == result_digest(run_mission(s, INTUITIVE, seed=3, trace=True, allocator=alloc))
