"""Studies (``rescuebots study``): the cells are the engine's missions on common random numbers,
stored as they finish; bad study files are refused with one line; a study repeats under its seed,
and a killed one resumes to the same report; the team builder and the analyses are sound; each
level is compared with its factor's reference paired (``stats.paired_finding``), Holm-corrected."""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate
from rescuebots.errors import RescueError
from rescuebots.experiment import stats
from rescuebots.formatting import percent
from rescuebots.experiment.study.design import base_suite, build_team, cell_scenarios, cells, run_of
from rescuebots.experiment.study.spec import load_study, shipped
from rescuebots.experiment.study.runner import run_study
from rescuebots.experiment.study.report import build_study_report, load_study_data, usl_fit, wilson
from rescuebots.store import Store
from tests.helpers import check_killed_run_resumes, read_csv

SMALL = """
name: small
base:
  generate: {seed: 5, count: 3, parts: [5, 5]}
  team: {size: 5}
factors:
  team.size: [1, 3, 6]
  communication.loss: [0, 0.3]
trials: 3
chunk_trials: 2
analysis: team-size
"""


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    d = tmp_path_factory.mktemp("study")
    f = d / "small.yaml"
    f.write_text(SMALL)
    st = Store(d / "s.db")
    key = run_study(str(f), st)
    build_study_report(st, d / "report", key)
    return f, st, key, d


def test_every_cell_is_the_engines_evaluate_on_the_same_settings(small):
    f, st, key, _ = small
    settings = load_study(str(f))
    data = load_study_data(st, key)
    base = base_suite(settings)
    assert len(data.cells) == 6 and [c.levels for c in data.cells] == cells(settings)
    for cell in data.cells:
        allocator, w, conflicts = run_of(settings, cell.levels)
        ev = evaluate(cell_scenarios(settings, base, cell.levels), w, trials=3, seed=settings["seed"], conflicts=conflicts, allocator=allocator)
        assert np.array_equal(cell.scores, ev.scores[0]) and np.array_equal(cell.counters, ev.counters[0]), cell.levels
        assert [len(s.robots) for s in cell_scenarios(settings, base, cell.levels)] == [cell.levels["team.size"]] * 3


def test_the_report_has_a_figure_per_factor_the_table_and_the_answer(small):
    *_, d = small
    report = (d / "report" / "report.md").read_text()
    for want in ("## The answer", "optimal number", "## Every cell", "figures/factor_team_size.png", "figures/factor_communication_loss.png",
                 "figures/team_size_speedup.png"):
        assert want in report, want
    rows = read_csv(d / "report" / "tables" / "cells.csv")
    assert rows[0][:2] == ["team.size", "communication.loss"] and len(rows) == 7
    assert (d / "report" / "figures" / "factor_team_size.svg").exists()


def test_each_level_is_compared_with_the_reference_paired_and_holm_corrected(small):
    _, st, key, d = small
    data = load_study_data(st, key)
    report = (d / "report" / "report.md").read_text()
    table = read_csv(d / "report" / "tables" / "comparisons.csv")
    head, body = table[0], table[1:]
    col = {h: i for i, h in enumerate(head)}
    # no series: each factor pooled over the other's levels, each level against the first: 2 sizes + 1 loss
    assert [(r[0], r[2], r[3]) for r in body] == [("team.size", "3", "1"), ("team.size", "6", "1"), ("communication.loss", "0.3", "0")]
    assert "**paired**" in report and "Holm correction over the study's 3 tests" in report
    raw, adjusted = (np.array([float(r[col[k]]) for r in body]) for k in ("signed-rank p across scenarios", "Holm-adjusted p"))
    assert np.all(adjusted >= raw) and np.allclose(adjusted, stats.holm(raw), rtol=1e-2)
    # team.size 6 against 1: the cells at each loss stacked as trials of the same scenarios, in the same order
    a, b = ({k: np.concatenate([getattr(c, k) for c in data.cells if c.levels["team.size"] == n]) for k in ("scores", "steps", "done")}
            for n in (6, 1))
    assert a["scores"].shape == (6, 3)
    want = stats.paired_finding(a, b, names=data.names, seed=data.settings["seed"])
    r = body[1]
    assert r[col["signed-rank p across scenarios"]] == f"{want['scenario_p']:.3g}"
    ci = [i for i, h in enumerate(head) if h == "95% CI (two-level)"][1]  # that of the mean paired difference
    assert r[col["mean paired difference"]] == f"{want['mean_diff']:+,.0f}"
    assert r[ci] == f"[{want['mean_diff_low']:+,.0f}, {want['mean_diff_high']:+,.0f}]"
    assert r[col["missions completed (first / second)"]] == f"{percent(want['completion_a'])} / {percent(want['completion_b'])}"
    assert "Paired against 1 (Holm-corrected" in (d / "report" / "answer.md").read_text()


def test_the_report_command_rebuilds_a_study_from_its_store_byte_for_byte(small, tmp_path):
    f, st, key, d = small
    assert main(["report", "--store", str(st.path), "--out", str(tmp_path / "again")]) == 0
    for p in sorted((d / "report").rglob("*")):
        if p.is_file():
            assert (tmp_path / "again" / p.relative_to(d / "report")).read_bytes() == p.read_bytes(), p.name


