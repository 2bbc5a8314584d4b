"""The reproduction end to end on a small preset: every file of the report, its numbers against
the store, the report rebuilt from the store alone, and a killed run resumed to the same numbers."""

from __future__ import annotations

import sqlite3
import subprocess
import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from tests.helpers import kill_after_generations, read_csv
from rescuebots.experiment.reproduce.report import build_report, load_report_data
from rescuebots.experiment.reproduce.spec import DECISION_ARMS, EVALUATIONS
from rescuebots.experiment.reproduce.runner import run_reproduce
from rescuebots.experiment.stats import bootstrap_median, compare, paired_finding
from rescuebots.store import Store

TINY = {"suite": "smoke", "ga_runs": 2, "population": 4, "max_generations": 3, "ga_trials": 1,
        "final_trials": 12, "chunk_trials": 5, "seed": 7, "preset": "tiny", "regime": ["paper", "extended"], "decisions": 1,
        "test_suites": ["cart"], "test_trials": 3}
REGIMES = ("paper", "extended")
FIGURES = [f"{r}_{f}" for r in REGIMES for f in ["fig2", "fig3", "fig4", "fig5", "fig6_angle", "fig7_distance", "fig8_velocity",
                                                  "fig9_priority", "fig10_cost", "fig11_effort", "fig12_obstacles"]]
TABLES = ["table2", "table3", "table4", "comparisons", "decisions", "scale_of_S", "failures", "paper_vs_run", "train_test_gap",
          "settings"]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("repro")
    st = Store(d / "s.db")
    run_reproduce(dict(TINY), st)
    path = build_report(st, d / "report")
    return st, d, path


def test_every_table_and_figure_is_written(tiny):
    st, d, path = tiny
    text = path.read_text()
    for t in TABLES:
        assert (d / "report" / "tables" / f"{t}.md").stat().st_size > 0
        assert len(read_csv(d / "report" / "tables" / f"{t}.csv")) >= 2
    for f in FIGURES:
        png = d / "report" / "figures" / f"{f}.png"
        svg = d / "report" / "figures" / f"{f}.svg"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and svg.read_text().lstrip().startswith("<?xml")
        assert f"figures/{f}.png" in text
    for heading in ("Table 2", "Table 3", "Table 4", "What holds", "Conflict resolution taken apart", "McNemar", "Holm",
                    "leave-one-scenario-out", "The scale of S", "Settings"):
        assert heading in text, heading
    # the regimes are named first, and a run on the smoke suite says at its top that it is a smoke test
    assert text.index("**Regimes:** paper (") < text.index("A smoke test, not a result") < text.index("## What holds")


def test_table_numbers_match_the_store(tiny):
    st, d, _ = tiny
    data = load_report_data(st)
    assert data.regimes == list(REGIMES) and data.tags == ["train", "test-1"]
    t3 = {row[0]: row for row in read_csv(d / "report" / "tables" / "table3.csv")[1:]}
    t2 = read_csv(d / "report" / "tables" / "table2.csv")[1:]
    for regime in REGIMES:
        bests = np.array([r["best_score"] for r in data.ga[regime, "ga-cr"]])
        assert float(t3[regime][2]) == pytest.approx(np.median(bests)) and float(t3[regime][3]) == pytest.approx(np.mean(bests), abs=0.1)
        assert float(t3[regime][1]) == pytest.approx(np.std(bests, ddof=1), abs=0.1)
        best_run = min(data.ga[regime, "ga-cr"], key=lambda r: r["best_score"])
        assert [float(row[2]) for row in t2 if row[0] == regime] == pytest.approx([round(v, 4) for v in best_run["best_weights"]])
        # the GA weights evaluated are the best of the runs; the evaluations hold every trial
        assert data.evals[f"{regime}/train/ga-cr"]["weights"] == best_run["best_weights"]
        for label in [*EVALUATIONS, *DECISION_ARMS]:
            assert data.evals[f"{regime}/train/{label}"]["scores"].shape == (TINY["final_trials"], 4)
        for label in EVALUATIONS:
            assert data.evals[f"{regime}/test-1/{label}"]["scores"].shape == (TINY["test_trials"], 1)
    header, *rows = read_csv(d / "report" / "tables" / "comparisons.csv")
    row = dict(zip(header, rows[0]))  # Figure 3 in the paper regime on the training suite: the finding's better side first
    assert (row["regime"], row["suite"], row["comparison"]) == ("paper", "smoke", "Figure 3")
    a, b = data.evals["paper/train/ga-nocr"], data.evals["paper/train/intuitive-nocr"]
    f = paired_finding({k: a[k] for k in ("scores", "steps", "done")}, {k: b[k] for k in ("scores", "steps", "done")},
                       names=data.scenarios["train"], seed=TINY["seed"])
    assert row["first"] == "GA weights, no conflict resolution"
    assert float(row["median S (first)"]) == pytest.approx(np.median(a["S"])) and float(row["mean S (second)"]) == pytest.approx(np.mean(b["S"]), abs=0.1)
    assert float(row["signed-rank p across scenarios"]) == pytest.approx(f["scenario_p"], rel=1e-2)
    assert float(row["signed-rank p across trials (for comparison)"]) == pytest.approx(f["trial_p"], rel=1e-2)
    assert float(row["Holm-adjusted p"]) >= float(row["signed-rank p across scenarios"])
    # in the paper regime a waiting robot never gives up; in the extended one it does
    assert data.patience == {"paper": [0], "extended": [300]}


