"""Scenario-level paired inference (rescuebots.experiment.stats, MODEL.md section 18): the two-level
bootstrap's coverage against a trial-only one, the tests against statsmodels and scipy, the
leave-one-scenario-out check, the endpoints and the degenerate designs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.stats import mannwhitneyu
from statsmodels.stats.contingency_tables import mcnemar
from statsmodels.stats.multitest import multipletests

from rescuebots.experiment import stats
from rescuebots.experiment.stats import (
    _replicate_indices,
    _resample,
    call,
    completion,
    holm,
    leave_one_out,
    mcnemar_test,
    paired_finding,
    paired_tests,
    scenario_effects,
    signed_rank,
    time_ratio,
    two_level_bootstrap,
    two_level_mean,
    unpaired_scenarios,
)

PENALTY = 50000


def rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


def evaluation(steps: np.ndarray, done: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """An evaluation from the steps each mission took (done unless told): scores, steps, done."""
    steps = np.asarray(steps, dtype=np.int64)
    done = np.ones(steps.shape, dtype=bool) if done is None else np.asarray(done, dtype=bool)
    return {"scores": np.where(done, steps, PENALTY), "steps": np.where(done, steps, 5000), "done": done}


def noisy_pair(seed: int, trials: int = 40, scenarios: int = 6, effect: float = 0.0,
               p_done: float = 0.9) -> tuple[dict, dict]:
    """Two evaluations sharing each mission's luck (common random numbers), ``a`` shifted by ``effect``."""
    g = rng(seed)
    base = g.integers(300, 3000, size=(1, scenarios)) * g.lognormal(0.0, 0.3, size=(trials, scenarios))
    steps_b = np.maximum(1, np.round(base * g.lognormal(0.0, 0.05, size=base.shape)))
    steps_a = np.maximum(1, np.round(base * g.lognormal(0.0, 0.05, size=base.shape) + effect))
    luck = g.random(base.shape)
    return evaluation(steps_a, luck < p_done + 0.02), evaluation(steps_b, luck < p_done)


# --- the two-level bootstrap ------------------------------------------------------------------------