def test_a_study_repeats_under_its_seed_and_a_finished_one_only_rebuilds_its_report(small, tmp_path):
    f, st, key, d = small
    st2 = Store(tmp_path / "again.db")
    assert run_study(str(f), st2) == key
    build_study_report(st2, tmp_path / "again", key)
    for t in ("cells.csv", "team_size.csv", "comparisons.csv"):
        assert (tmp_path / "again" / "tables" / t).read_text() == (d / "report" / "tables" / t).read_text()
    n = len(st2.chunks(key, arrays=False))
    assert run_study(str(f), st2) == key and len(st2.chunks(key, arrays=False)) == n


def test_a_study_stopped_mid_way_resumes_to_the_same_report(small, tmp_path):
    f, _, key, d = small
    st = Store(tmp_path / "stopped.db")
    run_study(str(f), st, stop_after=lambda n: n == 5)
    assert len(st.chunks(key, arrays=False)) == 5
    with pytest.raises(Exception, match="not finished"):
        build_study_report(st, tmp_path / "early", key)
    assert not (tmp_path / "early").exists()
    run_study(str(f), st, resume=True)
    build_study_report(st, tmp_path / "resumed", key)
    assert (tmp_path / "resumed" / "tables" / "cells.csv").read_text() == (d / "report" / "tables" / "cells.csv").read_text()
    assert len(st.sessions(key)) == 2


def test_a_killed_study_resumes_to_the_same_report(tmp_path):
    f = tmp_path / "mid.yaml"
    f.write_text(SMALL.replace("trials: 3\nchunk_trials: 2", "trials: 8\nchunk_trials: 1").replace("[5, 5]", "[8, 8]")
                 .replace("count: 3", "count: 12").replace("[1, 3, 6]", "[1, 2, 3, 6]"))
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "study", str(f)]
    check_killed_run_resumes(cmd, tmp_path, "chunks", 5, 8 * 8, ["tables/cells.csv", "tables/team_size.csv", "answer.md"])


BAD = [
    ("factors: {communication.los: [0, 0.1]}", "factors.communication.los", "unknown factor"),
    ("factors: {communication.loss: []}", "factors.communication.loss", "non-empty list"),
    ("factors: {communication.loss: [0, 1.5]}", "factors.communication.loss[1]", "not allowed"),
    ("factors: {protocol.wait_patience: [0]}", "factors.protocol.wait_patience[0]", "not allowed"),
    ("factors: {team.size: [2, 0]}", "factors.team.size[1]", "whole number from 1"),
    ("factors: {team.composition: [{pusher: 0.5, gripper: 0.6}]}", "factors.team.composition[0]", "sum to 1.1"),
    ("factors: {allocator: [immune, magic]}", "factors.allocator[1]", "must be one of"),
    ("factors: {faults.count: [0, 50]}", "factors", "at most the team"),
    ("factors: {communication.loss: [0]}\ntrials: 0", "trials", "whole number"),
    ("factors: {communication.loss: [0]}\nbogus: 1", "bogus", "unknown key"),
]


