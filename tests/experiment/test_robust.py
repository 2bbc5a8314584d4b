"""The robust edition end to end on a small preset: the trials study, the held-out suite that no
optimiser touches (checked through the store), the optimisers at equal budget, NSGA-II's front,
and the report's robust sections."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import pack, suite_hash
from rescuebots.experiment.reproduce.report import build_report, load_report_data
from rescuebots.experiment.reproduce.spec import PRESETS, evaluation_plan
from rescuebots.experiment.reproduce.runner import run_reproduce
from rescuebots.experiment.reproduce.robust import STUDY_LABEL, STUDY_SETS, reliability
from rescuebots.optim.nsga2 import dominates
from rescuebots.scenarios.library import load_suite
from rescuebots.store import Store
from tests.helpers import read_csv

TINY = dict(PRESETS["robust-quick"], ga_runs=2, population=6, max_generations=3, validation_trials=3, final_trials=4, chunk_trials=4,
            preset="robust-tiny")


@pytest.fixture(scope="module")
def robust(tmp_path_factory):
    d = tmp_path_factory.mktemp("robust")
    st = Store(d / "s.db")
    key = run_reproduce(dict(TINY), st)
    path = build_report(st, d / "report")
    yield st, d, key, path
    st.close()


def test_no_optimiser_ever_touches_the_test_suite(robust):
    st, _, key, _ = robust
    train, test = suite_hash(load_suite("smoke").scenarios), suite_hash(load_suite("test50").scenarios)
    assert train != test and st.experiments("reproduce")[key]["test_suite_hashes"] == [test]
    # every optimiser run of the store belongs to an experiment on the training suite ...
    runs = st.runs()
    assert len(runs) == 2 * TINY["ga_runs"] + 3 * TINY["optimizer_runs"]
    for r in runs:
        assert r["settings"]["suite_hash"] == train and r["settings"]["suite"] == "smoke"
    # ... every weight set it scored (and every validation) is a row of one of those runs ...
    ids = {r["id"] for r in runs}
    for table in ("individuals", "validations", "generations"):
        assert {i for (i,) in st.db.execute(f"SELECT DISTINCT run_id FROM {table}")} <= ids  # noqa: S608
    # ... and the scores stored are the training suite's: an individual scored again on smoke
    # gives its stored trial scores, on test50 it would not
    rid, gen, w, ts = st.db.execute("SELECT run_id, gen, weights, trial_scores FROM individuals ORDER BY run_id DESC, gen DESC LIMIT 1").fetchone()
    run = st.get_run(rid)
    T = run["settings"]["trials"]
    again = evaluate_packed(pack(list(load_suite("smoke").scenarios)), json.loads(w), trials=T, seed=run["seed"],
                            conflicts=True, trial_offset=gen * T).suite_scores[0]
    assert again.tolist() == json.loads(ts)
    # the test suite is scored only in the final evaluations, each weight set on both suites
    labels = [lab for (lab,) in st.db.execute("SELECT DISTINCT part FROM chunks WHERE experiment=?", (key,))]
    plan = evaluation_plan(TINY)
    tested = sorted(lab for lab in labels if "/test-" in lab)
    assert tested == sorted(lab.replace("/train/", "/test-1/") for lab, _, _, which, _ in plan if which == "train")
    assert sorted(lab for lab in labels if "/test-" not in lab) == sorted(
        [lab for lab, _, _, which, _ in plan if which == "train"] + [f"extended/{STUDY_LABEL}"])


def test_the_trials_study_chooses_the_trials_the_ga_uses(robust):
    st, _, key, _ = robust
    chunks = st.chunks(key, f"extended/{STUDY_LABEL}")
    assert len(chunks) == STUDY_SETS
    figures = reliability(np.array([c["scores"] for c in chunks]).sum(axis=2))
    for kind in ("reproduce-ga-cr", "reproduce-ga-nocr", "reproduce-opt-cma", "reproduce-opt-random", "reproduce-opt-nsga2"):
        (exp,) = st.experiments(kind).values()
        assert exp["trials"] == figures["chosen"]
    # the rule: reliability grows with T, and the chosen T is the first to reach the target (or the largest)
    rel = figures["reliability"]
    assert all(rel[a] <= rel[b] for a, b in zip(list(rel), list(rel)[1:]))
    S = np.vstack([np.full(16, 1000.0) + 10 * i + np.tile([0.0, 1.0], 8) for i in range(24)])  # weights matter, trials barely
    assert reliability(S)["chosen"] == 1
    noisy = np.random.default_rng(0).normal(1000, 50, (24, 16))  # trials matter, weights not at all
    assert reliability(noisy)["chosen"] == 8 and not reliability(noisy)["reached"]


def test_the_optimisers_get_the_same_budget_and_validation_batch(robust):
    st, _, _, _ = robust
    budgets, vseeds = set(), set()
    for kind in ("reproduce-ga-cr", "reproduce-opt-cma", "reproduce-opt-random", "reproduce-opt-nsga2"):
        (exp,) = st.experiments(kind).values()
        budgets.add((exp["population"], exp["trials"], exp["max_generations"], exp["validation_trials"], exp["rel_tol"]))
        vseeds.add(exp["validation_seed"])
        for r in st.runs(next(iter(st.experiments(kind)))):
            assert r["generations"] == TINY["max_generations"]  # a fixed budget: no early stop
            vals = st.validations(r["id"])
            assert len(vals) == r["generations"] and r["best_score"] == min(v["score"] for v in vals)
    assert len(budgets) == 1 and len(vseeds) == 1


def test_the_report_shows_the_robust_sections(robust):
    st, d, _, path = robust
    text = path.read_text()
    for heading in ("A smoke test, not a result", "What holds", "trials study", "Training and held-out suites", "Other optimisers",
                    "Pareto front", "Why missions failed"):
        assert heading in text, heading
    header = read_csv(d / "report" / "tables" / "paper_vs_run.csv")[0]
    assert header[-2:] == ["on smoke", "on test50 (held out)"] and "regime" in header
    assert text.index("**Regime:** extended") < text.index("## What holds")
    gap = read_csv(d / "report" / "tables" / "train_test_gap.csv")
    assert len(gap) == 1 + 5  # the GA's two weight sets and the three optimisers' winners, against the intuitive ones
    opt = {row[1]: row for row in read_csv(d / "report" / "tables" / "optimizers.csv")[1:]}
    assert set(opt) == {"GA (robust)", "CMA-ES", "random search", "NSGA-II"} and len({row[3] for row in opt.values()}) == 1
    # the front in the table is non-dominated
    front = read_csv(d / "report" / "tables" / "pareto_front.csv")[1:]
    F = np.array([[float(r[1]), float(r[2])] for r in front])
    assert len(F) >= 1 and not any(dominates(F[i], F[j]) for i in range(len(F)) for j in range(len(F)) if i != j)
    for f in ("fig2", "fig3", "optimizers", "pareto"):
        assert (d / "report" / "figures" / f"extended_{f}.png").stat().st_size > 0
    data = load_report_data(st)
    assert data.validated and data.held_out == ["test-1"] and data.optimizers == ["cma", "random", "nsga2"]


def test_bad_robust_settings_are_refused_in_one_line(tmp_path, capsys):
    cases = {"same.yaml": ("base: robust-quick\ntest_suite: smoke\n", "test_suite"),
             "obj.yaml": ("base: robust-quick\nobjective: median\n", "objective"),
             "val.yaml": ("base: robust-quick\nvalidation_trials: -1\n", "validation_trials"),
             "unknown.yaml": ("base: robust-quick\ntest_suite: nowhere50\n", "test_suite")}
    for name, (body, field) in cases.items():
        (tmp_path / name).write_text(body)
        assert main(["reproduce", "--preset", str(tmp_path / name), "--out", str(tmp_path / "r")]) == 2
        err = capsys.readouterr().err.strip()
        assert field in err and len(err.splitlines()) == 1 and "Traceback" not in err, err
        assert not (tmp_path / "r").exists()


def test_no_optimiser_may_train_on_the_held_out_suite(tmp_path, capsys):
    db = tmp_path / "t.db"
    assert main(["optimize", "--suite", "test50", "--store", str(db), "--max-generations", "1"]) == 2
    err = capsys.readouterr().err
    assert "held-out" in err and "--suite" in err and len(err.strip().splitlines()) == 1
    assert not db.exists()  # refused before the store was touched
    # the driver refuses it too, whatever calls it
    from rescuebots.optim.loop import optimize

    settings = {"suite": "test50", "suite_hash": suite_hash(load_suite("test50").scenarios), "optimizer": "random", "runs": 1,
                "population": 2, "max_generations": 1, "trials": 1, "rel_tol": 0.0, "window": 3, "seed": 0, "conflicts": True}
    with pytest.raises(Exception, match="held-out"):
        optimize(settings, Store(tmp_path / "u.db"), lambda *a, **k: None)


def test_the_robust_edition_on_a_real_local_dask_cluster_gives_the_local_numbers(tmp_path):
    """The study, the validations and the final evaluations split single weight sets' trials across
    the workers; the numbers must not move."""
    small = dict(TINY, ga_runs=1, optimizer_runs=1, max_generations=2)
    local = Store(tmp_path / "local.db")
    remote = Store(tmp_path / "dask.db")
    k1 = run_reproduce(dict(small), local)
    k2 = run_reproduce(dict(small), remote, dask="local")
    assert k1 == k2
    q = "SELECT part, chunk, run, missions FROM chunks ORDER BY part, chunk"
    assert local.db.execute(q).fetchall() == remote.db.execute(q).fetchall()
    q = "SELECT gen, weights, score, trial_scores FROM validations ORDER BY run_id, gen"
    assert local.db.execute(q).fetchall() == remote.db.execute(q).fetchall()
    assert [r["best_weights"] for r in local.runs()] == [r["best_weights"] for r in remote.runs()]
    local.close()
    remote.close()
