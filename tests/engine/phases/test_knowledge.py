"""Knowledge through the channel (MODEL.md 14, ``communication.knowledge``): with ``own`` each robot
keeps its own debris map and its own view of the deliveries and priorities, and learns the others'
only by messages (map updates, delivery announcements) that go through the same loss and range;
with ``team`` (the idealised alternative) the team shares one map and the true deliveries."""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine import kernel as K
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.check import result_digest
from rescuebots.engine.phases.common import (
    M_COST,
    M_FROM,
    M_KIND,
    M_PART,
    M_ROUND,
    MSG_CALL,
)
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from tests.helpers import base_data, events

INTUITIVE = load_weights("intuitive")


@njit
def _views(m):
    """What the robots know of mission ``m`` (read inside compiled code: the proxies do not expose
    the groups): the maps' known obstacles (K, NO); each robot's undelivered parts and priorities
    (R, P); the true priorities (P,)."""
    return m.nav.known.copy(), m.rb.vrem.copy(), m.rb.vprio.copy(), m.pt.prio.copy()


def two_far_robots(knowledge: str, loss: float):
    """Robot a starts 3 units from debris A, robot b 3 units from debris B, 100 units apart: each
    senses its own at once and cannot come near the other's in 60 steps."""
    d = base_data()
    d["world"] = {"width": 100.0, "height": 100.0}
    d["goal"] = {"position": [50.0, 50.0], "radius": 4.0}
    d["robots"] = [
        {"id": "a", "position": [10.0, 10.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
        {"id": "b", "position": [90.0, 90.0], "heading": np.pi, "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
    ]
    d["parts"] = [{"id": "p", "position": [50.0, 10.0], "radius": 1.0, "weight": 1.0, "capability": "push"}]
    d["obstacles"] = [
        {"id": "A", "shape": "circle", "position": [10.0, 14.0], "radius": 1.0},
        {"id": "B", "shape": "circle", "position": [90.0, 86.0], "radius": 1.0},
    ]
    d["communication"] = {"loss": loss, "knowledge": knowledge}
    return scenario_from_data(d, "two-far")


def _sensed_by(s, res, r: int) -> set[int]:
    """The obstacles (circles) robot ``r`` came within its detection range of at some step."""
    rob = res.trace.robots
    out = set()
    for k, ob in enumerate(s.obstacles):
        gap = np.hypot(rob[:, r, 0] - ob.position[0], rob[:, r, 1] - ob.position[1]) - ob.radius
        if (gap <= s.robots[r].detection_range + 1e-9).any():
            out.add(k)
    return out


def _known_after(s, steps: int):
    m = SteppedMission(s, INTUITIVE, trace=True)
    m.step(steps)
    return m, _views(m.state)[0]


def _two_parts_in_a_row(loss: float, knowledge: str, b_range: float, q: dict) -> dict:
    """Robot a 10 units from part p, robot b slow and far at the top left, and part q (``q``: its
    position and weight) behind p in the task graph."""
    d = base_data()
    d["world"] = {"width": 100.0, "height": 100.0}
    d["robots"] = [
        {"id": "a", "position": [20.0, 50.0], "heading": 0.0, "capabilities": ["push"], "capacity": 2.0},
        {"id": "b", "position": [10.0, 95.0], "heading": 0.0, "speed": 0.3, "capabilities": ["push"], "capacity": 2.0,
         "detection_range": b_range},
    ]
    d["parts"] = [{"id": "p", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "push"},
                  {"id": "q", "radius": 1.0, "capability": "push", **q}]
    d["edges"] = [["p", "q"]]
    d["communication"] = {"loss": loss, "knowledge": knowledge}
    return d


def delivery_and_a_bystander(loss: float):
    """Robot a delivers part p (in 60-odd steps); robot b, slow and far, cannot come within sight of
    the goal; part q, behind p in the task graph, is far from both (nobody finds it soon)."""
    d = _two_parts_in_a_row(loss, "own", 1.0, {"position": [95.0, 5.0], "weight": 1.0})
    d["limits"] = {"step_limit": 150}
    return scenario_from_data(d, "bystander")


@njit
def _calls(m, r: int, j: int):
    """The calls from robot ``r`` about part ``j`` in mission ``m``'s message buffers (both: the one
    being delivered and the one being filled): their priority column (``M_COST``) and their step."""
    out = []
    for b in range(2):
        for q in range(m.cm.nmsg[b]):
            row = m.cm.msg[b, q]
            if row[M_KIND] == MSG_CALL and int(row[M_FROM]) == r and int(row[M_PART]) == j:
                out.append((row[M_COST], row[M_ROUND]))
    return out


def a_delivery_and_a_waiter(loss: float, knowledge: str = "own"):
    """Robot a delivers part p (in 60-odd steps); robot b, slow and far from the goal, waits from the
    start at part q, too heavy for it and behind p in the task graph, and calls for help every 20
    steps."""
    d = _two_parts_in_a_row(loss, knowledge, 1.5, {"position": [12.0, 95.0], "weight": 3.5})
    d["protocol"] = {"recall_interval": 20}
    d["limits"] = {"step_limit": 200}
    return scenario_from_data(d, "waiter")


@njit
def _beliefs_now(m):
    """Mission ``m``'s belief inputs, read inside compiled code: targets, states, aims, what each
    robot keeps in mind and where, its delivered view and priorities, and the maps' known debris."""
    rb = m.rb
    return (rb.target.copy(), rb.state.copy(), rb.heard_free.copy(), rb.mem_x.copy(), rb.mem_y.copy(), rb.vrem.copy(),
            m.nav.known.copy())


def _belief_table(tr, R: int, P: int, t: int) -> np.ndarray:
    """The recorded beliefs at step ``t``: (R, P, 4) code, x, y, priority (code 0 where nothing)."""
    out = np.zeros((R, P, 4))
    for row in tr.beliefs[tr.beliefs[:, 0] <= t]:
        out[int(row[1]), int(row[2])] = row[3:]
    return out


def test_own_maps_hold_only_what_was_sensed_or_heard():
    """Every message lost: each robot knows only the debris it came within range of, so the two
    maps differ. No message lost: each knows both (the other's by a map update). Team knowledge:
    one map."""
    deaf = two_far_robots("own", 1.0)
    m, known = _known_after(deaf, 60)
    res = m.result()
    assert known.shape == (2, 2)
    for r in range(2):
        assert set(np.nonzero(known[r])[0]) == _sensed_by(deaf, res, r), r
    assert known[0, 0] and not known[0, 1] and known[1, 1] and not known[1, 0]
    assert res.counters["map_updates"] >= 2 and res.counters["messages_lost"] >= res.counters["map_updates"]

    heard = two_far_robots("own", 0.0)
    m, known = _known_after(heard, 60)
    assert known.all()
    assert _sensed_by(heard, m.result(), 0) == {0}  # a knows B only by b's map update
    assert m.result().counters["map_updates"] >= 2

    lost = [e for e in res.trace.event_records(deaf) if e["event"] == "lost" and e["message"] == "map update"]
    assert lost and {e["obstacle"] for e in lost} == {"A", "B"}  # a trace names every kind of message lost

    team = two_far_robots("team", 1.0)
    m, known = _known_after(team, 60)
    assert known.shape == (1, 2) and known.all()  # pooled outside the channel
    assert m.result().counters["map_updates"] == 0


def test_a_delivery_is_known_only_to_those_who_delivered_it_heard_of_it_or_saw_it():
    """With every message lost the bystander still believes p undelivered and q's priority
    unchanged, while the pusher knows both; with none lost the bystander's view of the priorities
    is the truth (equation 1)."""
    for loss in (1.0, 0.0):
        s = delivery_and_a_bystander(loss)
        m = SteppedMission(s, INTUITIVE, trace=True)
        m.step(120)
        res = m.result()
        assert res.delivered["p"] is not None and res.delivered["q"] is None, res.delivered
        rob = res.trace.robots
        assert (np.hypot(rob[:, 1, 0] - 80.0, rob[:, 1, 1] - 50.0) > 5.0 + 1.0).all()  # b never saw the goal
        _, vrem, vprio, prio = _views(m.state)
        assert prio[1] > s.priority  # p's priority flowed to q
        assert not vrem[0, 0] and vprio[0, 1] == prio[1]  # the pusher knows
        assert res.counters["deliveries_announced"] == 1
        if loss == 1.0:
            assert vrem[1, 0] and vprio[1, 1] == s.priority
        else:
            assert not vrem[1, 0] and vprio[1, 1] == prio[1]


def test_own_knowledge_is_the_same_mission_on_any_grid_and_in_any_batch():
    """The grids are ours (no answer may change); nor may the batch a mission runs in."""
    from rescuebots.scenarios.library import load_named_scenario

    s0 = load_named_scenario("paper50-03")
    s = s0.model_copy(update={"communication": s0.communication.model_copy(update={"knowledge": "own"})})
    a = SteppedMission(s, INTUITIVE, seed=4, trace=True)
    b = SteppedMission(s, INTUITIVE, seed=4, trace=True, grids=False)
    a.step(s.limits.step_limit)
    b.step(s.limits.step_limit)
    assert result_digest(a.result()) == result_digest(b.result())
    one = run_mission(s, INTUITIVE, seed=4)
    assert one.steps == a.result().steps
    assert one.counters["map_updates"] > 0
    # in a batch, beside its team-knowledge twin
    from rescuebots.scenarios.library import Suite

    ev = evaluate(Suite(name="mix", scenarios=(s0, s)), INTUITIVE[None, :], trials=1, seed=4)
    assert int(ev.steps[0, 0, 1]) == one.steps


def test_a_searching_robot_forgets_a_remembered_part_it_sees_pushed_by_others():
    """A robot keeps in mind where it saw a part; when it sees the part itself elsewhere, pushed by
    others, it forgets it. Before this rule a robot in ``paper50-00`` (seed 11, trial 23) stood for
    4,700 steps heading for the spot, held up by the very part, which it held up in turn: no
    searching robot of these missions may stand still for 500 steps."""
    from rescuebots.engine import kernel as K
    from rescuebots.scenarios.library import load_named_scenario

    for name, trial in (("paper50-00", 23), ("paper50-21", 24), ("paper50-03", 0), ("paper50-11", 1)):
        s0 = load_named_scenario(name)
        s = s0.model_copy(update={"communication": s0.communication.model_copy(update={"knowledge": "own"})})
        res = run_mission(s, INTUITIVE, seed=11, trial=trial, trace=True)
        rob = res.trace.robots
        n = rob.shape[0]
        for t in range(0, n - 500, 100):
            still = np.hypot(rob[t + 500, :, 0] - rob[t, :, 0], rob[t + 500, :, 1] - rob[t, :, 1]) < 1e-9
            searching = (rob[t:t + 501, :, 3] == K.SEARCH).all(axis=0)
            assert not (still & searching).any(), (name, t, np.nonzero(still & searching)[0])
        assert res.completed, name


def test_a_call_carries_the_part_s_priority_as_the_caller_knows_it():
    """b's calls for q carry q's priority as b knows it (issue 12: calls carry the priority at the
    time of the call): with every message lost, b never hears that p was delivered, so its calls go
    on carrying q's first priority after the truth has moved on; with none lost, and with the pooled
    model, they carry the truth once p is delivered."""
    for loss, knowledge in ((1.0, "own"), (0.0, "own"), (0.0, "team")):
        s = a_delivery_and_a_waiter(loss, knowledge)
        m = SteppedMission(s, INTUITIVE, trace=True)
        seen = {}
        for _ in range(180):
            m.step(1)
            _, vrem, vprio, prio = _views(m.state)
            for cost, t in _calls(m.state, 1, 1):
                seen[int(t)] = (cost, vprio[1, 1] if knowledge == "own" else None, prio[1])
        res = m.result()
        assert res.delivered["p"] is not None and res.delivered["q"] is None, (loss, knowledge, res.delivered)
        after = {t: v for t, v in seen.items() if t > res.delivered["p"] + 1}
        before = {t: v for t, v in seen.items() if t < res.delivered["p"]}
        assert len(after) >= 3 and len(before) >= 1, (loss, knowledge, sorted(seen))
        for t, (cost, view, truth) in before.items():
            assert cost == s.priority, (loss, knowledge, t)
        for t, (cost, view, truth) in after.items():
            assert truth > s.priority
            if knowledge == "own":
                assert cost == view, (loss, t)  # what b knows
            expect = s.priority if loss == 1.0 else truth
            assert cost == expect, (loss, knowledge, t, cost, truth)


def test_the_trace_records_what_each_robot_knows_step_by_step():
    """Stepped alongside, the recorded beliefs and maps are the engine's state at every step: a
    robot's target is its target, a part in mind is where the robot remembers it, a part believed
    delivered is one it learnt delivered, and each map holds exactly the debris it has learnt."""
    from rescuebots.engine.kernel import KNOW_NAMES
    from rescuebots.scenarios.library import load_named_scenario

    s = load_named_scenario("paper50-03")
    R, P = len(s.robots), len(s.parts)
    free, target, delivered = (KNOW_NAMES.index(n) for n in ("in mind", "target", "delivered"))
    m = SteppedMission(s, INTUITIVE, trace=True)
    seen = {free: 0, target: 0, delivered: 0}
    snaps = []
    while not m.done:
        m.step(1)
        snaps.append((m.t, _beliefs_now(m.state)))
    tr = m.result().trace
    assert tr.map_known.shape == (R, len(s.obstacles))  # own knowledge: a map per robot
    for t, (tg, st, hf, mx, my, vrem, known) in snaps[::3]:
        b = _belief_table(tr, R, P, t)
        assert np.array_equal((tr.map_known >= 0) & (tr.map_known <= t), known), t
        for r in range(R):
            for j in range(P):
                code = b[r, j, 0]
                busy = tg[r] == j and st[r] not in (0, 5)  # not searching, not failed
                assert (code == target) == busy, (t, r, j)
                if code == free:
                    assert hf[r, j] and (b[r, j, 1], b[r, j, 2]) == (mx[r, j], my[r, j]), (t, r, j)
                if code == delivered:
                    assert not vrem[r, j] and tr.parts[t, j, 2] == 2, (t, r, j)  # never ahead of the truth
                seen[int(code)] = seen.get(int(code), 0) + 1
    assert all(seen[k] > 0 for k in (free, target, delivered)), seen  # the mission shows each kind
    team = s.model_copy(update={"communication": s.communication.model_copy(update={"knowledge": "team"})})
    tt = run_mission(team, INTUITIVE, trace=True).trace
    assert tt.map_known.shape == (1, len(s.obstacles)) and np.all(tt.beliefs[:, 6] == -1)  # the pooled map; true priorities


def test_recording_knowledge_changes_no_mission():
    """A traced mission's result equals the untraced one (the recorder only reads)."""
    from rescuebots.scenarios.library import load_named_scenario

    s = load_named_scenario("paper50-11")
    for alloc in ("immune", "cbba"):
        a = run_mission(s, INTUITIVE, trace=True, allocator=alloc, seed=3)
        b = run_mission(s, INTUITIVE, trace=False, allocator=alloc, seed=3)
        assert a.to_dict() == b.to_dict(), alloc


def test_a_lone_robot_fetches_the_part_it_sensed_while_busy():
    """On its way to the goal with part A, the robot passes part B, off its way (no in-bound
    decision). After delivering A it goes straight back for B, out of its sight by then."""
    d = base_data()
    d["parts"] = [
        {"id": "a", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "capability": "push"},
        {"id": "b", "position": [50.0, 58.0], "radius": 1.0, "weight": 1.0, "capability": "push"},
    ]
    s = scenario_from_data(d, "memory")
    for seed in range(3):
        res = run_mission(s, INTUITIVE, seed=seed, trace=True)
        assert res.completed
        t_a = res.delivered["a"]
        rob = res.trace.robots[:, 0, :2]
        b = np.array([50.0, 58.0])
        assert np.hypot(*(rob[t_a] - b)) > 20  # out of range when it is free again
        assert np.hypot(*(rob[t_a] - b)) - np.hypot(*(rob[t_a + 20] - b)) > 12  # heading for it at once (after turning round)
        join_b = [e for e in events(res, K.EV_JOIN) if int(e[3]) == 1]
        assert join_b and join_b[0][0] - t_a < 40, (seed, t_a, join_b)
