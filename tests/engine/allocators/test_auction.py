"""The auction (MODEL.md 15), each behaviour on a scenario built for it."""

from __future__ import annotations

import math

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import base_data, events, heavy_scenario, incapable_finder

INTUITIVE = load_weights("intuitive")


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
    # 'b' sets off after the lost award and joins: by a new award (the waiting auctioneer announces
    # again once 'b' is overdue), or by finding the part where the announcement said it lies (it keeps
    # announced parts in mind), whichever comes first
    recovered = 0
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
    assert recovered >= 3, recovered


def test_an_overdue_winner_makes_the_auctioneer_announce_again_within_its_timeout():
    """The waiting auctioneer 'a' holds a contract with the winner it awarded, 'b': when 'b' stops
    on its way (a fault), 'a' announces the part again once 'b' is overdue (TIMEOUT_FACTOR times its
    bid's travel time plus TIMEOUT_SLACK after the award), well before its next regular call
    ``recall_interval`` steps later."""
    from rescuebots.engine.allocators.auction import TIMEOUT_FACTOR, TIMEOUT_SLACK

    d = base_data()
    d["parts"][0]["weight"] = 5.0
    d["robots"][0]["capacity"] = 3.0
    d["robots"].append({"id": "b", "position": [30.0, 72.0], "capabilities": ["push"], "capacity": 3.0, "detection_range": 0.0})
    d["limits"] = {"step_limit": 600}
    d["faults"] = {"count": 1, "kind": "stop", "window": [15, 25]}  # after the award, before b arrives
    s = scenario_from_data(d, "overdue")
    checked = 0
    for seed in range(30):
        res = run_mission(s, INTUITIVE, allocator="auction", seed=seed, trace=True)
        failed = [e[0] for e in events(res, K.EV_FAIL) if int(e[2]) == 1]
        awards = [e[0] for e in events(res, K.EV_CLAIM) if int(e[2]) == 1]  # 'b' sets off on its award
        joined = [e[0] for e in events(res, K.EV_JOIN) if int(e[2]) == 1]
        if not failed or not awards or awards[0] > failed[0] or (joined and joined[0] <= failed[0]):
            continue  # 'a' failed, or 'b' before it was awarded, or after it arrived (the contract was met)
        bid = [e for e in events(res, K.EV_BID) if int(e[2]) == 1 and e[0] < awards[0]][-1]
        due = (awards[0] - 1) + math.ceil(TIMEOUT_FACTOR * bid[4]) + TIMEOUT_SLACK
        calls = [e[0] for e in events(res, K.EV_CALL) if int(e[2]) == 0 and e[0] > awards[0]]
        assert calls and calls[0] == due, (seed, calls[:1], due)
        assert due < awards[0] + s.protocol.recall_interval - 20  # well before the regular call
        checked += 1
    assert checked >= 3, checked


def test_a_robot_that_hears_an_announcement_keeps_the_part_in_mind():
    """As under every other policy: a capable robot that hears a call remembers the part as free
    (here 'b', who cannot sense it, searches where the call said it lies)."""
    res = run_mission(heavy_scenario(0.0), INTUITIVE, allocator="auction", trace=True)
    kinds = {int(b[3]) for b in res.trace.beliefs if int(b[1]) == 1 and int(b[2]) == 0}
    assert K.KNOW_NAMES.index("in mind") in kinds, [K.KNOW_NAMES[k] for k in kinds]