def test_evaluations_are_what_the_engine_gives(tiny):
    from rescuebots.engine.api import evaluate
    from rescuebots.scenarios.library import load_suite

    st, _, _ = tiny
    data = load_report_data(st)
    from rescuebots.scenarios.library import Suite
    from rescuebots.scenarios.regimes import get_regime

    for regime in REGIMES:
        e = data.evals[f"{regime}/train/intuitive-cr"]
        suite = Suite("smoke", get_regime(regime).apply_all(load_suite("smoke").scenarios))
        again = evaluate(suite, e["weights"], conflicts=True, trials=TINY["final_trials"], seed=e["seed"])
        assert np.array_equal(again.suite_scores[0], e["S"])
        assert np.array_equal(again.failures[0], e["failures"])  # each mission's failure cause, stored
        one = data.evals[f"{regime}/train/intuitive-only-in-bound"]
        again = evaluate(suite, one["weights"], conflicts=["in-bound"], trials=TINY["final_trials"], seed=e["seed"])
        assert one["conflicts"] == ["in-bound"] and np.array_equal(again.suite_scores[0], one["S"])


def test_the_failure_table_counts_each_stored_cause(tmp_path):
    """The report's failure table counts the causes stored for every mission, and the failed missions
    it counts are those the completion counts leave."""
    from rescuebots.engine.api import FAILURE_CAUSES

    st = Store(tmp_path / "f.db")
    run_reproduce(dict(TINY, final_trials=3, chunk_trials=3), st)
    data = load_report_data(st)
    rows = {(r[0], r[1], r[2]): r for r in read_csv(build_report(st, tmp_path / "rep").parent / "tables" / "failures.csv")[1:]}
    from rescuebots.experiment.reproduce.report import LABELS

    for label, e in data.evals.items():
        regime, tag, arm = label.split("/")
        f = e["failures"]
        row = rows[regime, LABELS[arm], data.suites[tag]]
        assert int(row[3]) == f.size and int(row[4]) == int((f >= 0).sum())
        assert [int(v) for v in row[5:]] == [int((f == k).sum()) for k in range(len(FAILURE_CAUSES))]
        assert int((f >= 0).sum()) == f.size - int(np.asarray(e["done"]).sum())


def test_running_a_finished_reproduction_again_only_rebuilds_its_report(tiny):
    st, d, _ = tiny
    before = st.db.execute("SELECT COUNT(*) FROM individuals").fetchone()[0]
    run_reproduce(dict(TINY), st)  # no --resume needed: nothing is simulated again
    assert st.db.execute("SELECT COUNT(*) FROM individuals").fetchone()[0] == before


def test_the_report_is_rebuilt_from_the_store_alone(tiny, capsys):
    st, d, _ = tiny
    assert main(["report", "--store", str(d / "s.db"), "--out", str(d / "again")]) == 0
    for t in TABLES:
        assert (d / "again" / "tables" / f"{t}.csv").read_text() == (d / "report" / "tables" / f"{t}.csv").read_text()


def test_bootstrap_and_effect_size_on_known_samples():
    a = np.arange(100.0)
    m, lo, hi = bootstrap_median(a, seed=1)
    assert m == 49.5 and lo < 49.5 < hi
    c = compare(a, a + 1000)
    assert c["cliffs_delta"] == -1.0 and c["p"] < 1e-10
    assert compare(a, a)["cliffs_delta"] == 0.0


