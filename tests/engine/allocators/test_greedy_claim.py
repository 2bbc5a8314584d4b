"""Greedy with a one-message claim (MODEL.md 15), each behaviour on a scenario built for it, and the
claim's rule checked on every claim of whole suites."""

from __future__ import annotations

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.phases.common import LEAVE_NOT_NEEDED
from rescuebots.model.io import scenario_from_data, to_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

INTUITIVE = load_weights("intuitive")


def test_a_lone_robot_claims_the_part_it_senses_and_delivers_it():
    s = scenario_from_data(base_data(), "lone")
    res = run_mission(s, INTUITIVE, allocator="greedy-claim", trace=True)
    greedy = run_mission(s, INTUITIVE, allocator="greedy", trace=True)
    assert res.completed and res.allocator == "greedy-claim"
    assert res.counters["claims"] == 1  # its one message (to nobody: messages_sent counts what others may hear)
    assert res.steps == greedy.steps  # nobody to coordinate with: greedy's mission
    assert [int(e[2]) for e in events(res, K.EV_CLAIM)] == [0]


def test_a_part_that_needs_two_is_claimed_by_nobody_and_gathers_them():
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator="greedy-claim", trace=True)
    assert res.completed
    assert res.counters["claims"] == 0 and res.counters["bids"] == 0 and res.counters["calls"] >= 1
    tr = res.trace.robots
    assert np.sum((tr[:, 0, 3] == K.PUSH) & (tr[:, 1, 3] == K.PUSH)) > 10  # both pushed it together
    assert events(res, K.EV_DELIVER)[0][4] == 6.0


def test_of_two_claims_in_one_step_the_lower_id_keeps_the_part():
    """'far' (robot 1) and 'near' (robot 2) answer the finder's call in the same step, each able to
    move the part alone, and both claim it; hearing the other's claim the next step, 'near' yields
    (the higher id) and 'far' delivers. Under greedy, with no claims, 'near' arrives first and delivers."""
    res = run_mission(incapable_finder(False), INTUITIVE, allocator="greedy-claim", trace=True)
    assert res.completed and res.counters["claims"] == 2
    went = {int(e[2]): int(e[0]) for e in events(res, K.EV_CLAIM)}
    assert set(went) == {1, 2} and went[1] == went[2]
    leaves = [e for e in events(res, K.EV_LEAVE) if int(e[2]) == 2]
    assert leaves and int(leaves[0][0]) == went[2] + 1 and int(leaves[0][4]) == LEAVE_NOT_NEEDED
    assert int(events(res, K.EV_DELIVER)[0][2]) == 1
    assert int(events(run_mission(incapable_finder(False), INTUITIVE, allocator="greedy", trace=True), K.EV_DELIVER)[0][2]) == 2


def test_claims_nobody_hears_change_nothing():
    """With every message lost the claims are sent and never heard: the robots move exactly as greedy's."""
    for name in ("paper50-03", "small-04"):
        d = to_data(load_named_scenario(name))
        d.setdefault("communication", {})["loss"] = 1.0
        s = scenario_from_data(d, name)
        a = run_mission(s, INTUITIVE, allocator="greedy-claim", trace=True, seed=3)
        b = run_mission(s, INTUITIVE, allocator="greedy", trace=True, seed=3)
        assert a.counters["claims"] > 0 and a.counters["messages_lost"] >= a.counters["messages_sent"]
        assert np.array_equal(a.trace.robots, b.trace.robots) and a.steps == b.steps


@pytest.mark.parametrize("suite", ["paper50", "small"])
def test_a_claimed_part_is_left_alone(suite):
    """On every claim of whole suites (no loss, global messaging, so every robot hears each claim the
    next step): no other robot goes for the part for ``recall_interval`` steps after hearing it, and
    the only other robot still on its way to it then is one that claimed it in the same step with a
    lower id. The claims are those the policy's rule sends (a robot going for a part it moves alone),
    and their count is the engine's."""
    names = K.STATE_NAMES
    approach, help_ = names.index("approach"), names.index("help")
    checked = 0
    for s0 in load_suite(suite).scenarios[:25]:
        d = to_data(s0)
        d.setdefault("communication", {})["loss"] = 0.0
        s = scenario_from_data(d, s0.name)
        res = run_mission(s, INTUITIVE, allocator="greedy-claim", trace=True, seed=1, trial=2)
        if res.counters["message_overflow"]:
            continue
        alone = np.array([[p.capability in r.capabilities and r.capacity >= p.weight for p in s.parts] for r in s.robots])
        capable = np.array([[p.capability in r.capabilities for p in s.parts] for r in s.robots])
        # a robot going for a part it can push: found by search (a found event, then a claim event if it
        # claims) or answering a call (a claim event, whether or not a claim is sent); once each
        went = sorted({(int(e[0]), int(e[2]), int(e[3])) for e in res.trace.events
                       if int(e[1]) in (K.EV_CLAIM, K.EV_FOUND) and e[2] >= 0 and e[3] >= 0 and capable[int(e[2]), int(e[3])]})
        claims = [(t, r, j) for t, r, j in went if alone[r, j]]
        assert len(claims) == res.counters["claims"], s.name
        rob = res.trace.robots
        recall = s.protocol.recall_interval
        for t, sender, j in claims:
            same = {r for tt, r, jj in claims if tt == t and jj == j}
            for tt, r, jj in went:
                if jj == j and r not in same and t < tt <= t + recall:
                    raise AssertionError(f"{s.name}: robot {r} went for part {j} at step {tt}, claimed by {sender} at {t}")
            if t + 1 < rob.shape[0]:
                on_way = {q for q in range(len(s.robots)) if q != sender and int(rob[t + 1, q, 4]) == j
                          and int(rob[t + 1, q, 3]) in (approach, help_)}
                assert all(q in same and q < sender for q in on_way), (s.name, t, sender, j, on_way)
            checked += 1
    assert checked > 20  # the rule had claims to bite on


def test_greedy_claim_robots_never_leave_a_task_and_call_no_aid():
    ev = evaluate(load_suite("paper50").scenarios[:10], INTUITIVE, trials=3, seed=4, allocator="greedy-claim")
    names = list(K.COUNTER_NAMES)
    c = ev.counters[0].sum(axis=(0, 1))
    for k in ("bids", "drops", "aid_calls", "awards", "conflicts_in_process", "conflicts_in_bound", "conflicts_aiding"):
        assert c[names.index(k)] == 0, k
    assert c[names.index("claims")] > 0
