"""The immune protocol (MODEL.md 8 and 9): who answers a call, the in-bound decision, and the three
conflict decisions, each switchable on its own.

The run's switch ``conflicts`` is True (all three), False (none) or a list of the names of
:data:`~rescuebots.engine.api.CONFLICT_DECISIONS`; a scenario's ``protocol.conflicts`` lists the
decisions it allows; a mission makes those both name. The engine counts each decision a robot
carries out (``conflicts_in_process``, ``conflicts_in_bound``, ``conflicts_aiding``).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import (
    CONFLICT_DECISIONS,
    conflict_label,
    conflict_mask,
    evaluate,
    evaluate_packed,
    run_mission,
)
from rescuebots.engine.check import evaluation_digest, result_digest
from rescuebots.engine.pack import I_NP, I_NR, pack
from rescuebots.engine.stepping import SteppedMission
from rescuebots.engine.tracefile import write_trace
from rescuebots.errors import RescueError
from rescuebots.model.cost import eq3, normalisation
from rescuebots.model.io import (
    dump_scenario,
    load_scenario,
    scenario_from_data,
    to_data,
)
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite
from tests.helpers import base_data, events, incapable_finder


def inbound_scenario():
    d = base_data()
    d["robots"][0]["detection_range"] = 10.0
    d["parts"].append({"id": "q", "position": [55.0, 57.0], "radius": 1.0, "weight": 1.0, "capability": "push"})
    return scenario_from_data(d, "inbound")


INTUITIVE = load_weights("intuitive")


#: Each decision's counter.
COUNTER = {"in-process": "conflicts_in_process", "in-bound": "conflicts_in_bound", "aiding": "conflicts_aiding"}


#: A paper50 mission in which, with intuitive weights and seed 0, all three decisions are made.
ALL_FIRE = "paper50-10"


def _names(mask: int) -> list[str]:
    return [n for k, n in enumerate(CONFLICT_DECISIONS) if (mask >> k) & 1]


def _counts(ev, decision: str) -> np.ndarray:
    return ev.counters[..., K.COUNTER_NAMES.index(COUNTER[decision])]


@pytest.fixture(scope="module")
def paper50():
    return pack(list(load_suite("paper50").scenarios))


def _with_protocol_conflicts(tmp_path, names, fname="s.yaml"):
    """The scenario ALL_FIRE written to a file with ``protocol.conflicts: names`` and read back."""
    d = to_data(load_named_scenario(ALL_FIRE)) | {"name": ALL_FIRE}
    d.setdefault("protocol", {})["conflicts"] = names
    f = tmp_path / fname
    f.write_text(dump_scenario(scenario_from_data(d, "built")))
    return f


@pytest.mark.parametrize("far_wins", [False, True])
def test_a_part_the_finder_cannot_move_goes_to_the_robot_the_cost_function_picks(far_wins):
    s = incapable_finder(far_wins)
    w = np.array([-1.0 if far_wins else 1.0, 0, 0, 0, 0, 0, 0])
    res = run_mission(s, w, trace=True)
    assert res.completed
    calls = events(res, K.EV_CALL)
    assert calls and int(calls[0][2]) == 0 and int(calls[0][4]) == K.CALL_FOUND  # the finder called
    bids = {int(e[2]): e[4] for e in events(res, K.EV_BID)}
    assert set(bids) == {1, 2}
    # the bids are equation 3 of each robot at the moment it heard the call
    step = int(events(res, K.EV_BID)[0][0])
    norm = normalisation(s)
    for r in (1, 2):
        x, y, h = res.trace.robots[step - 1, r, :3]
        px, py = s.parts[0].position
        theta = abs(math.remainder(math.atan2(py - y, px - x) - h, 2 * math.pi))
        assert bids[r] == pytest.approx(eq3(w, norm, math.hypot(px - x, py - y), 1.0, theta, 1.0, 1.0), abs=1e-9)
    winner = min(bids, key=lambda r: (bids[r], r))
    assert winner == (1 if far_wins else 2)
    claims = events(res, K.EV_CLAIM)
    assert [int(e[2]) for e in claims] == [winner]
    delivered_by = int(events(res, K.EV_DELIVER)[0][2])
    assert delivered_by == winner


def test_the_in_bound_decision_plays_out_differently_with_conflicts_on_and_off():
    s = inbound_scenario()
    w = np.array([-1.0, 0, 0, 0, 0, 0, 0])  # a farther part is cheaper: the robot prefers the one it sees
    on = run_mission(s, w, conflicts=True, trace=True)
    off = run_mission(s, w, conflicts=False, trace=True)
    assert on.completed and off.completed
    conf = events(on, K.EV_CONFLICT)
    assert conf and int(conf[0][4]) == K.CONF_INBOUND and int(conf[0][5]) == 0 and int(conf[0][3]) == 1
    assert not events(off, K.EV_CONFLICT)
    assert off.delivered["p"] < off.delivered["q"]  # without conflicts: the first part first
    assert on.delivered["q"] < on.delivered["p"]  # with: it dropped p for q
    assert on.counters["conflicts_in_bound"] == 1 and off.counters["drops"] == 0


def test_the_names_are_the_engines_and_the_mask_is_one_bit_each():
    assert CONFLICT_DECISIONS == K.CONFLICT_NAMES == ("in-process", "in-bound", "aiding")
    assert [conflict_mask([n]) for n in CONFLICT_DECISIONS] == [1 << K.CONF_INPROCESS, 1 << K.CONF_INBOUND, 1 << K.CONF_AID] == [1, 2, 4]
    assert conflict_mask(True) == conflict_mask(list(CONFLICT_DECISIONS)) == conflict_mask(np.bool_(True)) == 7
    assert conflict_mask(False) == conflict_mask([]) == conflict_mask(()) == 0
    assert conflict_mask(("aiding", "in-process", "aiding")) == 5
    assert conflict_label(7) is True and conflict_label(0) is False and conflict_label(5) == ["in-process", "aiding"]


def test_each_decision_off_makes_its_counter_zero_where_all_on_makes_it_nonzero(paper50):
    kw = {"trials": 2, "seed": 0}
    on = evaluate_packed(paper50, INTUITIVE, conflicts=True, **kw)
    for d in CONFLICT_DECISIONS:
        assert _counts(on, d).sum() > 0, f"{d} never fires on paper50: the test proves nothing"
    for d in CONFLICT_DECISIONS:
        rest = [n for n in CONFLICT_DECISIONS if n != d]
        ev = evaluate_packed(paper50, INTUITIVE, conflicts=rest, **kw)
        assert ev.conflicts == rest
        assert _counts(ev, d).sum() == 0, d
        assert sum(_counts(ev, n).sum() for n in rest) > 0, d  # the others still fire
        # and the decision alone fires (its counter nonzero), the others' stay zero
        alone = evaluate_packed(paper50, INTUITIVE, conflicts=[d], **kw)
        assert _counts(alone, d).sum() > 0 and all(_counts(alone, n).sum() == 0 for n in rest), d
    off = evaluate_packed(paper50, INTUITIVE, conflicts=False, **kw)
    assert all(_counts(off, d).sum() == 0 for d in CONFLICT_DECISIONS)
    assert off.counters[..., K.COUNTER_NAMES.index("aid_calls")].sum() == 0  # no aid called for without aiding
    no_aid = evaluate_packed(paper50, INTUITIVE, conflicts=["in-process", "in-bound"], **kw)
    assert no_aid.counters[..., K.COUNTER_NAMES.index("aid_calls")].sum() == 0


def test_all_names_is_byte_identical_to_true_and_none_to_false(paper50):
    s = load_named_scenario(ALL_FIRE)
    for names, switch in ((list(CONFLICT_DECISIONS), True), ([], False), (tuple(reversed(CONFLICT_DECISIONS)), True)):
        a = run_mission(s, INTUITIVE, conflicts=names, seed=0, trace=True)
        b = run_mission(s, INTUITIVE, conflicts=switch, seed=0, trace=True)
        assert a.conflicts is switch and a.to_dict() == b.to_dict()
        assert result_digest(a) == result_digest(b)
        ea = evaluate_packed(paper50, INTUITIVE, conflicts=names, trials=1, seed=3)
        eb = evaluate_packed(paper50, INTUITIVE, conflicts=switch, trials=1, seed=3)
        assert ea.conflicts is switch and evaluation_digest(ea) == evaluation_digest(eb)
        m = SteppedMission(s, INTUITIVE, conflicts=names, seed=0, trace=True)
        while not m.done:
            m.step(37)
        assert result_digest(m.result()) == result_digest(b)


def test_a_partial_switch_is_recorded_as_its_names_in_results_and_trace_headers(tmp_path):
    s = load_named_scenario(ALL_FIRE)
    r = run_mission(s, INTUITIVE, conflicts=("aiding", "in-bound"), seed=0, trace=True)
    assert r.conflicts == ["in-bound", "aiding"] and r.to_dict()["conflicts"] == ["in-bound", "aiding"]
    assert r.counters["conflicts_in_process"] == 0
    header = json.loads(write_trace(r, s, tmp_path / "t.jsonl").read_text().splitlines()[0])
    assert header["conflicts"] == ["in-bound", "aiding"]
    header = json.loads(write_trace(run_mission(s, INTUITIVE, seed=0, trace=True), s, tmp_path / "u.jsonl").read_text().splitlines()[0])
    assert header["conflicts"] is True


@pytest.mark.parametrize("bad", [["in-bound", "sideways"], "in-bound", 3, [None]])
def test_an_unknown_name_or_a_non_list_is_refused_with_one_line(bad):
    s = load_named_scenario("cart")
    for call in (lambda: run_mission(s, INTUITIVE, conflicts=bad), lambda: evaluate([s], INTUITIVE, conflicts=bad),
                 lambda: SteppedMission(s, INTUITIVE, conflicts=bad)):
        with pytest.raises(RescueError) as e:
            call()
        msg = str(e.value)
        assert "\n" not in msg and e.value.field == "conflicts" and all(n in msg for n in CONFLICT_DECISIONS), msg
    with pytest.raises(RescueError, match="unknown decision 'sideways'"):
        conflict_mask(["sideways"])


def test_protocol_conflicts_in_a_scenario_file_restricts_the_decisions(tmp_path):
    base = load_named_scenario(ALL_FIRE)
    assert base.protocol.conflicts == list(CONFLICT_DECISIONS)  # the default: all three
    on = run_mission(base, INTUITIVE, seed=0)
    assert all(on.counters[COUNTER[d]] > 0 for d in CONFLICT_DECISIONS)
    f = _with_protocol_conflicts(tmp_path, ["in-bound"])
    assert "in-bound" in f.read_text()
    only = load_scenario(f)
    assert only.protocol.conflicts == ["in-bound"]
    r = run_mission(only, INTUITIVE, conflicts=True, seed=0, trace=True)
    assert r.counters["conflicts_in_bound"] > 0 and r.counters["conflicts_in_process"] == r.counters["conflicts_aiding"] == 0
    assert r.counters["aid_calls"] == 0
    # the same mission as the run's switch naming in-bound alone on the unrestricted scenario
    same = run_mission(base, INTUITIVE, conflicts=["in-bound"], seed=0, trace=True)
    assert r.to_dict() | {"conflicts": None} == same.to_dict() | {"conflicts": None}
    assert np.array_equal(r.trace.events, same.trace.events) and np.array_equal(r.trace.robots, same.trace.robots)
    # the intersection: the scenario allows in-bound, the run aiding only, so none is made: the switch off
    none = run_mission(only, INTUITIVE, conflicts=["aiding"], seed=0)
    off = run_mission(base, INTUITIVE, conflicts=False, seed=0)
    assert none.to_dict() | {"conflicts": None} == off.to_dict() | {"conflicts": None}
    # an empty list: no decisions, whatever the switch
    empty = load_scenario(_with_protocol_conflicts(tmp_path, [], "e.yaml"))
    assert run_mission(empty, INTUITIVE, seed=0).to_dict() | {"conflicts": None} == off.to_dict() | {"conflicts": None}


@pytest.mark.parametrize("names,expect", [(["aiding", "aiding"], "lists 'aiding' twice"), (["in-bound", "outbound"], "'in-process', 'in-bound' or 'aiding'"),
                                          ("in-bound", "valid list")])
def test_protocol_conflicts_refuses_duplicates_and_unknown_names(tmp_path, names, expect):
    d = to_data(load_named_scenario("cart")) | {"name": "cart"}
    d.setdefault("protocol", {})["conflicts"] = names
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(d))
    with pytest.raises(RescueError) as e:
        load_scenario(f)
    msg = str(e.value)
    assert "\n" not in msg and e.value.field.startswith("protocol.conflicts") and expect in msg and str(f) in msg, msg


def test_a_batch_with_mixed_masks_gives_each_mission_its_single_run(paper50):
    """Missions of one batch under different decisions (per mission, and per scenario through
    protocol.conflicts) each score as they do alone."""
    suite = list(load_suite("paper50").scenarios)[:12]
    # the scenarios' own lists differ: scenario k allows the decisions of mask k % 8
    mixed = [s.model_copy(update={"protocol": s.protocol.model_copy(update={"conflicts": _names(k % 8)})}) for k, s in enumerate(suite)]
    assert {conflict_mask(s.protocol.conflicts) for s in mixed} == set(range(8))
    switch = ["in-process", "aiding"]
    ev = evaluate(mixed, INTUITIVE, conflicts=switch, trials=2, seed=9)
    assert ev.conflicts == switch
    for t in range(2):
        for k, s in enumerate(mixed):
            alone = run_mission(s, INTUITIVE, conflicts=switch, seed=9, trial=t)
            assert (alone.score, alone.steps) == (ev.scores[0, t, k], ev.steps[0, t, k]), (s.name, t)
            assert [alone.counters[n] for n in K.COUNTER_NAMES] == list(ev.counters[0, t, k]), (s.name, t)
    # the compiled batch call with a different mask for each mission
    p = pack(suite)
    M = 2 * len(suite)
    m_scen = np.tile(np.arange(len(suite), dtype=np.int64), 2)
    m_trial = np.repeat(np.arange(2, dtype=np.int64), len(suite))
    m_conf = (np.arange(M, dtype=np.int64) * 3) % 8
    nP = p.si[m_scen, I_NP]
    nR = p.si[m_scen, I_NR]
    off_p = np.concatenate([[0], np.cumsum(nP)]).astype(np.int64)
    off_r = np.concatenate([[0], np.cumsum(nR)]).astype(np.int64)
    steps, score, done = np.zeros(M, np.int64), np.zeros(M, np.int64), np.zeros(M, np.bool_)
    deliv, states = np.zeros(int(off_p[-1]), np.int32), np.zeros((int(off_r[-1]), K.NSTATE), np.int32)
    counts = np.zeros((M, K.NCOUNT), np.int64)
    K.run_batch((m_scen, np.zeros(M, np.int64), m_trial, m_conf, np.zeros(M, np.int64)), np.ascontiguousarray(INTUITIVE[None, :]),
                np.uint64(4), K.suite_record(p), (steps, score, done, deliv, off_p[:-1], states, off_r[:-1], counts))
    for i in range(M):
        alone = run_mission(suite[m_scen[i]], INTUITIVE, conflicts=conflict_label(m_conf[i]), seed=4, trial=int(m_trial[i]))
        assert (alone.score, alone.steps) == (score[i], steps[i]) and [alone.counters[n] for n in K.COUNTER_NAMES] == list(counts[i]), i
    assert len(set(m_conf.tolist())) == 8