def test_an_unfinished_store_is_refused(tmp_path, capsys):
    st = Store(tmp_path / "empty.db")
    st.close()
    assert main(["report", "--store", str(tmp_path / "empty.db"), "--out", str(tmp_path / "r")]) == 2
    assert "holds no reproduction" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_bad_presets_are_refused(tmp_path, capsys):
    assert main(["reproduce", "--preset", "huge", "--out", str(tmp_path / "r")]) == 2
    assert "unknown preset" in capsys.readouterr().err
    f = tmp_path / "p.yaml"
    f.write_text("base: quick\nga_runs: 0\n")
    assert main(["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
    assert "ga_runs: must be a whole number" in capsys.readouterr().err
    f.write_text("base: quick\nruns: 3\n")
    assert main(["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
    assert "runs: unknown key" in capsys.readouterr().err
    assert not list(tmp_path.glob("r*"))


def test_killed_reproduce_resumes_to_the_same_report_numbers(tmp_path):
    preset = tmp_path / "mid.yaml"
    preset.write_text("base: quick\nsuite: paper50\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 2\npopulation: 6\n"
                      "max_generations: 6\nfinal_trials: 30\nchunk_trials: 10\n")
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "reproduce", "--preset", str(preset)]
    whole = subprocess.run([*cmd, "--out", str(tmp_path / "whole"), "--store", str(tmp_path / "whole.db")], capture_output=True, text=True)
    assert whole.returncode == 0, whole.stderr
    db = tmp_path / "killed.db"
    proc = subprocess.Popen([*cmd, "--out", str(tmp_path / "killed"), "--store", str(db)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill_after_generations(proc, db, 4)
    assert not (tmp_path / "killed" / "report.md").exists()
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    con.close()
    again = subprocess.run([*cmd, "--out", str(tmp_path / "killed"), "--store", str(db), "--resume"], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    for t in ("table2", "table3", "table4", "comparisons", "paper_vs_run"):
        assert (tmp_path / "killed" / "tables" / f"{t}.csv").read_text() == (tmp_path / "whole" / "tables" / f"{t}.csv").read_text(), t


def _one_regime_store(tmp_path):
    st = Store(tmp_path / "one.db")
    key = run_reproduce(dict(TINY, regime=["extended"], decisions=0, test_suites=[], final_trials=3, chunk_trials=3), st)
    return st, key


def test_a_reproduction_stored_before_regimes_is_reported_as_the_extended_one_it_ran(tmp_path):
    """A store written before regimes were named (no regime in its settings, labels without one):
    it ran each scenario's own settings, which is the extended regime, and the report says so."""
    import json

    st, key = _one_regime_store(tmp_path)
    before = load_report_data(st)
    for k, settings in st.experiments().items():
        old = {n: v for n, v in settings.items() if n not in ("regime", "test_suites", "test_suite_hashes")}
        st.db.execute("UPDATE experiments SET settings=? WHERE key=?", (json.dumps(old, sort_keys=True), k))
    st.db.execute("UPDATE chunks SET part=substr(part, length('extended/train/') + 1)")
    st.db.commit()
    data = load_report_data(st)
    assert data.legacy and data.regimes == ["extended"] and set(data.evals) == set(before.evals)
    for label, e in before.evals.items():
        assert np.array_equal(data.evals[label]["scores"], e["scores"])
    text = build_report(st, tmp_path / "old").read_text()
    assert "**Regime:** extended" in text and "recorded before regimes were named" in text


def test_a_stored_regime_this_version_does_not_know_is_refused_not_guessed(tmp_path, capsys):
    import json

    st, key = _one_regime_store(tmp_path)
    settings = st.experiments("reproduce")[key] | {"regime": ["paper-ish"]}
    st.db.execute("UPDATE experiments SET settings=? WHERE key=?", (json.dumps(settings, sort_keys=True), key))
    st.db.commit()
    st.close()
    assert main(["report", "--store", str(tmp_path / "one.db"), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert "unknown regime 'paper-ish'" in err and "regime" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "r").exists()


def test_the_regime_option_and_key_choose_what_runs_and_unknown_ones_are_refused(tmp_path, capsys):
    from rescuebots.experiment.reproduce.spec import load_preset

    from rescuebots.experiment.reproduce.spec import PRESETS

    assert PRESETS["paper"]["regime"] == PRESETS["quick"]["regime"] == ["paper", "extended"]  # the paper's regime first
    assert load_preset("quick")["regime"] == ["paper", "extended"] and load_preset("quick", "extended")["regime"] == ["extended"]
    f = tmp_path / "p.yaml"
    f.write_text("base: quick\nregime: paper\n")
    assert load_preset(str(f))["regime"] == ["paper"]
    assert main(["reproduce", "--preset", "quick", "--regime", "wait", "--out", str(tmp_path / "r")]) == 2
    assert "--regime: unknown regime 'wait'" in capsys.readouterr().err
    f.write_text("base: quick\nregime: [paper, nowhere]\n")
    assert main(["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
    assert "p.yaml: regime: unknown regime 'nowhere'" in capsys.readouterr().err
    assert not list(tmp_path.glob("r*"))
