"""The mission state is declared once (:mod:`rescuebots.engine.fields`): the generated records are
what the table writes, and a new mission's every field has the dtype and rank the table declares."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import numba
import pytest
from numba.core import types

from rescuebots.engine import fields, records
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data

INTUITIVE = load_weights("intuitive")


def test_the_committed_records_are_what_the_table_writes():
    assert fields.TARGET.read_text() == fields.generate(), (
        "src/rescuebots/engine/records.py is out of date with the table; run: python src/rescuebots/engine/fields.py")
    done = subprocess.run([sys.executable, fields.__file__, "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_a_changed_table_changes_the_generated_records(monkeypatch):
    """The drift check can fail: a field added to the table appears in the record, its allocation and the copy."""
    extra = fields.Field("probe", "f8", "R", 0, "a field for this test")
    group = dataclasses.replace(fields.ROBOTS, fields=fields.ROBOTS.fields + (extra,))
    monkeypatch.setattr(fields, "GROUPS", tuple(group if g.name == "Robots" else g for g in fields.GROUPS))
    text = fields.generate()
    assert text != fields.TARGET.read_text()
    assert "'mem_y', 'probe')" in text and "        a.probe.copy()," in text
    assert "probe: float64 (R,). A field for this test. Starts at ``0``." in text


def test_every_record_field_is_declared_once_in_order():
    for g in fields.GROUPS:
        names = [f.name for f in g.fields]
        assert len(set(names)) == len(names), g.name
        assert getattr(records, g.name).FIELDS == tuple(names)
        for f in g.fields:
            assert f.dtype in fields.DTYPES or f.dtype == "rec", (g.name, f.name)
            assert f.doc and not f.doc.endswith("."), (g.name, f.name)  # one line; the docstring adds the stop


_NUMPY = {"f8": types.float64, "f4": types.float32, "i8": types.int64, "i4": types.int32, "u8": types.uint64, "b1": types.boolean}


def _mission(name: str) -> SteppedMission:
    """Missions that between them make every policy's and option's arrays: immune traced, own
    knowledge, CBBA, the auction, the oracle, moving obstacles and faults."""
    cart = load_named_scenario("cart")
    if name == "immune traced":
        return SteppedMission(cart, INTUITIVE, seed=1, trace=True)
    if name == "own knowledge":
        own = scenario_from_data(base_data(communication={"knowledge": "own", "range": 20.0}))
        return SteppedMission(own, INTUITIVE, seed=1, trace=True)
    if name == "moving and faults":
        faulty = cart.model_copy(update={"faults": cart.faults.model_copy(update={"count": 1})})  # cart has moving obstacles
        return SteppedMission(faulty, INTUITIVE, seed=1)
    return SteppedMission(cart, INTUITIVE, seed=1, allocator=name)


@pytest.mark.parametrize("name", ["immune traced", "own knowledge", "cbba", "auction", "oracle", "moving and faults"])
def test_a_new_missions_fields_have_their_declared_dtype_and_rank(name):
    m = _mission(name)
    mission = numba.typeof(m.state)
    for g in fields.GROUPS:
        rec = mission if g.name == "Mission" else mission.field_dict[next(
            f.name for f in fields.MISSION.fields if f.shape == g.name)]
        assert list(rec.field_dict) == [f.name for f in g.fields], g.name
        for f in g.fields:
            t = rec.field_dict[f.name]
            if f.dtype == "rec":
                assert isinstance(t, types.StructRef) and t.name.startswith(f"numba.{f.shape}Type"), (g.name, f.name, t)
            elif f.dims:
                assert isinstance(t, types.Array), (g.name, f.name, t)
                assert (t.dtype, t.ndim, t.layout) == (_NUMPY[f.dtype], len(f.dims), "C"), (g.name, f.name, t)
            else:
                assert t == _NUMPY[f.dtype], (g.name, f.name, t)