def test_each_replicate_draws_scenarios_then_trials_within_them():
    T, K = 7, 5
    for idx in _replicate_indices(T, K, 50, seed=3):
        scen, trial = np.divmod(idx, T)  # (m, K, T)
        assert (scen == scen[:, :, :1]).all()  # one scenario per slot, for every pseudo-trial
        assert trial.min() >= 0 and trial.max() < T
        assert len({tuple(r) for r in scen[:, :, 0]}) > 1  # the scenarios are redrawn per replicate
    fixed = np.concatenate(list(_replicate_indices(T, K, 20, seed=3, resample_scenarios=False)))
    assert (fixed // T == np.arange(K)[None, :, None]).all()


@pytest.mark.parametrize("chunk", [stats._CHUNK_MISSIONS, 100])
def test_resampled_sums_match_a_direct_gather_whatever_the_packing(monkeypatch, chunk):
    """Integer columns share int64 words inside the resampling; their sums stay exact (and floats
    travel alone), in one chunk of replicates or many."""
    monkeypatch.setattr(stats, "_CHUNK_MISSIONS", chunk)
    g = rng(4)
    T, K, B = 9, 6, 30
    cols = [g.integers(-50000, 50000, (T, K)).astype(float), g.integers(0, 2, (T, K)).astype(float),
            np.full((T, K), 7.0), g.normal(size=(T, K)), g.integers(0, 2**40, (T, K)).astype(float),
            g.integers(-3, 3, (T, K)) + 0.5]
    totals, meds = _resample(cols, B, seed=5, medians=(0, 3))
    idx = np.concatenate(list(_replicate_indices(T, K, B, seed=5)))
    assert idx.shape == (B, K, T)
    for j, c in enumerate(cols):
        suite = c.T.ravel()[idx].sum(axis=1)  # (B, T) pseudo-trial suite sums
        if j in (3, 5):
            np.testing.assert_allclose(totals[:, j], suite.sum(axis=1), rtol=1e-12)
        else:
            np.testing.assert_array_equal(totals[:, j], suite.sum(axis=1))
        if j in (0, 3):
            np.testing.assert_allclose(meds[:, (0, 3).index(j)], np.median(suite, axis=1), rtol=1e-12)


def test_two_level_coverage_is_near_nominal_and_trial_only_under_covers():
    """Scenario effects from a population with mean 0.5 (sd 1), trial noise (sd 2) on top: the
    two-level 95% interval of the mean suite difference covers ``scenarios * 0.5`` at about its
    nominal rate; holding the scenarios fixed it covers far less often."""
    K, T, reps, true_mean = 20, 30, 300, 0.5
    g = rng(20240611)
    hits_two, hits_trial, widths = 0, 0, []
    for i in range(reps):
        d = g.normal(true_mean, 1.0, size=(1, K)) + g.normal(0.0, 2.0, size=(T, K))
        two = two_level_bootstrap(d, n_boot=300, seed=i)
        one = two_level_bootstrap(d, n_boot=300, seed=i, resample_scenarios=False)
        hits_two += two["mean_low"] <= K * true_mean <= two["mean_high"]
        hits_trial += one["mean_low"] <= K * true_mean <= one["mean_high"]
        widths.append((two["mean_high"] - two["mean_low"]) / (one["mean_high"] - one["mean_low"]))
    assert 0.88 <= hits_two / reps <= 0.99
    assert hits_trial / reps < 0.75 and hits_trial / reps < hits_two / reps - 0.2
    assert np.median(widths) > 2.0


def test_two_level_point_estimates_and_repeatability():
    g = rng(1)
    d = g.normal(-3.0, 5.0, size=(25, 4)).round()
    out = two_level_bootstrap(d, n_boot=500, seed=9)
    assert out["mean"] == pytest.approx(scenario_effects(d).sum()) == pytest.approx(d.sum(axis=1).mean())
    assert out["median"] == np.median(d.sum(axis=1))
    assert out["mean_low"] < out["mean"] < out["mean_high"]
    assert out["median_low"] <= out["median"] <= out["median_high"]
    assert out == two_level_bootstrap(d, n_boot=500, seed=9)
    assert out != two_level_bootstrap(d, n_boot=500, seed=10)
    # the generic variant runs the same replicates: the mean suite difference is scenarios x the mission mean
    est, lo, hi = two_level_mean(d, n_boot=500, seed=9)
    assert (4 * est, 4 * lo, 4 * hi) == pytest.approx((out["mean"], out["mean_low"], out["mean_high"]))


def test_weighted_mean_ignores_unweighted_missions():
    g = rng(2)
    x = g.normal(1.0, 0.1, size=(20, 5))
    w = g.random((20, 5)) < 0.5
    x_junk = np.where(w, x, 1e9)
    est, lo, hi = two_level_mean(x_junk, w, n_boot=300, seed=0)
    assert est == pytest.approx(x[w].mean())
    assert (est, lo, hi) == pytest.approx(two_level_mean(x, w, n_boot=300, seed=0))
    assert 0.9 < lo < est < hi < 1.1
    assert all(math.isnan(v) for v in two_level_mean(x, np.zeros_like(x), n_boot=50))


# --- tests ---------------------------------------------------------------------------------------------


def test_mcnemar_equals_statsmodels_exact_and_chi_square():
    for both, a_only, b_only, neither, exact in ((30, 12, 5, 3, True), (400, 40, 18, 42, False)):
        a = np.array([1] * both + [1] * a_only + [0] * b_only + [0] * neither, dtype=bool)
        b = np.array([1] * both + [0] * a_only + [1] * b_only + [0] * neither, dtype=bool)
        order = rng(both).permutation(a.size)
        m = mcnemar_test(a[order].reshape(-1, 5), b[order].reshape(-1, 5))
        ref = mcnemar(np.array([[both, a_only], [b_only, neither]]), exact=exact, correction=True)
        assert m["p"] == pytest.approx(ref.pvalue, rel=1e-12) and m["statistic"] == pytest.approx(ref.statistic)
        assert (m["a_only"], m["b_only"], m["both"], m["neither"]) == (a_only, b_only, both, neither)
        assert m["method"] == ("exact binomial" if exact else "chi-square, continuity corrected")
    assert mcnemar_test(np.ones((3, 2), bool), np.ones((3, 2), bool))["p"] == 1.0


def test_holm_equals_multipletests_and_passes_nan_through():
    p = [0.01, math.nan, 0.04, 0.03, math.nan, 0.5, 0.002]
    out = holm(p)
    kept = [v for v in p if not math.isnan(v)]
    ref = multipletests(kept, method="holm")[1]
    assert np.isnan(out[[1, 4]]).all()
    np.testing.assert_allclose(out[~np.isnan(out)], ref, rtol=0, atol=0)
    assert out[0] == pytest.approx(0.04)  # 5 tests counted, not 7
    assert np.isnan(holm([math.nan, math.nan])).all() and holm([]).size == 0


def test_signed_rank_undefined_cases_give_one():
    assert signed_rank(np.zeros(10))["p"] == 1.0
    assert signed_rank(np.array([0.0, 0.0, 3.0]))["p"] == 1.0
    r = signed_rank(np.array([-1.0, -2.0, -3.0, -4.0, -5.0, -6.0, 0.0]))
    assert r["n"] == 6 and r["rank_biserial"] == -1.0 and r["p"] == pytest.approx(2 / 64)


def test_paired_test_rejects_where_unpaired_does_not():
    """A big between-trial variance shared by both sides and a small consistent difference: the
    paired tests see it, a Mann-Whitney on the suite scores does not."""
    g = rng(5)
    T, K = 40, 6
    luck = g.normal(0.0, 400.0, size=(T, 1)) + g.normal(0.0, 300.0, size=(T, K))  # shared by both sides
    steps_b = np.round(2000 + luck)
    steps_a = np.round(2000 + luck - 15 + g.normal(0.0, 5.0, size=(T, K)))
    a, b = evaluation(steps_a), evaluation(steps_b)
    tests = paired_tests(a["scores"] - b["scores"])
    unpaired = mannwhitneyu(a["scores"].sum(axis=1), b["scores"].sum(axis=1), alternative="two-sided").pvalue
    assert tests["trial_p"] < 1e-6 and tests["scenario_p"] < 0.05
    assert unpaired > 0.3
    f = paired_finding(a, b, n_boot=500)
    assert call(f, holm([f["scenario_p"]])[0]) == "a better"


# --- leave one scenario out -----------------------------------------------------------------------------


def test_leave_one_out_names_the_scenario_a_finding_hinges_on():
    g = rng(7)
    T, K, hinge = 40, 8, 3
    names = [f"s{k}" for k in range(K)]
    # others null, their luck shared exactly by both sides (common random numbers): d = 0
    d = np.zeros((T, K))
    d[:, hinge] = g.normal(-5000.0, 500.0, size=T).round()
    out = leave_one_out(d, names)
    assert out["direction"] == -1 and out["flips"] == [hinge] and out["flip_names"] == ["s3"]
    # others null with noise whose mean leans the other way: without the hinge the sign turns
    null = g.normal(0.0, 200.0, size=(T, K)).round()
    null *= -1 if scenario_effects(np.delete(null, hinge, axis=1)).sum() < 0 else 1
    null[:, hinge] = g.normal(-5000.0, 500.0, size=T).round()
    out = leave_one_out(null, names)
    assert out["direction"] == -1 and out["flips"] == [hinge] and out["flip_names"] == ["s3"]
    assert out["scaled_mean"][hinge] > 0 and all(v < 0 for k, v in enumerate(out["scaled_mean"]) if k != hinge)


def test_leave_one_out_does_not_flag_a_finding_spread_over_all_scenarios():
    g = rng(8)
    T, K = 40, 8
    d = (g.normal(-50.0, 10.0, size=(1, K)) + g.normal(0.0, 100.0, size=(T, K))).round()
    out = leave_one_out(d, [f"s{k}" for k in range(K)])
    assert out["direction"] == -1 and out["significant"]
    assert out["flips"] == [] and out["flip_names"] == [] and len(out["p"]) == K


# --- endpoints --------------------------------------------------------------------------------------------


def test_time_ratio_recovers_a_known_ratio_on_missions_both_complete():
    g = rng(11)
    T, K, ratio = 30, 10, 0.8
    steps_b = g.integers(200, 3000, size=(1, K)) * g.lognormal(0.0, 0.2, size=(T, K))
    steps_a = steps_b * ratio * g.lognormal(0.0, 0.05, size=(T, K))
    done_a = g.random((T, K)) < 0.8
    done_b = np.ones((T, K), dtype=bool)
    junk = np.where(done_a, steps_a, 1e6)  # steps of missions a did not complete never count
    out = time_ratio(junk, steps_b, done_a, done_b, n_boot=500)
    assert out["missions"] == done_a.sum()
    assert out["ratio"] == pytest.approx(ratio, abs=0.01)
    assert out["low"] < ratio < out["high"] and out["high"] - out["low"] < 0.05
    none = time_ratio(steps_a, steps_b, np.zeros((T, K), bool), done_b)
    assert none["missions"] == 0 and all(math.isnan(none[k]) for k in ("ratio", "low", "high"))


def test_completion_rates_and_their_scenario_level_difference():
    g = rng(12)
    T, K = 50, 6
    rate_b = g.uniform(0.3, 0.9, size=(1, K))
    luck = g.random((T, K))
    done_a, done_b = luck < rate_b + 0.05, luck < rate_b
    out = completion(done_a, done_b, n_boot=500)
    assert out["b_only"] == 0 and out["a_only"] == (done_a & ~done_b).sum() > 0
    assert out["rate_diff"] == pytest.approx(out["rate_a"] - out["rate_b"])
    assert 0 < out["rate_diff_low"] <= out["rate_diff"] <= out["rate_diff_high"]
    assert out["mcnemar_p"] < 0.001


def test_paired_finding_is_what_the_parts_give_and_is_json():
    a, b = noisy_pair(13, effect=-40.0)
    f = paired_finding(a, b, names=[f"s{k}" for k in range(6)], seed=4, n_boot=400)
    again = json.loads(json.dumps(f))
    assert again == f
    d = a["scores"] - b["scores"]
    two = two_level_bootstrap(d, n_boot=400, level=0.95, seed=4)
    assert (f["mean_diff"], f["mean_diff_low"], f["mean_diff_high"]) == pytest.approx(
        (two["mean"], two["mean_low"], two["mean_high"]))
    assert (f["median_diff"], f["median_diff_low"], f["median_diff_high"]) == pytest.approx(
        (two["median"], two["median_low"], two["median_high"]))
    c = completion(a["done"], b["done"], n_boot=400, seed=4)
    assert (f["completion_diff"], f["completion_diff_low"], f["completion_diff_high"]) == pytest.approx(
        (c["rate_diff"], c["rate_diff_low"], c["rate_diff_high"]))
    assert (f["mcnemar_p"], f["a_only"], f["b_only"]) == (c["mcnemar_p"], c["a_only"], c["b_only"])
    t = time_ratio(a["steps"], b["steps"], a["done"], b["done"], n_boot=400, seed=4)
    assert (f["time_ratio"], f["time_ratio_low"], f["time_ratio_high"]) == pytest.approx((t["ratio"], t["low"], t["high"]))
    for side, e in (("a", a), ("b", b)):
        est, lo, hi = two_level_mean(e["scores"], n_boot=400, seed=4)
        assert (f[f"mean_{side}"], f[f"mean_{side}_low"], f[f"mean_{side}_high"]) == pytest.approx((6 * est, 6 * lo, 6 * hi))
        assert f[f"median_{side}_low"] <= f[f"median_{side}"] == np.median(e["scores"].sum(axis=1)) <= f[f"median_{side}_high"]
    assert f["scenario_effects"] == pytest.approx(list(scenario_effects(d)))
    assert f["scenario_p"] == paired_tests(d)["scenario_p"]
    assert f["leave_one_out"] == leave_one_out(d, [f"s{k}" for k in range(6)], 0.05)
    # non-integer scores take the unpacked path to the same numbers
    fa = dict(a, scores=a["scores"] + 0.25)
    g = paired_finding(fa, dict(b, scores=b["scores"] + 0.25), seed=4, n_boot=400)
    for k in ("mean_diff_low", "median_diff_high", "completion_diff_low", "completion_diff_high", "time_ratio_low"):
        assert g[k] == pytest.approx(f[k])
    assert g["mean_b_high"] == pytest.approx(f["mean_b_high"] + 6 * 0.25)  # every scenario's score up by 0.25


def test_call_rule():
    f = {"mean_diff_low": -30.0, "mean_diff_high": -2.0}
    assert call(f, 0.01) == "a better"
    assert call(f, 0.2) == "no difference"  # the interval excludes 0 but the test does not hold
    assert call(f, math.nan) == "no difference"
    assert call({"mean_diff_low": 1.0, "mean_diff_high": 9.0}, 0.001) == "b better"
    assert call({"mean_diff_low": -1.0, "mean_diff_high": 9.0}, 0.001) == "no difference"
    assert call({"mean_diff_low": math.nan, "mean_diff_high": math.nan}, 0.001) == "no difference"
    assert call(f, 0.04, alpha=0.01) == "no difference"


def test_unpaired_counterpart_on_scenario_means():
    g = rng(14)
    sa, sb = g.normal(1000, 50, size=(20, 7)), g.normal(1200, 50, size=(9, 5))
    out = unpaired_scenarios(sa, sb)
    ref = mannwhitneyu(sa.mean(axis=0), sb.mean(axis=0), alternative="two-sided")
    assert out["p"] == pytest.approx(ref.pvalue) and out["U"] == ref.statistic
    assert out["cliffs_delta"] == -1.0 and (out["n_a"], out["n_b"]) == (7, 5)
    assert unpaired_scenarios(np.ones((3, 2)), np.ones((4, 3)))["p"] == 1.0


# --- degenerate designs --------------------------------------------------------------------------------------


@pytest.mark.parametrize("trials,scenarios", [(1, 1), (1, 4), (6, 1), (2, 2)])
def test_tiny_designs_give_nan_or_one_not_errors(trials, scenarios):
    a, b = noisy_pair(15, trials=trials, scenarios=scenarios, effect=-30.0)
    f = paired_finding(a, b, n_boot=100)
    json.dumps(f)
    if scenarios == 1:
        assert all(math.isnan(f[k]) for k in ("mean_diff_low", "mean_diff_high", "median_diff_low",
                                              "completion_diff_low", "mean_a_low", "time_ratio_high"))
        assert f["scenario_p"] == 1.0 and f["leave_one_out"]["flips"] == [] and f["leave_one_out"]["p"] == []
    else:
        assert f["mean_diff_low"] <= f["mean_diff_high"]
    if trials == 1:
        assert f["trial_p"] == 1.0
    assert call(f, f["scenario_p"]) == "no difference"


def test_all_ties_and_nothing_completed():
    a, _ = noisy_pair(16)
    f = paired_finding(a, a, n_boot=200)
    assert f["mean_diff"] == f["mean_diff_low"] == f["mean_diff_high"] == 0.0
    assert f["median_diff_low"] == f["median_diff_high"] == 0.0
    assert f["scenario_p"] == f["trial_p"] == f["mcnemar_p"] == 1.0
    assert f["time_ratio"] == 1.0 and f["leave_one_out"]["flips"] == []
    assert call(f, holm([f["scenario_p"]])[0]) == "no difference"
    never = evaluation(a["steps"], np.zeros(a["done"].shape, bool))
    g = paired_finding(never, never, n_boot=200)
    assert g["time_missions"] == 0 and math.isnan(g["time_ratio"]) and math.isnan(g["time_ratio_low"])
    assert g["completion_a"] == 0.0 and g["mcnemar_p"] == 1.0
    with pytest.raises(ValueError):
        paired_finding(a, noisy_pair(16, trials=20)[0])


def test_the_holm_leave_one_out_names_only_scenarios_that_would_change_the_call():
    """After the correction, a scenario is named when leaving it out changes the call: a finding
    that holds only thanks to one scenario names it; a finding of no difference whose mean merely
    changes sign names nothing."""
    import numpy as np

    from rescuebots.experiment import stats

    rng = np.random.default_rng(3)
    T, K = 30, 12
    base = rng.integers(400, 600, (T, K)).astype(np.int64)
    done = np.ones((T, K), dtype=bool)
    # a: better by 20 steps in every scenario: holds, and no single scenario decides it
    spread = stats.paired_finding({"scores": base - 20, "steps": base - 20, "done": done}, {"scores": base, "steps": base, "done": done},
                                  names=[f"s{k}" for k in range(K)], n_boot=200)
    # b: tiny noise around zero: no difference; leaving a scenario out may flip the mean's sign
    noise = base + rng.integers(-1, 2, (T, K))
    null = stats.paired_finding({"scores": noise, "steps": noise, "done": done}, {"scores": base, "steps": base, "done": done},
                                names=[f"s{k}" for k in range(K)], n_boot=200)
    family = [spread, null]
    q = stats.holm([f["scenario_p"] for f in family])
    stats.holm_leave_one_out(family, q)
    assert stats.call(spread, q[0]) == "a better" and spread["leave_one_out"]["flip_names"] == []
    assert stats.call(null, q[1]) == "no difference" and null["leave_one_out"]["flip_names"] == []
    # c: the same as a, in six scenarios only: at the threshold, leaving one of them out loses it
    half = base.copy()
    half[:, :6] -= 20
    hinge = stats.paired_finding({"scores": half, "steps": half, "done": done}, {"scores": base, "steps": base, "done": done},
                                 names=[f"s{k}" for k in range(K)], n_boot=200)
    stats.holm_leave_one_out([hinge], [hinge["scenario_p"]])
    assert stats.call(hinge, hinge["scenario_p"]) == "a better"
    assert set(hinge["leave_one_out"]["flip_names"]) == {f"s{k}" for k in range(6)}


def test_fisher_interval_covers_the_true_correlation_as_often_as_it_says():
    assert stats.fisher_interval(0.0, 103) == pytest.approx((-np.tanh(1.959964 / 10), np.tanh(1.959964 / 10)), abs=1e-6)
    assert all(np.isnan(stats.fisher_interval(0.5, 3))) and all(np.isnan(stats.fisher_interval(float("nan"), 30)))
    rng = np.random.default_rng(8)
    rho, n, hits = 0.6, 16, 0
    cov = [[1, rho], [rho, 1]]
    for _ in range(2000):
        x = rng.multivariate_normal([0, 0], cov, n)
        lo, hi = stats.fisher_interval(float(np.corrcoef(x.T)[0, 1]), n)
        hits += lo < rho < hi
    assert 0.93 < hits / 2000 < 0.97


def test_a_crossed_share_resamples_its_denominator_and_never_falls_below_minus_one():
    """Runs that all but halve a reference's score, which is noisy itself: the share of the
    reference, resampled with it, stays above -100%; a share over the fixed reference mean may not."""
    rng = np.random.default_rng(12)
    ref = rng.choice([100.0, 100.0, 100.0, 50_100.0], size=(8, 20))  # rare penalties, as failed missions
    runs = np.stack([np.full((8, 20), 60.0) + rng.normal(0, 5, (8, 20)) for _ in range(6)])
    D = runs - ref[None]
    est, lo, hi = stats.crossed_bootstrap(D, seed=3, scale=ref)
    s_est, s_lo, s_hi = stats.crossed_bootstrap(D, seed=3)
    ref_S = ref.mean(axis=0).sum()
    assert est == pytest.approx(s_est / ref_S)
    assert -1 <= lo <= est <= hi < 0
    assert s_lo / ref_S < -1  # the fixed denominator gives the impossible share
    assert (lo < 0) == (s_lo < 0) and (hi < 0) == (s_hi < 0)  # the same replicates: the same sign calls