@pytest.mark.parametrize("body,field,said", BAD, ids=[b[1] for b in BAD])
def test_bad_study_files_are_refused_with_one_line_naming_the_field(tmp_path, capsys, body, field, said):
    f = tmp_path / "s.yaml"
    f.write_text("name: bad\nbase: {suite: smoke}\n" + body + "\n")
    assert main(["study", str(f), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert f"s.yaml: {field}:" in err and said in err, err
    assert not list(tmp_path.glob("r*"))


def test_every_shipped_study_is_valid_and_has_a_quick_version(capsys):
    assert main(["studies"]) == 0
    listed = capsys.readouterr().out
    names = set(shipped())
    assert all(n in listed for n in names)
    for n in ("team-size", "composition", "comm-range", "failures", "patience", "knowledge", "ablation"):
        assert n in names and f"{n}-quick" in names
    for n in names:
        s = load_study(n)
        assert s["question"] and len(cells(s)) >= 2


def test_teams_are_nested_and_follow_the_composition():
    s = base_suite(load_study("team-size-quick"))[0]
    team = {"lead": True, "detection": [6.0, 14.0]}
    comp = {"pusher": 0.5, "gripper": 0.25, "lifter": 0.25}
    big = build_team(s, 0, team, 21, comp, 7)
    for n in (1, 5, 13):
        assert build_team(s, 0, team, n, comp, 7) == big[:n]
    assert big[0]["capacity"] >= max(p.weight for p in s.parts) and {p.capability for p in s.parts} <= set(big[0]["capabilities"])
    kinds = [r["id"].split("-")[0] for r in big[1:]]
    assert kinds.count("pusher") == 10 and kinds.count("gripper") == 5 and kinds.count("lifter") == 5


def test_teams_start_clear_of_the_moving_obstacles():
    # one that starts overlapping a robot is held by it for ever, and can wedge a pushed part
    sites = [s for s in base_suite(load_study("team-size-quick")) if s.dynamic_obstacles]
    assert sites
    team = {"lead": True, "detection": [6.0, 14.0]}
    for k, s in enumerate(sites):
        for r in build_team(s, k, team, 300, {"pusher": 0.5, "gripper": 0.5}, 7):
            for d in s.dynamic_obstacles:
                assert np.hypot(r["position"][0] - d.position[0], r["position"][1] - d.position[1]) >= d.radius + 1.5


def test_the_scalability_law_fit_recovers_its_parameters():
    n = np.array([1, 2, 4, 8, 16, 32, 64, 128], dtype=float)
    sp = n / (1 + 0.05 * (n - 1) + 0.0004 * n * (n - 1))
    fit = usl_fit(n, sp)
    assert fit["sigma"] == pytest.approx(0.05, rel=1e-6) and fit["kappa"] == pytest.approx(0.0004, rel=1e-6)
    assert fit["peak"] == pytest.approx(np.sqrt(0.95 / 0.0004)) and fit["r2"] == pytest.approx(1.0)
    lo, hi = wilson(5, 10)
    assert lo < 0.5 < hi and wilson(10, 10)[1] == pytest.approx(1.0) and wilson(0, 10)[0] == pytest.approx(0.0)


def test_a_real_local_dask_cluster_gives_the_same_cells(small, tmp_path):
    f, st0, key, _ = small
    st = Store(tmp_path / "dask.db")
    assert run_study(str(f), st, dask="local") == key
    a, b = load_study_data(st0, key), load_study_data(st, key)
    for x, y in zip(a.cells, b.cells):
        assert np.array_equal(x.scores, y.scores) and np.array_equal(x.counters, y.counters)
    assert json.dumps(st.experiments("study")[key], sort_keys=True) == json.dumps(st0.experiments("study")[key], sort_keys=True)


@pytest.mark.parametrize("name", ["team-size-quick", "composition-quick", "comm-range-quick", "failures-quick", "patience-quick",
                                  "knowledge-quick", "ablation-quick"])
def test_every_quick_study_runs_from_the_command_line(tmp_path, name):
    assert main(["study", name, "--out", str(tmp_path / "r")]) == 0
    answer = (tmp_path / "r" / "answer.md").read_text()
    assert answer.startswith("- **") and (tmp_path / "r.db").exists()
    s = load_study(name)
    rows = read_csv(tmp_path / "r" / "tables" / "cells.csv")
    assert len(rows) == 1 + len(cells(s))
    want = {"team-size": "Team size", "composition": "Composition", "failures": "Failures"}.get(s["analysis"])
    assert want is None or f"**{want}**" in answer
    table = read_csv(tmp_path / "r" / "tables" / "comparisons.csv")
    col = {h: i for i, h in enumerate(table[0])}
    assert len(table) > 1 and f"over the study's {len(table) - 1} tests" in (tmp_path / "r" / "report.md").read_text()
    assert all(float(r[col["Holm-adjusted p"]]) >= float(r[col["signed-rank p across scenarios"]]) for r in table[1:])
    if s["analysis"] == "failures":  # the time lost per mission is the paired comparison's mean difference over the scenarios
        lost = read_csv(tmp_path / "r" / "tables" / "failures_stop.csv")
        row = next(r for r in table[1:] if r[:2] == ["faults.count", "faults.kind=stop"] and r[2] == lost[-1][0])
        diff = float(row[col["mean paired difference"]].replace(",", ""))
        assert float(lost[-1][4]) == pytest.approx(diff / s["base"]["generate"]["count"], abs=0.6)
        assert lost[-1][6] == row[col["Holm-adjusted p"]]


def test_shares_never_round_to_a_whole_they_are_not():
    """99.5% of missions completed is printed so, never as "100%" (nor 0.04% as "0.0%")."""
    assert [percent(x) for x in (1.0, 0.995, 0.9996, 0.5, 0.0004, 0.0)] == ["100%", "99.5%", "99.96%", "50.0%", "0.04%", "0%"]


def test_a_weights_level_may_change_terms_of_a_named_set():
    """``NAME:TERM=VALUE`` is the set with those terms changed (an ablation); a bad one is refused in one line."""
    from rescuebots.experiment.study.design import study_weights
    from rescuebots.model.weights import load_weights

    w = load_weights("intuitive")
    assert np.array_equal(study_weights("intuitive"), w)
    want = w.copy()
    want[0], want[4] = 0.0, 0.5
    assert np.array_equal(study_weights("intuitive:distance=0,priority=0.5"), want)
    for bad, said in [("intuitive:speed=0", "TERM one of distance"), ("intuitive:distance=x", "must be a number"),
                      ("intuitive:distance=2000", "must lie in"), ("nosuch:distance=0", "unknown weight set")]:
        with pytest.raises(RescueError, match=said):
            study_weights(bad)
    st = load_study("ablation-quick")
    assert run_of(st, {"weights": "intuitive:distance=0"})[1] == [0.0, *w[1:].tolist()]
