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
from rescuebots.experiment.reproduce.robust import STUDY_LABEL, STUDY_SETS, STUDY_TRIALS, reliability, study_weights
from rescuebots.optim.objectives import OBJECTIVES
from rescuebots.optim.nsga2 import dominates
from rescuebots.scenarios.library import load_suite
from rescuebots.store import Store
from tests.helpers import read_csv

TINY = dict(PRESETS["robust-quick"], regime=["extended"], ga_runs=2, population=6, max_generations=3, validation_trials=3, final_trials=4,
            chunk_trials=4, optimizer_runs=1, preset="robust-tiny")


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
    assert len(chunks) == STUDY_SETS and all(c["trials"] == STUDY_TRIALS and c["design"] == "ga-box" for c in chunks)
    # the sets are the GA's own distribution: spread over the box, not huddled round the intuitive weights
    W = np.array([c["weights"] for c in chunks])
    assert np.array_equal(W, study_weights(TINY["seed"])) and W.min() < -0.5 and W.max() > 0.5 and np.abs(W).max() <= 1
    figures = reliability(np.array([c["scores"] for c in chunks]).sum(axis=2))
    for kind in ("reproduce-ga-cr", "reproduce-ga-nocr", "reproduce-opt-cma", "reproduce-opt-random", "reproduce-opt-nsga2"):
        (exp,) = st.experiments(kind).values()
        assert exp["trials"] == figures["chosen"]
    assert set(figures["split_half"]) == set(OBJECTIVES) and list(figures["split_half"]["mean"]) == [1, 2, 4, 8]


def _sets(between: float, noise: float, n: int = 32, trials: int = 24, seed: int = 0, luck: float = 3_000) -> np.ndarray:
    """Suite scores (sets, trials) with true set means of sd ``between``, a common luck per trial of
    sd ``luck`` and each score's own noise of sd ``noise``."""
    rng = np.random.default_rng(seed)
    return 30_000 + rng.normal(0, between, (n, 1)) + rng.normal(0, luck, (1, trials)) + rng.normal(0, noise, (n, trials))


def test_the_rule_takes_the_first_budget_that_is_reliable_enough():
    assert reliability(_sets(1_000, 100))["chosen"] == 1  # weights matter, trials barely
    noisy = reliability(_sets(0, 1_000))  # trials matter, weights not at all
    assert noisy["chosen"] == 8 and not noisy["reached"]
    # in between, with reliability b / (b + n / T): 400^2 / (400^2 + 800^2 / T) is 0.2 at 1, 0.5 at 4
    mid = reliability(_sets(400, 800, n=400, trials=48, seed=3))
    assert mid["split_half"]["mean"][1] == pytest.approx(0.2, abs=0.08) and mid["split_half"]["mean"][8] == pytest.approx(2 / 3, abs=0.08)
    assert mid["components"]["reliability_4"] == pytest.approx(0.5, abs=0.08)


def test_the_common_luck_of_a_trial_is_not_noise_and_nothing_is_clipped():
    """The earlier study clipped the sets' variance at zero and counted a trial's common luck as
    noise: with common random numbers every set shares it, so it cannot reorder them."""
    S = _sets(300, 50, seed=1)  # the common luck (sd 3,000) dwarfs the sets' differences
    f = reliability(S)
    assert f["split_half"]["mean"][1] > 0.9 and f["components"]["reliability_1"] > 0.9
    assert f["within"] > 30 * f["components"]["between"]  # the spread over trials, luck and all, is no guide
    # sets that do not differ: the estimate of their variance falls either side of zero, and is kept so
    assert any(flat["components"]["between"] < 0 for flat in (reliability(_sets(0, 500, seed=k)) for k in range(8)))


def test_a_robust_objective_shrugs_off_the_penalty_that_the_mean_carries():
    """A failed mission adds its penalty to one trial's S: the mean carries it, the median does not,
    so where failures strike at random the median tells sets apart at fewer trials (without a
    trial's common luck: the median of different sets comes from different trials, so common
    random numbers help it less than the mean)."""
    rng = np.random.default_rng(4)
    S = _sets(600, 300, seed=4, luck=0)
    S = S + 50_000 * (rng.random(S.shape) < 0.15)
    f = reliability(S)
    assert f["split_half"]["median"][8] > 0.8 > 0.3 > f["split_half"]["mean"][8]
    assert set(f["split_half"]) == set(OBJECTIVES)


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
             "obj.yaml": ("base: robust-quick\nobjective: mode\n", "objective"),
             "design.yaml": ("base: robust-quick\nstudy_design: wide\n", "study_design"),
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


def test_the_report_states_the_optimisers_over_runs_that_its_store_holds(tmp_path):
    """A comparison of optimisers on the same suites and regime, in the same store, is what the
    reproduction's report cites for "does any optimiser beat the intuitive weights": with the run
    as the unit. Without one, the report says how to add it."""
    from rescuebots.experiment.optimizers.report import load_optimizers_data, optimizer_rows, run_outcomes
    from rescuebots.experiment.optimizers.runner import run_optimizers
    from rescuebots.experiment.optimizers.spec import PRESETS as OPT_PRESETS

    st = Store(tmp_path / "s.db")
    small = dict(TINY, ga_runs=1, optimizer_runs=0, max_generations=2)
    key = run_reproduce(dict(small), st)
    before = build_report(st, tmp_path / "before").read_text()
    assert "this store holds no comparison of optimisers on these suites" in before
    other = dict(OPT_PRESETS["optimizers-quick"], optimizers=["ga", "random"], runs=2, test_suites=["test50"], preset="tiny")
    wrong = run_optimizers(dict(other, test_suites=["small"]), st)  # other held-out suites: not this reproduction's
    assert build_report(st, tmp_path / "still").read_text().count("holds no comparison") == 1
    okey = run_optimizers(dict(other), st)
    assert okey != wrong
    text = build_report(st, tmp_path / "after", key).read_text()
    assert "holds no comparison" not in text and f"comparison `{okey}`" in text and "## Optimisers compared over runs" in text
    od = load_optimizers_data(st, okey)
    rows = optimizer_rows(od, run_outcomes(od, "test"), "test")
    table = read_csv(tmp_path / "after" / "tables" / "over_runs_extended_test.csv")
    assert [r[0] for r in table[1:]] == ["ga", "random"] and [r[3] for r in table[1:]] == [r["call"] for r in rows]
    st.close()
