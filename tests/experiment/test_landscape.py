"""The weights' landscape end to end on a small preset: its directions (unit, even, repeatable),
the choice the confirmation makes (the map's best on the training suite alone), the slice's chart,
the variance components against known ones, the report's calls against the stored missions, a
killed run resumed to the same report, a real local Dask cluster, and bad presets refused."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import evaluate_packed
from rescuebots.engine.pack import pack
from rescuebots.experiment import stats
from rescuebots.experiment.landscape import design
from rescuebots.experiment.landscape.report import against_reference, build_landscape_report, load_landscape_data
from rescuebots.experiment.landscape.runner import PARTS, is_finished, mean_S, n_sets, part_arrays, run_landscape
from rescuebots.experiment.landscape.spec import PRESETS, landscape_settings
from rescuebots.model.weights import cosine, direction
from rescuebots.scenarios.regimes import get_regime
from rescuebots.store import Store
from tests.helpers import check_killed_run_resumes, read_csv as rows

TINY = dict(PRESETS["landscape-quick"], directions=12, chunk_directions=5, preset="tiny")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("landscape")
    st = Store(d / "s.db")
    key = run_landscape(dict(TINY), st)
    path = build_landscape_report(st, d / "report", key)
    return st, d, path, key


def test_the_directions_are_unit_even_and_the_same_under_the_seed():
    D = design.directions(1024, 5)
    assert D.shape == (1024, 7)
    assert np.allclose(np.linalg.norm(D, axis=1), 1.0)
    assert np.array_equal(design.directions(1024, 5), D)
    assert np.array_equal(design.directions(64, 5), D[:64])  # the first m of n are the directions of m
    assert not np.allclose(design.directions(64, 6), D[:64])
    # uniform on the sphere: each coordinate's mean 0 and mean square 1/7, closer than random points get
    assert np.abs(D.mean(axis=0)).max() < 0.01
    assert np.abs((D**2).mean(axis=0) - 1 / 7).max() < 0.01
    rnd = direction(np.random.default_rng(0).normal(size=(1024, 7)))
    assert np.abs(D.mean(axis=0)).max() < np.abs(rnd.mean(axis=0)).max()


def test_a_weight_set_and_its_direction_make_the_same_missions():
    from rescuebots.scenarios.library import load_suite

    W = design.reference_weights()
    for regime in ("paper", "extended"):
        p = pack(get_regime(regime).apply_all(load_suite("smoke").scenarios))
        a = evaluate_packed(p, W, conflicts=True, trials=2, seed=3, trial_offset=0)
        b = evaluate_packed(p, direction(W), conflicts=True, trials=2, seed=3, trial_offset=0)
        assert np.array_equal(a.scores, b.scores) and np.array_equal(a.counters, b.counters), regime
    assert cosine(W[0], 3 * W[0]) == pytest.approx(1.0)
    assert cosine(W[0], -W[0]) == pytest.approx(-1.0)
    with pytest.raises(ValueError, match="no direction"):
        direction(np.zeros(7))


def test_the_slice_axes_are_orthonormal_and_fall_back_when_undefined():
    D = design.directions(64, 1)
    b = D[0]
    for ref, spread in ((design.reference_weights()[0], D[1:20]), (3 * b, D[1:20]), (design.reference_weights()[0], np.tile(b, (5, 1)))):
        e1, e2 = design.slice_axes(b, ref, spread)
        M = np.vstack([b, e1, e2])
        assert np.allclose(M @ M.T, np.eye(3), atol=1e-9)
    W, xy = design.slice_grid(b, e1, e2, 5)
    assert W.shape == (25, 7) and np.allclose(np.linalg.norm(W, axis=1), 1)
    assert np.allclose(W[12], b) and tuple(xy[12]) == (0.0, 0.0)
    for i in (0, 7, 24):  # each grid point lies where the chart says
        assert np.allclose(design.chart(W[i], b, e1, e2), xy[i])
    assert design.chart(-b, b, e1, e2) is None


def test_the_best_directions_are_the_lowest_scores_ties_by_index():
    assert design.best_directions(np.array([5.0, 1.0, 3.0, 1.0, 0.5]), 3).tolist() == [4, 1, 3]


def test_the_variance_components_recover_known_ones_unclipped():
    rng = np.random.default_rng(2)
    true = rng.normal(0, 200, 400)
    luck = rng.normal(0, 3000, 16)
    S = 20000 + true[:, None] + luck[None, :] + rng.normal(0, 500, (400, 16))
    vc = stats.variance_components(S)
    assert vc["between"] == pytest.approx(200**2, rel=0.25)
    assert vc["resid"] == pytest.approx(500**2, rel=0.05)
    assert vc["reliability_8"] == pytest.approx(200**2 / (200**2 + 500**2 / 8), rel=0.15)
    flat = 20000 + luck[None, :] + rng.normal(0, 500, (400, 16))  # no set differs from another
    assert stats.variance_components(flat)["between"] < 200**2 / 10
    negative = [stats.variance_components(20000 + rng.normal(0, 500, (30, 4)))["between"] for _ in range(40)]
    assert min(negative) < 0  # not clipped: about half such estimates are below 0


def test_a_directed_call_is_mixed_when_the_mean_and_the_scenarios_disagree():
    lower = {"mean_diff_low": -900.0, "mean_diff_high": -100.0}
    assert stats.call(lower | {"scenario_rank_biserial": -0.4}, 0.001, directed=True) == "a better"
    assert stats.call(lower | {"scenario_rank_biserial": 0.4}, 0.001, directed=True) == "mixed"
    assert stats.call(lower | {"scenario_rank_biserial": 0.4}, 0.001) == "a better"  # the rule of the earlier reports
    higher = {"mean_diff_low": 100.0, "mean_diff_high": 900.0, "scenario_rank_biserial": -0.2}
    assert stats.call(higher, 0.001, directed=True) == "mixed"
    assert stats.call(higher, 0.2, directed=True) == "no difference"


def test_the_crossed_interval_carries_the_shared_references_luck():
    rng = np.random.default_rng(8)
    units = rng.normal(0, 5, (10, 1, 1))  # each run's own offset
    shared = rng.normal(0, 400, (1, 4, 60))  # the reference's luck, common to every run
    d = units + shared + rng.normal(0, 100, (10, 4, 60))
    est, lo, hi = stats.crossed_bootstrap(d, seed=1)
    means = d.mean(axis=1).sum(axis=1)
    assert est == pytest.approx(means.mean())
    t = stats.tost(means, 1.0)  # the t interval over runs alone (90%)
    assert (hi - lo) > 3 * (t["high"] - t["low"])  # the runs alone leave the shared luck out
    assert stats.crossed_bootstrap(d, seed=1) == (est, lo, hi)
    w = (rng.random(d.shape) > 0.2).astype(float)
    est_w, lo_w, hi_w = stats.crossed_bootstrap(d, seed=2, weight=w)
    assert est_w == pytest.approx(np.mean([(d[i] * w[i]).sum() / w[i].sum() for i in range(10)])) and lo_w < est_w < hi_w


def test_benjamini_hochberg_matches_its_definition():
    p = np.array([0.01, 0.04, 0.03, 0.2, np.nan])
    got = stats.benjamini_hochberg(p)
    assert np.isnan(got[4])
    order = np.argsort(p[:4])
    ranked = np.minimum.accumulate((p[:4][order] * 4 / np.arange(1, 5))[::-1])[::-1]
    assert np.allclose(got[:4][order], ranked)


def test_every_stage_is_stored_in_full_and_the_confirmation_chooses_on_the_training_suite_alone(tiny):
    st, _, _, key = tiny
    settings = st.experiments("landscape")[key]
    assert is_finished(st, key, settings)
    k = len(design.REFERENCES)
    m, _ = part_arrays(st, key, "map/train")
    assert m["scores"].shape == (k + TINY["directions"], TINY["trials"], 4)
    _, chunks = part_arrays(st, key, "confirm/train")
    assert chunks[0]["chosen"] == design.best_directions(mean_S(m)[k:], TINY["confirm"]).tolist()
    # the stored missions are the engine's, the references exactly the paper's sets, on common random numbers
    _, train, test = landscape_settings(dict(TINY))
    W = np.vstack([design.reference_weights(), design.directions(TINY["directions"], TINY["seed"])])
    ev = evaluate_packed(pack(get_regime("extended").apply_all(test)), W[:6], conflicts=True, trials=TINY["test_trials"],
                         seed=TINY["seed"], trial_offset=0)
    t, _ = part_arrays(st, key, "map/test")
    assert np.array_equal(t["scores"][:6], ev.scores)
    c, _ = part_arrays(st, key, "confirm/test")  # fresh trials: those after the map's
    ev2 = evaluate_packed(pack(get_regime("extended").apply_all(test)), W[:1], conflicts=True, trials=TINY["confirm_test_trials"],
                          seed=TINY["seed"], trial_offset=TINY["test_trials"])
    assert np.array_equal(c["scores"][:1], ev2.scores)
    for part, stage, _ in PARTS:
        assert part_arrays(st, key, part)[0]["scores"].shape[0] == n_sets(settings, stage)


def test_the_reports_calls_are_the_paired_holm_corrected_ones(tiny):
    st, d, path, key = tiny
    data = load_landscape_data(st, key)
    got = against_reference(data, "map/train")
    header, *table = rows(d / "report" / "tables" / "map.csv")
    assert len(table) == n_sets(data.settings, "map")
    call = header.index("train: call")
    ref = data.evaluation("map/train", 0)
    raw = []
    for i in range(1, len(got)):
        dd = data.evaluation("map/train", i)["scores"] - ref["scores"]
        raw.append(stats.signed_rank(stats.scenario_effects(dd))["p"])
        b = stats.two_level_bootstrap(dd, seed=data.settings["seed"])
        assert got[i]["mean_diff"] == pytest.approx(b["mean"]) and got[i]["low"] == pytest.approx(b["mean_low"])
    k = len(design.REFERENCES)  # the paper's other sets are a family, the directions another
    assert np.allclose([g["p_holm"] for g in got[1:]], np.concatenate([stats.holm(raw[: k - 1]), stats.holm(raw[k - 1 :])]))
    for g, line in zip(got, table):
        assert line[call] == g["call"]
        if g["call"] == "better":
            assert g["high"] < 0 and g["p_holm"] < 0.05 and g["lean"] < 0
        if g["call"] == "mixed":
            assert g["p_holm"] < 0.05 and (g["high"] < 0) == (g["lean"] > 0)
    text = path.read_text()
    assert "Regime **extended**" in text
    assert f"of {TINY['directions']} directions" in text
    for f in ("cosines", "transfer", "slice"):
        assert (d / "report" / "figures" / f"{f}.png").exists()


def test_the_report_rebuilds_from_the_store_alone(tiny, tmp_path, capsys):
    st, d, _, _ = tiny
    assert main(["report", "--store", str(st.path), "--out", str(tmp_path / "again")]) == 0
    for f in ("report.md", "tables/map.csv", "tables/confirmation.csv", "tables/slice.csv"):
        assert (tmp_path / "again" / f).read_text() == (d / "report" / f).read_text(), f


def test_bad_presets_are_refused_before_anything_is_written(tmp_path, capsys):
    assert main(["landscape", "--preset", "huge", "--out", str(tmp_path / "r")]) == 2
    assert "unknown preset" in capsys.readouterr().err
    f = tmp_path / "p.yaml"
    for text, said in (("confirm: 20\n", "confirm: must be at most the map's 16 directions"),
                       ("suite: test50\n", "suite: test50 is a held-out suite"),
                       ("test_suites: [smoke]\n", "test_suites: smoke is the training suite itself"),
                       ("test_suites: [small, small]\n", "test_suites: small is named twice"),
                       ("test_suites: []\n", "test_suites: must be a list of suites"),
                       ("directions: 1\n", "directions: must be a whole number from 2"),
                       ("slice_trials: 3\n", "slice_trials: must be at most the map's 2 trials"),
                       ("regime: both\n", "regime: "),
                       ("weights: intuitive\n", "weights: unknown key")):
        f.write_text(text)
        assert main(["landscape", "--preset", str(f), "--out", str(tmp_path / "r")]) == 2
        err = capsys.readouterr().err
        assert said in err and "p.yaml" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert not list(tmp_path.glob("r*"))


def test_a_killed_landscape_resumes_to_the_same_report(tmp_path):
    preset = tmp_path / "mid.yaml"
    preset.write_text("base: landscape-quick\nsuite: paper50\ndirections: 16\nchunk_directions: 2\ntrials: 1\nslice_trials: 1\n")
    cmd = [sys.executable, "-m", "rescuebots.cli.main", "landscape", "--preset", str(preset)]
    check_killed_run_resumes(cmd, tmp_path, "chunks", 5, 10 + 10 + 3 + 3 + 5, ["tables/map.csv", "tables/confirmation.csv", "tables/slice.csv"])


def test_a_real_local_dask_cluster_gives_the_same_landscape(tiny, tmp_path):
    st0, _, _, key0 = tiny
    st = Store(tmp_path / "dask.db")
    key = run_landscape(dict(TINY), st, dask="local")
    assert key == key0
    for part, _, _ in PARTS:
        a, _ = part_arrays(st, key, part)
        b, _ = part_arrays(st0, key0, part)
        assert all(np.array_equal(a[k], b[k]) for k in a), part

