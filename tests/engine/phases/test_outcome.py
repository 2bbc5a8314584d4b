"""How a mission ends (MODEL.md 8.4): the step limit and its penalty, the paper's protocol
deadlocking, patience, and the cause of each failure."""

from __future__ import annotations

from rescuebots.engine import kernel as K
from rescuebots.engine.api import evaluate, failure_codes, run_mission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import (
    base_data,
    events,
    two_heavy_parts,
)

INTUITIVE = load_weights("intuitive")


def test_step_limit_and_penalty():
    d = base_data(limits={"step_limit": 20, "penalty": 777})
    res = run_mission(scenario_from_data(d, "short"), INTUITIVE)
    assert res.steps == 20 and res.score == 777 and not res.completed


def test_the_papers_protocol_deadlocks_and_says_so():
    res = run_mission(two_heavy_parts(None, step_limit=3000), INTUITIVE, conflicts=False, trace=True)
    assert not res.completed
    assert res.failure == "deadlock"
    assert res.counters["ended_deadlocked"] == 1 and res.counters["waits_abandoned"] == 0
    assert (res.trace.robots[-1, :, 3] == K.WAIT).all()  # both still waiting at the end


def test_with_patience_the_same_mission_ends_though_the_robots_are_mirrored():
    for seed in range(4):
        res = run_mission(two_heavy_parts(100), INTUITIVE, conflicts=False, seed=seed, trace=True)
        assert res.completed, (seed, res.failure)
        assert res.counters["waits_abandoned"] >= 1
        leaves = [e for e in events(res, K.EV_LEAVE) if e[4] == 2.0]  # out of patience
        assert leaves and leaves[0][0] >= 100  # not before its patience ran out
        assert len({int(e[0]) for e in leaves}) == len(leaves)  # never two leaving in the same step


def test_a_part_nobody_sensed_is_lost_in_the_search():
    d = base_data()
    d["parts"][0]["position"] = [30.0, 90.0]
    d["robots"][0]["detection_range"] = 2.0
    d["limits"] = {"step_limit": 5}
    res = run_mission(scenario_from_data(d, "hidden"), INTUITIVE)
    assert res.failure == "lost in the search" and res.counters["parts_never_found"] == 1
    ok = run_mission(scenario_from_data(base_data(), "found"), INTUITIVE)
    assert ok.completed and ok.failure is None and ok.counters["parts_never_found"] == 0


def test_failure_codes_of_a_batch_match_each_missions_cause():
    sc = [two_heavy_parts(None, step_limit=800), two_heavy_parts(200, step_limit=3000)]
    ev = evaluate(sc, INTUITIVE, trials=3, seed=5, conflicts=False)
    codes = failure_codes(ev.completed, ev.counters)[0]
    assert (codes[:, 0] == 0).all()  # deadlock every trial
    assert (codes[:, 1] == -1).all()  # completed every trial
    for t in range(3):
        one = run_mission(sc[0], INTUITIVE, conflicts=False, seed=5, trial=t)
        assert one.failure == "deadlock"
