"""The registry of experiment kinds: every kind's spec, runner, check and report resolve to the
functions the commands use, a part's kind is its whole's, and what a report calls each kind."""

from __future__ import annotations

import inspect

import pytest

from rescuebots.runs import kinds as K


def test_every_kind_names_functions_that_exist_with_the_arguments_it_documents():
    names = [k.name for k in K.kinds()]
    assert names == ["reproduce", "compare", "study", "landscape", "optimizers", "optimize"]
    assert [k.name for k in K.kinds(reported=True)] == ["reproduce", "compare", "study", "landscape", "optimizers"]
    for k in K.kinds():
        run = inspect.signature(k.function("run"))
        assert {"resume", "dask"} <= set(run.parameters) or k.name == "optimize", k.name
        if k.report:
            assert list(inspect.signature(k.function("report")).parameters)[:3] == ["store", "out", "key"], k.name
            assert list(inspect.signature(k.function("finished")).parameters) == ["store", "key", "settings"], k.name
            assert list(inspect.signature(k.function("load")).parameters)[:2] == ["spec", "regime"], k.name


def test_the_commands_use_the_registered_functions():
    from rescuebots.experiment.compare.runner import run_compare
    from rescuebots.experiment.study.report import build_study_report

    assert K.kind("compare").function("run") is run_compare
    assert K.kind("study").function("report") is build_study_report


def test_a_parts_kind_is_its_wholes_and_an_unknown_kind_is_a_clear_error():
    assert K.kind("reproduce-ga-cr").name == "reproduce" and K.kind("reproduce-opt-cma").name == "reproduce"
    with pytest.raises(KeyError, match="no experiment kind is called 'tournament'"):
        K.kind("tournament")
    with pytest.raises(LookupError, match="has no report"):
        K.kind("optimize").function("report")


def test_a_kind_is_counted_in_words_and_registered_once(monkeypatch):
    assert K.kind("optimize").count(1) == "an optimisation" and K.kind("study").count(3) == "3 studies"
    assert K.kind("optimizers-nsga2") is K.kind("optimizers") and K.kind("optimizers").count(1) == "a comparison of optimisers"
    monkeypatch.setattr(K, "_KINDS", dict(K._KINDS))
    new = K.register(K.Kind("tournament", "tournament", "tournaments", "", "rescuebots.optim.loop:optimize"))
    assert K.kind("tournament") is new and K.kinds()[-1] is new
    with pytest.raises(ValueError, match="registered already"):
        K.register(new)
