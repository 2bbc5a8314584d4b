"""The comparison of allocation policies end to end on a small preset: the report's files and
numbers against the store and the engine (its paired, Holm-corrected comparisons against
``stats.paired_finding`` on the stored missions), repeatability under the seed, a killed run
resumed to the same report, a real local Dask cluster, and bad presets refused."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate
from rescuebots.experiment import stats
from rescuebots.experiment.compare.spec import ARMS, REFERENCE, Condition, condition_suite, conditions
from rescuebots.experiment.compare.runner import run_compare
from rescuebots.experiment.compare.report import build_compare_report, load_compare_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite
from rescuebots.store import Store
from tests.helpers import check_killed_run_resumes, read_csv as rows

TINY = {"suite": "smoke", "trials": 4, "chunk_trials": 2, "seed": 11, "losses": [0.0, 0.3], "ranges": [None, 25.0],
        "arms": list(ARMS), "ga_weights": "paper-ga", "preset": "tiny"}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("compare")
    st = Store(d / "s.db")
    key = run_compare(dict(TINY), st)
    path = build_compare_report(st, d / "report", key)
    return st, d, path, key


def test_every_table_and_figure_is_written_and_the_oracle_is_marked_an_upper_bound(tiny):
    st, d, path, _ = tiny
    text = path.read_text()
    for t in ("results", "comparisons", "speed", "arms"):
        assert len(rows(d / "report" / "tables" / f"{t}.csv")) >= 2
    for f in ("score_vs_loss", "messages_vs_score", "differences"):
        assert (d / "report" / "figures" / f"{f}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"figures/{f}.png" in text
    for heading in ("Who wins where", "Results", f"Against {REFERENCE}, paired", "Speed"):
        assert heading in text
    assert "Mann-Whitney" not in text and "Cliff" not in text
    results = rows(d / "report" / "tables" / "results.csv")
    oracle = [r for r in results[1:] if r[1].startswith("oracle")]
    assert oracle and all(r[1] == "oracle (full information)" for r in oracle)
    assert len(results) - 1 == len(ARMS) * 4  # every arm under every condition


def test_every_mission_is_measured_against_its_best_bound(tiny):
    """tables/bound-missions.csv: per condition, arm and scenario the bound (the exact relaxation on
    these small scenarios) and the median steps, never below it."""
    from rescuebots.scenarios.relaxation import best_bounds

    st, d, path, _ = tiny
    table = rows(d / "report" / "tables" / "bound-missions.csv")
    col = {h: i for i, h in enumerate(table[0])}
    smoke = load_suite("smoke").scenarios
    bound, exact = best_bounds(smoke)
    assert exact.all()
    by_name = dict(zip([s.name for s in smoke], bound))
    assert len(table) - 1 == 4 * len(ARMS) * len(smoke)  # conditions x arms x scenarios
    for r in table[1:]:
        assert int(r[col["bound"]]) == by_name[r[col["scenario"]]] and r[col["bound from"]] == "relaxation"
        if r[col["median steps (completed)"]]:
            assert float(r[col["median steps (completed)"]]) >= int(r[col["bound"]])
    assert "solved exactly by MILP" in path.read_text()


def test_every_trials_missions_are_shipped_as_a_table(tiny):
    import csv
    import gzip

    st, d, path, key = tiny
    data = load_compare_data(st, key)
    raw = (d / "report" / "tables" / "missions.csv.gz").read_bytes()
    with gzip.open(d / "report" / "tables" / "missions.csv.gz", "rt") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 4 * len(ARMS) * TINY["trials"] * len(data.names)
    for r in table[:: 7]:
        m = data.missions[(r["arm"], r["condition"])]
        i, t = data.names.index(r["scenario"]), int(r["trial"])
        assert [int(r[k]) for k in ("score", "steps", "completed", "messages")] == [
            int(m[k][t, i]) for k in ("scores", "steps", "done", "messages")]
    assert "tables/missions.csv.gz" in path.read_text()
    build_compare_report(st, d / "again", key)  # the same store gives the same bytes
    assert (d / "again" / "tables" / "missions.csv.gz").read_bytes() == raw


def test_each_arm_is_compared_with_the_reference_paired_and_holm_corrected(tiny):
    st, d, path, key = tiny
    data = load_compare_data(st, key)
    table = rows(d / "report" / "tables" / "comparisons.csv")
    head, body = table[0], table[1:]
    col = {h: i for i, h in enumerate(head)}
    assert len(body) == (len(ARMS) - 1) * 4  # every other arm under every condition: the Holm family
    text = path.read_text()
    assert "**paired**" in text and f"Holm correction over the report's {len(body)} tests" in text
    raw, adjusted = (np.array([float(r[col[k]]) for r in body]) for k in ("signed-rank p across scenarios", "Holm-adjusted p"))
    assert np.all(adjusted >= raw) and np.allclose(adjusted, stats.holm(raw), rtol=1e-2)
    for r in body:
        label, arm = r[0], r[1].removesuffix(" (full information)")
        a, b = ({k: data.missions[(x, label)][k] for k in ("scores", "steps", "done")} for x in (arm, REFERENCE))
        want = stats.paired_finding(a, b, names=data.names, seed=TINY["seed"])
        assert r[col["signed-rank p across scenarios"]] == f"{want['scenario_p']:.3g}", (label, arm)
        assert r[col["signed-rank p across trials (for comparison)"]] == f"{want['trial_p']:.3g}", (label, arm)
        ci = [i for i, h in enumerate(head) if h == "95% CI (two-level)"][1]  # that of the mean paired difference
        assert r[ci] == f"[{want['mean_diff_low']:+,.0f}, {want['mean_diff_high']:+,.0f}]", (label, arm)
        assert r[col["mean paired difference"]] == f"{want['mean_diff']:+,.0f}"
        assert r[col["McNemar p"]] == f"{want['mcnemar_p']:.3g}"
        assert r[col["call"]] in ("first better", "second better", "no difference")
    # the smoke suite's 4 scenarios: the test across scenarios cannot reach 0.05, and the report says so
    assert "cannot give p below 0.125" in text and all(r[col["call"]] == "no difference" for r in body)


def test_the_stored_missions_are_the_engines_on_common_random_numbers(tiny):
    st, _, _, key = tiny
    data = load_compare_data(st, key)
    suite = load_suite("smoke")
    cond = Condition(0.3, 25.0)
    for arm, (alloc, _, _) in ARMS.items():
        w = load_weights("paper-ga" if arm == "immune-ga" else "intuitive")
        ev = evaluate(condition_suite(suite, cond), w, trials=4, seed=11, allocator=alloc)
        assert np.array_equal(data.missions[(arm, cond.label)]["scores"], ev.scores[0]), arm
    # one seed and the same trials under every condition: loss changes the outcome, never the luck
    a = data.missions[("oracle", Condition(0.0, None).label)]["scores"]
    b = data.missions[("oracle", Condition(0.3, None).label)]["scores"]
    assert np.array_equal(a, b)  # the oracle sends nothing: loss cannot touch it
    assert data.missions[("immune-intuitive", Condition(0.3, None).label)]["messages"].sum() > 0


def test_the_comparison_repeats_under_its_seed(tiny, tmp_path):
    _, d, _, _ = tiny
    st = Store(tmp_path / "again.db")
    key = run_compare(dict(TINY), st)
    build_compare_report(st, tmp_path / "report", key)
    assert (tmp_path / "report" / "tables" / "results.csv").read_text() == (d / "report" / "tables" / "results.csv").read_text()


def test_running_a_finished_comparison_again_only_rebuilds_its_report(tiny):
    st, _, _, key = tiny
    before = st.db.execute("SELECT COUNT(*) FROM chunks").fetchone()[0]
    assert run_compare(dict(TINY), st) == key
    assert st.db.execute("SELECT COUNT(*) FROM chunks").fetchone()[0] == before == len(ARMS) * 4 * 2


def test_bad_presets_are_refused_before_anything_is_written(tmp_path, capsys):
    assert main(["compare", "--preset", "huge", "--out", str(tmp_path / "r")]) == 2
    assert "unknown preset" in capsys.readouterr().err
    f = tmp_path / "p.yaml"
    for text, said in (("losses: [0, 1.5]\n", "losses: must be a list of loss probabilities"),
                       ("ranges: [-3]\n", "ranges: must be a list of ranges"),
                       ("arms: [greedy, auction]\n", "arms: must include immune-intuitive"),
                       ("arms: [immune-intuitive, hungarian]\n", "arms: must be a list of arms"),
                       ("trials: 0\n", "trials: must be a whole number"),
                       ("ga_weights: nosuch\n", "ga_weights"),
                       ("policy: cbba\n", "policy: unknown key")):
        f.write_text(text)
        assert main(["compare", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
        err = capsys.readouterr().err
        assert said in err and "p.yaml" in err and "Traceback" not in err, err
    assert not list(tmp_path.glob("r*"))


def test_a_killed_comparison_resumes_to_the_same_report(tmp_path):
    preset = tmp_path / "mid.yaml"
    preset.write_text("base: compare-quick\nsuite: paper50\ntrials: 6\nchunk_trials: 2\nlosses: [0, 0.1]\nranges: [null]\n")
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "compare", "--preset", str(preset)]
    check_killed_run_resumes(cmd, tmp_path, "chunks", 7, 6 * 2 * 3, ["tables/results.csv"])


def test_a_real_local_dask_cluster_gives_the_same_comparison(tiny, tmp_path):
    st0, _, _, key0 = tiny
    small = dict(TINY, arms=["immune-intuitive", "cbba", "oracle"], losses=[0.3], ranges=[25.0])
    st = Store(tmp_path / "dask.db")
    key = run_compare(small, st, dask="local")
    got = load_compare_data(st, key)
    want = load_compare_data(st0, key0)
    label = Condition(0.3, 25.0).label
    for arm in small["arms"]:
        for k in ("scores", "steps", "messages", "bytes"):
            assert np.array_equal(got.missions[(arm, label)][k], want.missions[(arm, label)][k]), (arm, k)
    assert [c.label for c in conditions(small)] == [label]
