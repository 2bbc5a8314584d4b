"""Regimes on the command line (MODEL.md 17): every command that runs missions takes --regime,
refuses an unknown one in one line before anything runs or is written, and every stored result
records its regime, which its report names (a result stored before regimes were named is reported
as extended, said so)."""

from __future__ import annotations

import json
import sqlite3

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.model.io import save_scenario, scenario_from_data
from tests.helpers import base_data, refused

LEGACY_NOTE = "recorded before regimes were named"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def listing(folder):
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


def deadlock_file(tmp_path, patience=100):
    """Two robots of capacity 1, each at a part of weight 2 far from the other (as in
    tests/engine/phases/test_outcome.py): with patience they give up waiting and the mission ends;
    waiting for ever (the paper regime) they deadlock."""
    d = base_data()
    d["name"] = "two-heavy"
    d["world"] = {"width": 100.0, "height": 100.0}
    d["goal"] = {"position": [50.0, 90.0], "radius": 5.0}
    d["robots"] = [
        {"id": "a", "position": [10.0, 20.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
        {"id": "b", "position": [90.0, 20.0], "heading": float(np.pi), "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
    ]
    d["parts"] = [
        {"id": "p", "position": [14.0, 20.0], "radius": 1.0, "weight": 2.0, "capability": "push"},
        {"id": "q", "position": [86.0, 20.0], "radius": 1.0, "weight": 2.0, "capability": "push"},
    ]
    d["protocol"] = {"wait_patience": patience}
    d["limits"] = {"step_limit": 3000}
    return save_scenario(scenario_from_data(d, "two-heavy"), tmp_path / "two-heavy.yaml")


# ---- refused up front ------------------------------------------------------------------------------

COMMANDS = {
    "run": ["run", "cart"],
    "evaluate": ["evaluate", "--suite", "smoke"],
    "replay": ["replay", "cart", "--out", "{tmp}/x.gif"],
    "check": ["check", "cart"],
    "bench": ["bench"],
    "optimize": ["optimize", "--suite", "smoke", "--store", "{tmp}/o.db"],
    "compare": ["compare", "--preset", "compare-quick", "--out", "{tmp}/c"],
    "study": ["study", "patience-quick", "--out", "{tmp}/s"],
    "landscape": ["landscape", "--preset", "landscape-quick", "--out", "{tmp}/l"],
    "optimizers": ["optimizers", "--preset", "optimizers-quick", "--out", "{tmp}/o"],
}


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_an_unknown_regime_is_refused_in_one_line_naming_it_before_anything_is_written(tmp_path, capsys, name):
    argv = [a.replace("{tmp}", str(tmp_path)) for a in COMMANDS[name]]
    err = refused(capsys, [*argv, "--regime", "papr"], "--regime", "unknown regime 'papr'", "paper, extended")
    assert "Traceback" not in err
    assert listing(tmp_path) == []


@pytest.mark.parametrize("kind", ["compare", "study", "landscape", "optimizers"])
@pytest.mark.parametrize("value,said", [("papr", "unknown regime 'papr'; use one of paper, extended"),
                                        ("[paper, extended]", "must name one regime (paper, extended)"),
                                        ("3", "must name one regime")])
def test_the_regime_key_of_a_compare_or_study_file_is_checked_naming_the_file_and_field(tmp_path, capsys, kind, value, said):
    f = tmp_path / "f.yaml"
    if kind in ("compare", "landscape", "optimizers"):
        f.write_text(f"base: {kind}-quick\nregime: {value}\n")
        argv = [kind, "--preset", str(f), "--out", str(tmp_path / "r")]
    else:
        f.write_text(f"name: d\nbase: {{suite: smoke}}\nfactors: {{protocol.wait_patience: [50, null]}}\ntrials: 1\nregime: {value}\n")
        argv = ["study", str(f), "--out", str(tmp_path / "r")]
    refused(capsys, argv, "f.yaml: regime: ", said)
    assert listing(tmp_path) == ["f.yaml"]


def test_the_help_lists_every_registered_regime_and_what_it_does(capsys):
    from rescuebots.scenarios.regimes import get_regime, regime_names

    for cmd in ("run", "evaluate", "replay", "check", "bench", "optimize", "compare", "study", "landscape", "optimizers"):
        code, out, _ = run(capsys, cmd, "--help")
        text = " ".join(out.replace("│", " ").split())
        assert code == 0, cmd
        assert "--regime" in text, cmd
        for n in regime_names():
            assert " ".join(get_regime(n).summary.split()) in text, (cmd, n)


# ---- one mission, a suite ----------------------------------------------------------------------------

def test_run_records_its_regime_and_the_paper_regime_waits_for_ever(tmp_path, capsys):
    code, out, _ = run(capsys, "run", "cart", "--regime", "paper", "--json")
    assert code == 0 and json.loads(out)["regime"] == "paper"
    f = deadlock_file(tmp_path)
    code, out, _ = run(capsys, "run", f, "--no-conflicts", "--regime", "paper", "--json")
    paper = json.loads(out)
    assert code == 0 and paper["regime"] == "paper"
    assert paper["failure"] == "deadlock" and paper["counters"]["waits_abandoned"] == 0  # wait_patience none: nobody gives up
    code, out, _ = run(capsys, "run", f, "--no-conflicts", "--json")  # the default: extended, the file's patience of 100
    ext = json.loads(out)
    assert code == 0 and ext["regime"] == "extended" and ext["completed"] and ext["counters"]["waits_abandoned"] >= 1
    code, out, _ = run(capsys, "run", f, "--no-conflicts", "--regime", "paper")
    assert code == 0 and "regime paper" in out.splitlines()[0] and "deadlock" in out.splitlines()[0]
    for regime in ("paper", "extended"):  # a trace's header names the regime its mission ran in
        trace = tmp_path / f"{regime}.jsonl"
        assert run(capsys, "run", f, "--no-conflicts", "--regime", regime, "--trace", trace)[0] == 0
        assert json.loads(trace.read_text().splitlines()[0])["regime"] == regime


def test_evaluate_records_its_regime(tmp_path, capsys):
    f = deadlock_file(tmp_path)
    code, out, _ = run(capsys, "evaluate", "--suite", f, "--trials", "2", "--no-conflicts", "--regime", "paper", "--json")
    paper = json.loads(out)
    assert code == 0 and paper["regime"] == "paper" and paper["failures"]["deadlock"] == 2
    code, out, _ = run(capsys, "evaluate", "--suite", f, "--trials", "2", "--no-conflicts", "--json")
    ext = json.loads(out)
    assert ext["regime"] == "extended" and ext["completed_share"] == 1.0
    code, out, _ = run(capsys, "evaluate", "--suite", f, "--trials", "2", "--no-conflicts", "--regime", "paper")
    assert code == 0 and "regime paper" in out


def test_check_and_bench_run_each_mission_in_the_regime_named(tmp_path, capsys):
    """check and bench take the regime by name and apply it in every process they start, so the
    digest they compare is the regime's mission: under the paper regime the deadlocking file's
    mission deadlocks, under the extended one it does not."""
    from rescuebots.engine.api import run_mission
    from rescuebots.engine.bench import measure
    from rescuebots.engine.check import digest, result_digest
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.scenarios.regimes import get_regime

    f = str(deadlock_file(tmp_path))
    s = load_named_scenario(f)
    w = load_weights("intuitive")
    ref = run_mission(get_regime("paper").apply(s), w, conflicts=False, trace=True)
    assert ref.failure == "deadlock" and digest(f, list(w), 0, 0, False, "immune", "paper") == result_digest(ref)
    assert digest(f, list(w), 0, 0, False, "immune", "extended") == result_digest(run_mission(s, w, conflicts=False, trace=True))
    assert digest(f, list(w), 0, 0, False, "immune", "paper") != digest(f, list(w), 0, 0, False)
    code, out, _ = run(capsys, "check", f, "--no-python", "--regime", "paper", "--json")
    rows = json.loads(out)
    assert code == 0 and rows and all(r["passed"] and r["regime"] == "paper" and r["scenario"] == f for r in rows)
    assert measure(trials=1, regime="paper")["regime"] == "paper"


# ---- stored experiments -------------------------------------------------------------------------------

def strip_regime(db, kind):
    """Make the store's experiments of ``kind`` look stored before regimes were named."""
    con = sqlite3.connect(db)
    with con:
        for key, settings in con.execute("SELECT key, settings FROM experiments WHERE kind=?", (kind,)).fetchall():
            s = json.loads(settings)
            s.pop("regime", None)
            con.execute("UPDATE experiments SET settings=? WHERE key=?", (json.dumps(s), key))
    con.close()


def stored(db, kind):
    from rescuebots.store import Store

    with Store(db, readonly=True) as st:
        return st.experiments(kind)


OPT = ["optimize", "--suite", "cart", "--optimizer", "random", "--population", "4", "--max-generations", "1"]


def test_an_optimisation_records_its_regime_and_is_never_resumed_in_another(tmp_path, capsys):
    db = tmp_path / "o.db"
    code, out, _ = run(capsys, *OPT, "--store", db, "--regime", "paper", "--json")
    assert code == 0 and json.loads(out)["regime"] == "paper"
    assert [s["regime"] for s in stored(db, "optimize").values()] == ["paper"]
    refused(capsys, [*OPT, "--store", str(db), "--resume"], str(db), "other settings (regime)")
    code, out, _ = run(capsys, *OPT, "--store", db, "--regime", "paper", "--resume")  # the same regime: resumed (finished)
    assert code == 0 and "regime paper" in out
    code, out, _ = run(capsys, *OPT, "--store", db)  # another regime: another experiment
    assert code == 0 and "regime extended" in out
    assert sorted(s["regime"] for s in stored(db, "optimize").values()) == ["extended", "paper"]
    code, out, _ = run(capsys, "runs", "list", "--store", db)
    assert code == 0 and "regime paper" in out and "regime extended" in out
    code, out, _ = run(capsys, "runs", "show", "1", "--store", db)
    assert code == 0 and "regime: paper" in out
    code, out, _ = run(capsys, "runs", "show", "1", "--store", db, "--json")
    assert json.loads(out)["regime"] == "paper"


def test_an_optimisation_stored_before_regimes_were_named_resumes_in_extended_only(tmp_path, capsys):
    from rescuebots.engine.pack import pack
    from rescuebots.optim.loop import optimize
    from rescuebots.runs.runners import LocalRunner
    from rescuebots.scenarios.library import load_suite
    from rescuebots.store import Store

    db = tmp_path / "o.db"
    code, _, _ = run(capsys, *OPT, "--store", tmp_path / "now.db")
    assert code == 0
    (settings,) = stored(tmp_path / "now.db", "optimize").values()
    old = {k: v for k, v in settings.items() if k != "regime"}  # what the command stored before regimes were named
    with Store(db) as st:
        first = optimize(old, st, LocalRunner(pack(list(load_suite("cart").scenarios)), True))
    code, out, _ = run(capsys, *OPT, "--store", db, "--resume", "--json")
    assert code == 0 and json.loads(out)["best_score"] == first[0].best_score
    assert list(stored(db, "optimize").values()) == [old]  # resumed, not a second experiment
    refused(capsys, [*OPT, "--store", str(db), "--resume", "--regime", "paper"], "other settings (regime)")
    code, out, _ = run(capsys, "runs", "list", "--store", db)
    assert f"regime extended ({LEGACY_NOTE})" in out


COMPARE = "base: compare-quick\ntrials: 2\nchunk_trials: 2\nlosses: [0]\nranges: [null]\narms: [immune-intuitive, greedy]\n"


def first_lines(report, n=4):
    return "\n".join(report.read_text().splitlines()[:n])


def test_a_comparison_records_its_regime_and_its_report_names_it(tmp_path, capsys):
    from rescuebots.experiment.compare.report import build_compare_report
    from rescuebots.store import Store

    f = tmp_path / "c.yaml"
    f.write_text(COMPARE + "regime: paper\n")
    code, _, _ = run(capsys, "compare", "--preset", f, "--out", tmp_path / "r", "--store", tmp_path / "c.db")
    assert code == 0
    assert [s["regime"] for s in stored(tmp_path / "c.db", "compare").values()] == ["paper"]
    head = first_lines(tmp_path / "r" / "report.md")
    assert "Regime **paper** (the paper's protocol" in head and LEGACY_NOTE not in head
    # --regime overrides the file's: another experiment
    code, _, _ = run(capsys, "compare", "--preset", f, "--out", tmp_path / "r2", "--store", tmp_path / "c2.db", "--regime", "extended")
    assert code == 0 and [s["regime"] for s in stored(tmp_path / "c2.db", "compare").values()] == ["extended"]
    assert "Regime **extended** (our defaults" in first_lines(tmp_path / "r2" / "report.md")
    strip_regime(tmp_path / "c2.db", "compare")
    with Store(tmp_path / "c2.db", readonly=True) as st:
        build_compare_report(st, tmp_path / "r3")
    assert f"Regime **extended** ({LEGACY_NOTE}; our defaults" in first_lines(tmp_path / "r3" / "report.md")


def test_a_comparison_applies_its_regime_before_its_conditions():
    from rescuebots.experiment.compare.spec import Condition, condition_suite
    from rescuebots.scenarios.library import load_suite

    suite = load_suite("smoke")
    got = condition_suite(suite, Condition(0.3, 25.0), "paper")
    assert all(s.protocol.wait_patience is None and s.communication.loss == 0.3 and s.communication.range == 25.0 for s in got)
    assert [s.protocol for s in condition_suite(suite, Condition(0.3, 25.0))] == [s.protocol for s in suite.scenarios]


STUDY = "name: tiny\nbase: {suite: smoke}\nfactors: {protocol.wait_patience: [50, null]}\ntrials: 1\n"


def test_a_study_records_its_regime_and_its_report_names_it_and_its_levels_still_vary(tmp_path, capsys):
    from rescuebots.experiment.study.design import base_suite, cell_scenarios, cells
    from rescuebots.experiment.study.spec import load_study
    from rescuebots.experiment.study.report import build_study_report
    from rescuebots.store import Store

    f = tmp_path / "s.yaml"
    f.write_text(STUDY + "regime: paper\n")
    st = load_study(str(f))
    assert st["regime"] == "paper" and load_study(str(f), "extended")["regime"] == "extended"
    base = base_suite(st)
    # the regime first, the study's levels after: a patience study in the paper regime still varies patience
    assert [[s.protocol.wait_patience for s in cell_scenarios(st, base, c)] for c in cells(st)] == [[50] * 4, [None] * 4]
    code, _, _ = run(capsys, "study", f, "--out", tmp_path / "r", "--store", tmp_path / "s.db")
    assert code == 0 and [s["regime"] for s in stored(tmp_path / "s.db", "study").values()] == ["paper"]
    assert "Regime **paper** (the paper's protocol" in first_lines(tmp_path / "r" / "report.md")
    code, _, _ = run(capsys, "study", f, "--out", tmp_path / "r2", "--store", tmp_path / "s2.db", "--regime", "extended")
    assert code == 0 and [s["regime"] for s in stored(tmp_path / "s2.db", "study").values()] == ["extended"]
    strip_regime(tmp_path / "s2.db", "study")
    with Store(tmp_path / "s2.db", readonly=True) as sto:
        build_study_report(sto, tmp_path / "r3")
    assert f"Regime **extended** ({LEGACY_NOTE}; our defaults" in first_lines(tmp_path / "r3" / "report.md")


def test_a_study_without_a_regime_key_runs_in_extended(tmp_path):
    from rescuebots.experiment.study.spec import load_study

    f = tmp_path / "s.yaml"
    f.write_text(STUDY)
    assert load_study(str(f))["regime"] == "extended"
    assert load_study(str(f), "paper")["regime"] == "paper"
