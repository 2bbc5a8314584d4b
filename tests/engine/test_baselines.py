"""The baseline policies (MODEL.md 15): the auction and the oracle, each behaviour on a scenario
built for it, and the oracle's matching against scipy's."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.phases.common import MSG_BYTES, MSG_DELIVERED
from rescuebots.engine.allocators.oracle import linear_sum_assignment
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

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


def test_the_auction_awards_a_single_robot_part_to_one_robot_the_one_that_reaches_it_soonest():
    res = run_mission(incapable_finder(False), INTUITIVE, allocator="auction", trace=True)
    assert res.completed
    assert res.counters["messages_lost"] == 0
    assert res.counters["bids"] == 2 and res.counters["awards"] == 1  # both bid; one award
    went = {int(e[2]) for e in events(res, K.EV_CLAIM)}
    assert went == {2}  # 'near'
    tr = res.trace.robots
    assert not np.any(tr[:, 1, 3] == K.HELP)  # 'far' never set off
    assert int(events(res, K.EV_DELIVER)[0][2]) == 2


def test_the_auction_gives_one_winner_per_part_when_several_are_auctioned_at_once():
    # two finders that cannot move what they find, each at its own part, call at the same step;
    # four capable robots hear both and bid on the one each reaches soonest
    d = base_data()
    d["robots"] = [{"id": f"f{k}", "position": [30.0, 28.0 + 44.0 * k], "heading": 0.0, "capabilities": ["push"],
                    "capacity": 2.0, "detection_range": 5.0} for k in range(2)]
    d["robots"] += [{"id": f"h{k}", "position": [10.0, 20.0 + 20.0 * k], "capabilities": ["grip"], "capacity": 2.0,
                     "detection_range": 0.0} for k in range(4)]
    d["parts"] = [{"id": f"g{k}", "position": [30.0, 30.0 + 40.0 * k], "radius": 1.0, "weight": 1.0, "effort": 1.0,
                   "capability": "grip"} for k in range(2)]
    d["limits"] = {"step_limit": 3000}
    res = run_mission(scenario_from_data(d, "two-auctions"), INTUITIVE, allocator="auction", trace=True)
    assert res.completed and res.counters["messages_lost"] == 0
    first_calls = {int(e[3]): e[0] for e in events(res, K.EV_CALL)}
    assert set(first_calls) == {0, 1} and len(set(first_calls.values())) == 1  # both at once
    assert res.counters["bids"] == 4  # every helper bid once
    claims = [(int(e[2]), int(e[3])) for e in events(res, K.EV_CLAIM)]
    assert sorted(j for _, j in claims) == [0, 1]  # one winner per part
    assert dict(claims) == {2: 0, 5: 1} or dict((j, r) for r, j in claims) == {0: 2, 1: 5}  # the nearest of each
    assert res.counters["awards"] == 2


def test_the_auction_recovers_when_an_award_is_lost():
    # the waiting finder calls again every recall interval: a new auction, and a new award (or
    # 'b' finds the part by its own search first)
    recovered = reawarded = 0
    for seed in range(40):
        res = run_mission(heavy_scenario(0.3, step_limit=4000), INTUITIVE, allocator="auction", seed=seed, trace=True)
        lost_awards = [e for e in events(res, K.EV_LOST) if int(e[5]) == K.MSG_AWARD and int(e[2]) == 1]
        if not lost_awards:
            continue
        assert res.completed, seed
        first_lost = lost_awards[0][0]
        joined = [e for e in events(res, K.EV_JOIN) if int(e[2]) == 1 and e[0] > first_lost]
        assert joined, f"seed {seed}: 'b' joined after the lost award"
        went = [e[0] for e in events(res, K.EV_CLAIM) + events(res, K.EV_FOUND) if int(e[2]) == 1]
        assert went and min(went) > first_lost and joined[0][0] >= min(went), f"seed {seed}: 'b' set off later"
        recovered += 1
        reawarded += any(int(e[2]) == 1 for e in events(res, K.EV_CLAIM))
    assert recovered >= 3 and reawarded >= 2, (recovered, reawarded)


def test_the_oracle_goes_for_parts_no_robot_has_sensed():
    d = base_data()
    d["robots"][0].update(position=[10.0, 10.0], detection_range=0.0)
    d["parts"][0]["position"] = [60.0, 80.0]
    d["limits"] = {"step_limit": 400}
    s = scenario_from_data(d, "blind")
    assert run_mission(s, INTUITIVE, allocator="oracle").completed
    assert not run_mission(s, INTUITIVE, allocator="greedy").completed  # a sensing policy must find it first


def test_the_oracle_sends_no_message_and_solves_only_when_the_situation_changes():
    ev = evaluate([load_named_scenario("paper50-05")], INTUITIVE, trials=3, seed=4, allocator="oracle")
    names = list(K.COUNTER_NAMES)
    c = ev.counters[0].sum(axis=(0, 1))
    for k in ("messages_sent", "calls", "bids", "claims", "awards", "bytes_sent"):
        assert c[names.index(k)] == 0, k
    solves = c[names.index("matchings_solved")]
    assert 0 < solves < ev.steps.sum() / 4


@pytest.mark.parametrize("shape", [(1, 1), (3, 3), (4, 7), (10, 10), (6, 30), (25, 40)])
def test_the_oracles_matching_equals_scipys_on_random_cost_matrices(shape):
    from scipy.optimize import linear_sum_assignment as scipy_lsap

    rng = np.random.default_rng(sum(shape))
    for _ in range(20):
        for cost in (rng.random(shape) * 100.0, rng.integers(0, 5, shape).astype(float)):  # ties, too
            col = linear_sum_assignment(cost)
            rows, cols = scipy_lsap(cost)
            assert len(set(col.tolist())) == shape[0]  # each row its own column
            assert np.isclose(cost[np.arange(shape[0]), col].sum(), cost[rows, cols].sum())
            if cost.dtype == float and len(np.unique(cost)) == cost.size:
                assert np.array_equal(col, cols)  # a unique optimum: the same assignment


# ---- CBBA ---------------------------------------------------------------------------------------


def test_cbba_delivers_a_lone_light_part_and_gathers_two_robots_for_a_heavy_one():
    lone = run_mission(scenario_from_data(base_data(), "lone"), INTUITIVE, allocator="cbba", trace=True)
    assert lone.completed
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator="cbba", trace=True)
    assert res.completed
    tr = res.trace.robots
    assert np.where((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH))[0].size > 10
    assert events(res, K.EV_DELIVER)[0][4] == 6.0
    slots = {int(e[2]): int(e[5]) for e in events(res, K.EV_BID)}
    assert slots == {0: 0, 1: 1}  # the finder took slot 0, the helper slot 1


def test_cbba_settles_on_one_winner_per_single_robot_part_when_no_message_is_lost():
    res = run_mission(incapable_finder(False), INTUITIVE, allocator="cbba", trace=True)
    assert res.completed and res.counters["messages_lost"] == 0
    call = events(res, K.EV_CALL)[0][0]
    tr = res.trace.robots
    # both may set off on their own first bid; two steps later (an exchange of entries) one remains
    heading = [(tr[t, 1:, 3] == K.HELP) & (tr[t, 1:, 4] == 0) for t in range(int(call) + 4, res.steps)]
    assert all(h.sum() <= 1 for h in heading)
    assert int(events(res, K.EV_DELIVER)[0][2]) == 2  # 'near'


def test_cbba_recovers_from_lost_entries():
    # a lost entry leaves two robots each believing it won, or a task nobody knows is won: the next
    # exchange (a changed entry, or a winner's repeat) settles it, and the part is delivered once
    hit = 0
    for seed in range(30):
        res = run_mission(incapable_finder(False, loss=0.3), INTUITIVE, allocator="cbba", seed=seed, trace=True)
        if not any(int(e[5]) == K.MSG_ENTRY for e in events(res, K.EV_LOST)):
            continue
        hit += 1
        assert res.completed, seed
        assert len(events(res, K.EV_DELIVER)) == 1
    assert hit >= 3, hit


def _two_parts(b_y: float):
    """A finder that cannot grip sees two grip parts and calls both; 'A' is near both, 'B' at height ``b_y``."""
    d = base_data()
    d["goal"] = {"position": [50.0, 76.0], "radius": 3.0}
    d["robots"] = [{"id": "f", "position": [50.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0,
                    "detection_range": 30.0, "speed": 0.01},
                   {"id": "A", "position": [40.0, 60.0], "heading": 0.0, "capabilities": ["grip"], "capacity": 2.0,
                    "detection_range": 0.0, "speed": 1.0},
                   {"id": "B", "position": [90.0, b_y], "heading": 0.0, "capabilities": ["grip"], "capacity": 2.0,
                    "detection_range": 0.0, "speed": 1.0}]
    d["parts"] = [{"id": "p0", "position": [40.0, 70.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "grip"},
                  {"id": "p1", "position": [60.0, 70.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "grip"}]
    d["limits"] = {"step_limit": 3000}
    return scenario_from_data(d, "two-parts")


@pytest.mark.parametrize("b_y", [70.0, 10.0])
def test_cbbas_bundles_converge_to_the_assignment_computed_by_hand(b_y):
    from rescuebots.engine.allocators.cbba import DISCOUNT

    s = _two_parts(b_y)
    A, B, p0, p1, goal = (40.0, 60.0), (90.0, b_y), (40.0, 70.0), (60.0, 70.0), (50.0, 76.0)
    dist = lambda a, b: float(np.hypot(a[0] - b[0], a[1] - b[1]))  # noqa: E731
    # by hand: A takes p0 first (its best single task); p1 goes to whoever bids more for it:
    # A's marginal gain of p1 after p0 (reach p0, push it home, then go to p1), or B's for p1 alone
    a_p1 = max(DISCOUNT ** (dist(A, p0) + dist(p0, goal) + dist(goal, p1)),  # after p0
               DISCOUNT ** dist(A, p1) + DISCOUNT ** (dist(A, p1) + dist(p1, goal) + dist(goal, p0))
               - DISCOUNT ** dist(A, p0))  # before p0
    b_p1 = DISCOUNT ** dist(B, p1)
    expected = "A" if a_p1 > b_p1 else "B"
    assert expected == ("B" if b_y == 70.0 else "A")  # the two cases differ
    res = run_mission(s, INTUITIVE, allocator="cbba", trace=True)
    assert res.completed and res.counters["messages_lost"] == 0
    # the calls are heard at step 2, the bundles built, the entries exchanged at step 3: from step 4
    # (and until A, done with p0, may bid anew) the assignment is the one by hand
    tr = res.trace.robots
    want = {1: 0} | ({2: 1} if expected == "B" else {})
    for t in range(4, 10):
        heading = {r: int(tr[t, r, 4]) for r in (1, 2) if tr[t, r, 3] == K.HELP}
        assert heading == want, (t, heading)
    assert int(events(res, K.EV_DELIVER)[0][2]) == 1 and int(events(res, K.EV_DELIVER)[0][3]) == 0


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
