"""Regimes (MODEL.md 17): what each sets, what it leaves alone, and names refused in one line."""

from __future__ import annotations

import pytest

from rescuebots.errors import RescueError
from rescuebots.scenarios.library import load_suite
from rescuebots.scenarios.regimes import LEGACY, Regime, get_regime, read_regimes, regime_names, stored_regime


def test_the_paper_regime_waits_for_ever_and_changes_nothing_else():
    suite = load_suite("smoke").scenarios
    paper = get_regime("paper").apply_all(suite)
    for before, after in zip(suite, paper):
        assert before.protocol.wait_patience == 300 and after.protocol.wait_patience is None
        b, a = before.model_dump(), after.model_dump()
        b["protocol"].pop("wait_patience")
        a["protocol"].pop("wait_patience")
        assert a == b  # every other setting as the file gives it
    assert get_regime("extended").apply_all(suite) == tuple(suite)


def test_the_paper_regime_overrides_what_a_file_sets_and_its_values_validate():
    from rescuebots.model.scenario import Scenario

    s = load_suite("smoke").scenarios[0]
    mine = s.model_copy(update={"protocol": s.protocol.model_copy(update={"wait_patience": 17})})
    out = get_regime("paper").apply(mine)
    assert out.protocol.wait_patience is None
    assert Scenario.model_validate(out.model_dump(mode="json")) == out  # what a regime gives is a valid scenario


def test_unknown_and_repeated_regimes_are_refused_naming_them():
    with pytest.raises(RescueError, match="unknown regime 'papr'; use one of paper, extended") as e:
        get_regime("papr")
    assert e.value.field == "--regime"
    with pytest.raises(RescueError, match="twice"):
        read_regimes(["paper", "paper"], source="p.yaml")
    with pytest.raises(RescueError, match="at least one"):
        read_regimes([], source="p.yaml")
    with pytest.raises(RescueError, match="unknown regime 3"):
        read_regimes(3, source="p.yaml")
    assert read_regimes("paper") == ["paper"] and read_regimes(["extended", "paper"]) == ["extended", "paper"]


def test_a_result_stored_before_regimes_is_read_as_extended():
    assert LEGACY == "extended" and stored_regime({}) == "extended" and stored_regime({"regime": "paper"}) == "paper"
    assert regime_names()[:2] == ["paper", "extended"]


def test_a_regime_that_names_a_field_scenarios_lack_is_an_error_not_a_silent_no_op():
    bad = Regime("bad", "a typo", {"protocol.wait_patiense": None})
    with pytest.raises(ValueError, match="wait_patiense"):
        bad.apply(load_suite("smoke").scenarios[0])
