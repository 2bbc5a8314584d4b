"""The engine's encodings are single tables (:class:`rescuebots.engine.phases.common.Code`), and
every code the engine emits decodes."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from rescuebots.engine import kernel as K
from rescuebots.engine.api import Trace, run_mission
from rescuebots.engine.phases import common
from rescuebots.engine.phases.record import KNOW_NAMES
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario

INTUITIVE = load_weights("intuitive")
ENGINE = Path(K.__file__).parent


@pytest.mark.parametrize("code, prefix", common.ENCODINGS, ids=[c.__name__ for c, _ in common.ENCODINGS])
def test_each_encoding_is_one_table_and_its_ints_are_its_members(code, prefix):
    assert [int(m) for m in code] == list(range(len(code))), "members numbered 0, 1, ... in order"
    labels = code.labels()
    assert len(set(labels)) == len(labels) and all(labels)
    for m in code:
        assert getattr(common, prefix + m.name) == int(m), f"{prefix}{m.name} is not {code.__name__}.{m.name}"
        assert type(getattr(common, prefix + m.name)) is int  # a plain int, as compiled code reads it


def test_the_name_tuples_are_the_tables_labels():
    assert common.STATE_NAMES == common.State.labels() and common.NSTATE == len(common.State)
    assert common.EVENT_NAMES == common.Event.labels() and common.COUNTER_NAMES == common.Counter.labels()
    assert common.NCOUNT == len(common.Counter) == len(common.COUNTER_NAMES)
    assert len(common.MSG_BYTES) == len(common.MSG_COUNTER) == len(common.Message)
    assert K.STATE_NAMES == common.STATE_NAMES and K.COUNTER_NAMES == common.COUNTER_NAMES


def test_coded_event_values_are_named_not_literal():
    """A call's subtype, a leave's reason and a conflict's decision are written by name (a number
    written as a literal once drifted from the names a trace reads it with)."""
    text = "\n".join(f.read_text() for f in sorted(ENGINE.rglob("*.py")))
    calls = re.findall(r"event\(log, \w+, (EV_CALL|EV_LEAVE|EV_CONFLICT), [^,]+, [^,]+, ([^,]+),", text)
    assert len(calls) >= 6
    for kind, value in calls:
        assert not re.fullmatch(r"-?[0-9.]+", value.strip()), (kind, value)
    gives = re.findall(r"_give_up\(r, j, t, ([^,]+), c, rb, log\)", text)
    assert len(gives) >= 4 and all(re.fullmatch(r"float\(LEAVE_[A-Z_]+\)", g) for g in gives), gives


def test_every_leave_reason_decodes_in_a_trace():
    s = load_named_scenario("cart")
    ev = np.array([[7.0, common.EV_LEAVE, 0, 0, float(k), 0.0] for k in common.Leave])
    tr = Trace(robots=np.zeros((1, 1, 5)), parts=np.zeros((1, 1, 4)), dynamic=np.zeros((1, 0, 2)), events=ev)
    assert [r["reason"] for r in tr.event_records(s)] == list(common.LEAVE_REASONS)


def _variants():
    """Missions that between them emit most kinds of event: every policy, loss, faults that end,
    short patience, own knowledge at short range."""
    base = load_named_scenario("paper50-03")
    hard = base.model_copy(update={
        "communication": base.communication.model_copy(update={"loss": 0.3}),
        "faults": base.faults.model_copy(update={"count": 2, "window": [20, 120], "duration": 80}),
        "protocol": base.protocol.model_copy(update={"wait_patience": 30}),
    })
    own = base.model_copy(update={"communication": base.communication.model_copy(update={"knowledge": "own", "range": 15.0})})
    for policy in ("immune", "greedy", "auction", "cbba", "oracle"):
        yield policy, base, policy
    yield "loss, faults, patience", hard, "immune"
    yield "own knowledge", own, "immune"
    yield "cbba under loss", hard, "cbba"


def test_every_code_the_engine_emits_decodes():
    kinds: set[str] = set()
    for _, s, policy in _variants():
        for seed in (0, 1):
            res = run_mission(s, INTUITIVE, seed=seed, trace=True, allocator=policy)
            tr = res.trace
            assert set(np.unique(tr.robots[:, :, 3]).astype(int)) <= set(range(len(common.State)))
            assert set(np.unique(tr.parts[:, :, 2]).astype(int)) <= set(range(len(common.Status)))
            assert set(np.unique(tr.beliefs[:, 3]).astype(int)) <= set(range(len(KNOW_NAMES)))
            codes = tr.events[:, 1].astype(int)
            assert set(codes) <= set(range(len(common.Event)))
            records = tr.event_records(s)  # decodes every value a coded event carries
            assert len(records) == len(tr.events)
            kinds |= {r["event"] for r in records}
            assert len(res.counters) == len(common.Counter)
    # the variants reach most of the table: a kind never emitted would hide a code no test decodes
    assert len(kinds) >= 13, sorted(set(common.EVENT_NAMES) - kinds)
