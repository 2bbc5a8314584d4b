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
from rescuebots.experiment.report import build_report, load_report_data
from rescuebots.experiment.reproduce import EVALUATIONS, run_reproduce
from rescuebots.experiment.stats import bootstrap_median, compare, paired
from rescuebots.store import Store

TINY = {"suite": "smoke", "ga_runs": 2, "population": 4, "max_generations": 3, "ga_trials": 1,
        "final_trials": 12, "chunk_trials": 5, "seed": 7, "preset": "tiny"}

FIGURES = ["fig2", "fig3", "fig4", "fig5", "fig6_angle", "fig7_distance", "fig8_velocity", "fig9_priority",
           "fig10_cost", "fig11_effort", "fig12_obstacles"]
TABLES = ["table2", "table3", "table4", "comparisons", "failures", "paper_vs_run", "settings"]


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
    for heading in ("Table 2", "Table 3", "Table 4", "What holds", "Mann-Whitney", "Wilcoxon", "Settings"):
        assert heading in text
    # a run on the smoke suite says at its top that it is a smoke test
    assert text.index("A smoke test, not a result") < text.index("## What holds")


def test_table_numbers_match_the_store(tiny):
    st, d, _ = tiny
    data = load_report_data(st)
    bests = np.array([r["best_score"] for r in data.ga["ga-cr"]])
    t3 = {row[0]: float(row[1]) for row in read_csv(d / "report" / "tables" / "table3.csv")[1:]}
    assert t3["median"] == np.median(bests) and t3["mean"] == pytest.approx(np.mean(bests))
    assert t3["standard deviation"] == pytest.approx(np.std(bests, ddof=1))
    best_run = min(data.ga["ga-cr"], key=lambda r: r["best_score"])
    t2 = [float(row[1]) for row in read_csv(d / "report" / "tables" / "table2.csv")[1:]]
    assert t2 == pytest.approx([round(v, 4) for v in best_run["best_weights"]])
    # the GA weights evaluated are the best of the runs; the evaluations hold every trial
    assert data.evals["ga-cr"]["weights"] == best_run["best_weights"]
    for label in EVALUATIONS:
        assert data.evals[label]["S"].shape == (TINY["final_trials"],)
    header, *rows = read_csv(d / "report" / "tables" / "comparisons.csv")
    row = dict(zip(header, rows[0]))  # Figure 3: the finding's better side (GA weights) first
    a, b = data.evals["ga-nocr"]["S"], data.evals["intuitive-nocr"]["S"]
    c = compare(a, b, seed=TINY["seed"])
    pr = paired(a, b, seed=TINY["seed"])
    assert row["first (the finding's better)"] == "GA weights, no conflict resolution"
    assert float(row["median S (first)"]) == pytest.approx(np.median(a)) and float(row["median S (second)"]) == pytest.approx(np.median(b))
    assert float(row["Mann-Whitney p"]) == pytest.approx(c["p"], rel=1e-2)
    assert float(row["median paired difference"]) == pytest.approx(np.median(a - b))
    assert float(row["Wilcoxon p (paired)"]) == pytest.approx(pr["p"], rel=1e-2)


def test_evaluations_are_what_the_engine_gives(tiny):
    from rescuebots.engine.api import evaluate
    from rescuebots.scenarios.library import load_suite

    st, _, _ = tiny
    data = load_report_data(st)
    e = data.evals["intuitive-cr"]
    again = evaluate(load_suite("smoke"), e["weights"], conflicts=True, trials=TINY["final_trials"], seed=e["seed"])
    assert np.array_equal(again.suite_scores[0], e["S"])
    assert np.array_equal(again.failures[0], e["failures"])  # each mission's failure cause, stored


def test_the_failure_table_counts_each_stored_cause(tmp_path):
    """The report's failure table counts the causes stored for every mission, and the failed missions
    it counts are those the completion counts leave."""
    from rescuebots.engine.api import FAILURE_CAUSES

    st = Store(tmp_path / "f.db")
    run_reproduce(dict(TINY, final_trials=3, chunk_trials=3), st)
    data = load_report_data(st)
    rows = {r[0]: r for r in read_csv(build_report(st, tmp_path / "rep").parent / "tables" / "failures.csv")[1:]}
    for label, e in data.evals.items():
        f = e["failures"]
        from rescuebots.experiment.report import LABELS

        row = rows[LABELS[label]]
        assert row[1] == "smoke" and int(row[2]) == f.size and int(row[3]) == int((f >= 0).sum())
        assert [int(v) for v in row[4:]] == [int((f == k).sum()) for k in range(len(FAILURE_CAUSES))]
        assert int((f >= 0).sum()) == f.size - int(np.asarray(e["completed"]).sum())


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
    preset.write_text("base: quick\nsuite: paper50\nga_runs: 2\npopulation: 6\nmax_generations: 6\nfinal_trials: 30\nchunk_trials: 10\n")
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
