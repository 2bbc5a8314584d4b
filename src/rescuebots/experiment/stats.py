"""The project's statistics: scenario-level paired inference for evaluations of weight sets.

The older helpers at the top (:func:`bootstrap_median`, :func:`median_interval`, :func:`compare`,
:func:`magnitude`, :func:`paired`) treat trials as the only source of variation; reports still use
them until they move to the scenario-level functions below (MODEL.md, section 18).

**Data.** An evaluation of a weight set on a suite is three arrays of shape ``(trials, scenarios)``:
``scores`` (steps to finish a mission, or the penalty 50000 for one not done by the step limit),
``steps`` (steps run) and ``done`` (bool). A trial's suite score is ``S = scores.sum(axis=1)``
(steps; lower is better). Two evaluations of one suite under the same seed and trial numbers are
paired mission by mission (common random numbers, MODEL.md section 16), so the unit differences
are ``d = scores_a - scores_b`` (negative: ``a`` better).

**Unit of inference.** The scenarios of a suite are a sample of scenarios of their kind, so
intervals come from a two-level bootstrap (:func:`two_level_bootstrap`, :func:`two_level_mean`):
each replicate draws the scenarios with replacement, then, within each drawn scenario
independently, the trials with replacement. Holding the scenarios fixed (trial-only resampling)
answers a narrower question - "on these fifty scenarios" - and its intervals are too narrow for a
claim about scenarios of the kind. The test across scenarios is the Wilcoxon signed-rank over the
per-scenario mean differences (:func:`scenario_effects`); the trial-level signed-rank over the
trials' suite differences is reported beside it (:func:`paired_tests`).

**The call** (:func:`call`). A paired finding holds - "a better" or "b better" - when BOTH
  1. the two-level ``1 - alpha`` percentile interval of the mean suite difference (``a - b``)
     excludes 0 (its side gives the direction: wholly below 0 means "a better"), AND
  2. the Holm-adjusted (over the report's family of findings, :func:`holm`) scenario-level
     signed-rank p value is below ``alpha``;
otherwise "no difference". The co-primary endpoints - the median suite difference, missions
completed (McNemar), time on missions both sides complete, the trial-level test - are reported
beside the call and never folded into it; :func:`leave_one_out` names scenarios the call hinges on.

**Repeatability.** Every resampling draws from ``numpy.random.Generator(PCG64(SeedSequence(seed)))``
in chunks of a size fixed by the data's shape, so the same inputs and seed give the same numbers.

**Degenerate designs.** With one scenario the scenario level cannot be resampled: two-level
intervals are nan. With one trial the trial level is trivial (the intervals are scenario-level
only). A signed-rank test with fewer than two nonzero differences (all ties, one scenario, one
trial) has p = 1.0; a McNemar test without discordant missions has p = 1.0; the time ratio without
a mission both sides complete is nan.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np


def bootstrap_median(x: np.ndarray, n_boot: int = 2000, level: float = 0.95, seed: int = 0) -> tuple[float, float, float]:
    """The median of ``x`` and a percentile bootstrap interval (seeded, so reports repeat).

    Returns:
        ``(median, low, high)``.
    """
    return _bootstrap_units(x, np.median, n_boot, level, seed)


def bootstrap_mean(x: np.ndarray, n_boot: int = 2000, level: float = 0.95, seed: int = 0) -> tuple[float, float, float]:
    """The mean of ``x`` over independent units (an optimiser's runs, say) and a percentile
    bootstrap interval over them (seeded).

    Returns:
        ``(mean, low, high)``.
    """
    return _bootstrap_units(x, np.mean, n_boot, level, seed)


def _bootstrap_units(x: np.ndarray, stat: Any, n_boot: int, level: float, seed: int) -> tuple[float, float, float]:
    x = np.asarray(x, dtype=np.float64)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    reps = stat(x[rng.integers(0, x.size, size=(n_boot, x.size))], axis=1)
    a = (1.0 - level) / 2.0
    return float(stat(x)), float(np.quantile(reps, a)), float(np.quantile(reps, 1.0 - a))


def median_interval(x: np.ndarray, level: float = 0.95) -> tuple[float, float, float]:
    """The median of ``x`` and its distribution-free interval from order statistics: the ranks
    ``l`` and ``n + 1 - l`` with ``l`` the binomial(n, 1/2) quantile of ``(1 - level) / 2``
    (exact coverage of at least ``level`` for any continuous distribution; no resampling, so it
    costs a sort even for a million missions).

    Returns:
        ``(median, low, high)``.
    """
    from scipy.stats import binom

    x = np.sort(np.asarray(x, dtype=np.float64).ravel())
    n = x.size
    lo_rank = int(binom.ppf((1.0 - level) / 2.0, n, 0.5))  # 1-based rank of the lower bound
    lo_rank = max(1, lo_rank)
    return float(np.median(x)), float(x[lo_rank - 1]), float(x[n - lo_rank])


def compare(a: np.ndarray, b: np.ndarray, seed: int = 0) -> dict[str, float]:
    """Compare two samples of suite scores (lower is better).

    Returns:
        Medians with 95% bootstrap intervals, the two-sided Mann-Whitney U (for ``a``) and its p
        value, and Cliff's delta = P(a > b) - P(a < b): negative when ``a`` tends to score lower
        (better) than ``b``; |delta| < 0.147 negligible, < 0.33 small, < 0.474 medium, else large.
    """
    from scipy.stats import mannwhitneyu

    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    ma, la, ha = bootstrap_median(a, seed=seed)
    mb, lb, hb = bootstrap_median(b, seed=seed + 1)
    if np.all(a == a[0]) and np.all(b == a[0]):
        u, p = a.size * b.size / 2.0, 1.0
    else:
        res = mannwhitneyu(a, b, alternative="two-sided")
        u, p = float(res.statistic), float(res.pvalue)
    delta = 2.0 * u / (a.size * b.size) - 1.0
    return {"median_a": ma, "low_a": la, "high_a": ha, "median_b": mb, "low_b": lb, "high_b": hb,
            "U": u, "p": p, "cliffs_delta": delta, "n_a": float(a.size), "n_b": float(b.size)}


def magnitude(delta: float) -> str:
    """Words for the size of Cliff's delta (Romano et al. 2006 thresholds)."""
    d = abs(delta)
    return "negligible" if d < 0.147 else "small" if d < 0.33 else "medium" if d < 0.474 else "large"


def paired(a: np.ndarray, b: np.ndarray, n_boot: int = 2000, seed: int = 0) -> dict[str, float]:
    """Compare two evaluations scored on the same trials, trial by trial (lower is better).

    Returns:
        The median paired difference ``a - b`` with a 95% percentile bootstrap interval, the
        two-sided Wilcoxon signed-rank p value (ties at zero dropped; 1.0 when every pair ties) and
        the share of trials in which ``a`` scored lower.
    """
    from scipy.stats import wilcoxon

    d = np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    meds = np.median(d[rng.integers(0, d.size, size=(n_boot, d.size))], axis=1)
    p = 1.0 if np.all(d == 0) else float(wilcoxon(d, zero_method="wilcox", alternative="two-sided").pvalue)
    return {"median_diff": float(np.median(d)), "low": float(np.quantile(meds, 0.025)), "high": float(np.quantile(meds, 0.975)),
            "p": p, "share_lower": float((d < 0).mean()), "n": float(d.size)}


# --------------------------------------------------------------------------------------------------
# Scenario-level paired inference (MODEL.md section 18)
# --------------------------------------------------------------------------------------------------

#: Gathered missions per chunk of bootstrap replicates (bounds memory: ~16 bytes each, twice).
_CHUNK_MISSIONS = 1 << 20


def _rng(seed: int) -> np.random.Generator:
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))


def _grid(x: Any, name: str, dtype: Any = np.float64) -> np.ndarray:
    """``x`` as a 2-D array ``(trials, scenarios)``; refuses other shapes and empty arrays."""
    arr = np.asarray(x, dtype=dtype)
    if arr.ndim != 2 or arr.shape[0] < 1 or arr.shape[1] < 1:
        raise ValueError(f"{name} must have shape (trials, scenarios) with both >= 1, got {arr.shape}")
    return arr


def _percentile(reps: np.ndarray, level: float) -> tuple[float, float]:
    """The percentile interval of bootstrap replicates (nan replicates ignored; nan if none left)."""
    reps = reps[~np.isnan(reps)]
    if reps.size == 0:
        return math.nan, math.nan
    a = (1.0 - level) / 2.0
    lo, hi = np.quantile(reps, [a, 1.0 - a])
    return float(lo), float(hi)


def _replicate_indices(n_trials: int, n_scenarios: int, n_boot: int, seed: int,
                       resample_scenarios: bool = True) -> Iterator[np.ndarray]:
    """The one resampling scheme behind every two-level interval of this module.

    Each replicate draws ``n_scenarios`` scenario slots with replacement (or keeps the scenarios
    fixed when ``resample_scenarios`` is False: the trial-only bootstrap), then for every slot,
    independently, ``n_trials`` trials with replacement. Pseudo-trial ``t`` of a replicate is the
    ``t``-th drawn trial of every slot. The chunk size depends on the shape only, so the draws
    depend on the shape and the seed only.

    Yields:
        Integer arrays ``(m, n_scenarios, n_trials)`` (``m`` replicates of the chunk; ``n_boot`` in
        all) of flat indices into a column laid out scenario-major, ``x.T.ravel()`` for ``x`` of
        shape ``(trials, scenarios)``: entry ``[r, k, t] = s * n_trials + u`` is trial ``u`` of
        scenario ``s``, drawn for slot ``k`` of pseudo-trial ``t`` of replicate ``r``.
    """
    rng = _rng(seed)
    T, K = n_trials, n_scenarios
    per_chunk = max(1, _CHUNK_MISSIONS // (T * K))
    trial_dtype = np.uint16 if T <= np.iinfo(np.uint16).max else np.int64  # uint16 draws are ~2x faster
    fixed = (np.arange(K, dtype=np.int64) * T).reshape(1, K, 1)
    for start in range(0, n_boot, per_chunk):
        m = min(per_chunk, n_boot - start)
        if resample_scenarios:
            slots = rng.integers(0, K, size=(m, K, 1), dtype=np.int64) * T
        else:
            slots = fixed
        yield slots + rng.integers(0, T, size=(m, K, T), dtype=trial_dtype)


def _carriers(columns: Sequence[np.ndarray], n_slots: int) -> tuple[list[np.ndarray], list[list[tuple[int, float, int, int]]]]:
    """Plan how the columns travel through the gathers of :func:`_resample`.

    A gather costs the same for any 8-byte element, so integer-valued columns share int64 words:
    each gets a bit field wide enough for the sum of ``n_slots`` of its values (shifted to start
    at 0), so the sum over slots of a word is the sum of each field, exactly. Other columns
    travel alone as float64.

    Returns:
        ``(flat, fields)``: ``flat[i]`` a carrier laid out scenario-major (``x.T.ravel()``);
        ``fields[i]`` its columns as ``(column, low, offset, width)`` (``width`` 0: a float
        carrier, or a constant column).
    """
    words: list[list[tuple[int, float, int, int]]] = []
    used: list[int] = []
    floats: list[int] = []
    spans = {}
    for j, c in enumerate(columns):
        lo, hi = (float(c.min()), float(c.max())) if np.isfinite(c).all() else (math.nan, math.nan)
        if np.isfinite(lo) and max(abs(lo), abs(hi)) < 2**52 and np.all(c == np.round(c)):
            spans[j] = (lo, (int(hi - lo) * n_slots).bit_length())
        else:
            floats.append(j)
    for j in sorted(spans, key=lambda j: -spans[j][1]):  # first fit, widest first
        lo, width = spans[j]
        if width > 62:
            floats.append(j)
            continue
        for w, u in enumerate(used):
            if u + width <= 62:
                words[w].append((j, lo, u, width))
                used[w] += width
                break
        else:
            words.append([(j, lo, 0, width)])
            used.append(width)
    flat, fields = [], []
    for word in words:
        packed = np.zeros(columns[0].T.shape, dtype=np.int64)
        for j, lo, off, _ in word:
            packed |= (columns[j].T - lo).astype(np.int64) << off
        flat.append(packed.ravel())
        fields.append(word)
    for j in sorted(floats):
        flat.append(np.ascontiguousarray(columns[j].T, dtype=np.float64).ravel())
        fields.append([(j, 0.0, 0, 0)])
    return flat, fields


def _resample(columns: Sequence[np.ndarray], n_boot: int, seed: int, *, medians: Sequence[int] = (),
              resample_scenarios: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate several mission-level columns on the same two-level replicates.

    Args:
        columns: Arrays ``(trials, scenarios)`` of float64, all the same shape.
        n_boot: Replicates.
        seed: Seed of :func:`_replicate_indices`.
        medians: Indices of the columns whose median over pseudo-trials (of the sum over slots)
            is wanted besides the totals.
        resample_scenarios: False for the trial-only bootstrap (scenarios held fixed).

    Returns:
        ``(totals, meds)``: ``totals`` ``(n_boot, len(columns))``, each column's sum over the
        replicate's resampled missions (``trials * scenarios`` of them); ``meds``
        ``(n_boot, len(medians))``, the median over pseudo-trials of the column's suite sum.
        Integer-valued columns are summed exactly (while below 2**53), whatever else is asked.
    """
    T, K = columns[0].shape
    flat, fields = _carriers([np.asarray(c, dtype=np.float64) for c in columns], K)
    totals = np.empty((n_boot, len(columns)))
    meds = np.empty((n_boot, len(medians)))
    suite: list[np.ndarray] = [np.empty(0)] * len(columns)  # per column: (m, T) pseudo-trial suite sums
    r = 0
    for idx in _replicate_indices(T, K, n_boot, seed, resample_scenarios):
        m = idx.shape[0]
        for carrier, word in zip(flat, fields):
            s = carrier.take(idx).sum(axis=1)  # (m, T): sums over the slots
            for j, lo, off, width in word:
                if carrier.dtype == np.float64:
                    suite[j] = s
                else:
                    suite[j] = ((s >> off) & ((1 << width) - 1)).astype(np.float64) + lo * K
        for j in range(len(columns)):
            totals[r:r + m, j] = suite[j].sum(axis=1)
        for j, c in enumerate(medians):
            meds[r:r + m, j] = np.median(suite[c], axis=1)
        r += m
    return totals, meds


def two_level_bootstrap(d: np.ndarray, n_boot: int = 2000, level: float = 0.95, seed: int = 0, *,
                        resample_scenarios: bool = True) -> dict[str, float]:
    """Two-level percentile intervals of the mean and the median paired suite difference.

    Each replicate resamples the scenarios with replacement, then the trials within each chosen
    scenario independently with replacement, and forms pseudo-trials: the suite difference of
    pseudo-trial ``t`` is the sum over the chosen scenarios of the ``t``-th resampled trial's
    difference (:func:`_replicate_indices`).

    Args:
        d: Paired differences ``a - b``, shape ``(trials, scenarios)`` (steps per mission).
        n_boot: Bootstrap replicates.
        level: Coverage of the percentile intervals.
        seed: Seed of the resampling.
        resample_scenarios: False holds the scenarios fixed (trial-only bootstrap): an interval
            for these scenarios only, too narrow for a claim about scenarios of the kind; kept
            for comparison.

    Returns:
        ``mean`` (the mean suite difference, ``= sum over scenarios of the per-scenario mean
        difference``, steps), ``mean_low``, ``mean_high``; ``median`` (the median over trials of
        the suite difference, steps), ``median_low``, ``median_high`` (the interval of the median
        over pseudo-trials). The intervals are nan with one scenario when the scenarios are
        resampled.
    """
    d = _grid(d, "d")
    T, K = d.shape
    out = {"mean": float(d.mean(axis=0).sum()), "median": float(np.median(d.sum(axis=1)))}
    if resample_scenarios and K < 2:
        lo_m = hi_m = lo_d = hi_d = math.nan
    else:
        totals, meds = _resample([d], n_boot, seed, medians=(0,), resample_scenarios=resample_scenarios)
        lo_m, hi_m = _percentile(totals[:, 0] / T, level)
        lo_d, hi_d = _percentile(meds[:, 0], level)
    out.update(mean_low=lo_m, mean_high=hi_m, median_low=lo_d, median_high=hi_d)
    return {k: out[k] for k in ("mean", "mean_low", "mean_high", "median", "median_low", "median_high")}


def two_level_mean(x: np.ndarray, weight: np.ndarray | None = None, n_boot: int = 2000, level: float = 0.95,
                   seed: int = 0, *, resample_scenarios: bool = True) -> tuple[float, float, float]:
    """The (weighted) mean over missions of ``x`` with a two-level percentile interval.

    The generic variant of :func:`two_level_bootstrap` (the same resampling, the same replicates
    for the same shape and seed), for a statistic that is a ratio of sums over the resampled
    missions, ``sum(weight * x) / sum(weight)``: with ``weight=None`` the mean over missions (times
    ``scenarios`` it is the mean suite score), with ``x = done_a - done_b`` the difference of
    completion rates (every scenario weighs the same, having as many trials as the others), with
    ``x`` a log ratio and ``weight`` a 0/1 mask the mean log ratio over the masked missions.

    Args:
        x: Mission values, shape ``(trials, scenarios)``.
        weight: Non-negative mission weights of the same shape (None: all 1).
        n_boot: Bootstrap replicates.
        level: Coverage of the percentile interval.
        seed: Seed of the resampling.
        resample_scenarios: False holds the scenarios fixed (trial-only bootstrap).

    Returns:
        ``(estimate, low, high)``, in the units of ``x``. The estimate is nan when the weights sum
        to 0; replicates whose weights sum to 0 are left out of the interval (an interval
        conditional on the statistic existing); the interval is nan with one scenario when the
        scenarios are resampled.
    """
    x = _grid(x, "x")
    w = np.ones_like(x) if weight is None else _grid(weight, "weight")
    if w.shape != x.shape:
        raise ValueError(f"weight has shape {w.shape}, x has {x.shape}")
    xw = np.multiply(x, w, out=np.zeros_like(x), where=w != 0)  # unweighted missions' x never read
    den = float(w.sum())
    est = float(xw.sum() / den) if den > 0 else math.nan
    if math.isnan(est) or (resample_scenarios and x.shape[1] < 2):
        return est, math.nan, math.nan
    totals, _ = _resample([xw, w], n_boot, seed, resample_scenarios=resample_scenarios)
    with np.errstate(invalid="ignore", divide="ignore"):
        reps = np.where(totals[:, 1] > 0, totals[:, 0] / totals[:, 1], math.nan)
    return (est, *_percentile(reps, level))


def scenario_effects(d: np.ndarray) -> np.ndarray:
    """Per-scenario mean paired differences.

    Args:
        d: Paired differences ``a - b``, shape ``(trials, scenarios)`` (steps).

    Returns:
        Shape ``(scenarios,)``: the mean over trials of each scenario's difference (steps;
        negative where ``a`` is better). They sum to the mean suite difference.
    """
    return _grid(d, "d").mean(axis=0)


def signed_rank(x: np.ndarray) -> dict[str, float]:
    """The two-sided Wilcoxon signed-rank test of ``x`` against 0 (``scipy.stats.wilcoxon``).

    Zeros are dropped (``zero_method="wilcox"``); scipy picks the exact null distribution for small
    samples without ties and the normal approximation otherwise.

    Args:
        x: Paired differences, shape ``(n,)``.

    Returns:
        ``p`` (1.0 when fewer than two differences are nonzero: the test is undefined), ``n`` (the
        nonzero differences), ``rank_biserial`` (the matched-pairs rank-biserial correlation
        ``(W+ - W-) / (W+ + W-)`` in [-1, 1]: negative when the differences lean below 0,
        i.e. ``a`` better; 0 when undefined).
    """
    from scipy.stats import rankdata, wilcoxon

    x = np.asarray(x, dtype=np.float64).ravel()
    nz = x[x != 0]
    if nz.size < 2:
        return {"p": 1.0, "n": int(nz.size), "rank_biserial": float(np.sign(nz.sum())) if nz.size else 0.0}
    ranks = rankdata(np.abs(nz))
    r = float((ranks[nz > 0].sum() - ranks[nz < 0].sum()) / ranks.sum())
    p = float(wilcoxon(nz, zero_method="wilcox", alternative="two-sided").pvalue)
    return {"p": p, "n": int(nz.size), "rank_biserial": r}


def paired_tests(d: np.ndarray) -> dict[str, float]:
    """The signed-rank test across scenarios and at trial level.

    Args:
        d: Paired differences ``a - b``, shape ``(trials, scenarios)`` (steps).

    Returns:
        ``scenario_p``, ``scenario_n``, ``scenario_rank_biserial``: :func:`signed_rank` over the
        per-scenario mean differences (the test of the call); ``trial_p``, ``trial_n``,
        ``trial_rank_biserial``: :func:`signed_rank` over the trials' suite differences (scenarios
        held fixed; reported beside).
    """
    d = _grid(d, "d")
    s, t = signed_rank(scenario_effects(d)), signed_rank(d.sum(axis=1))
    return {"scenario_p": s["p"], "scenario_n": s["n"], "scenario_rank_biserial": s["rank_biserial"],
            "trial_p": t["p"], "trial_n": t["n"], "trial_rank_biserial": t["rank_biserial"]}


def mcnemar_test(done_a: np.ndarray, done_b: np.ndarray) -> dict[str, Any]:
    """McNemar's test of paired completion over missions (``statsmodels...mcnemar``).

    Exact (binomial) when the discordant missions are fewer than 25, else the chi-square with the
    continuity correction. Missions are treated as independent pairs (a mission-level test: it
    holds the scenarios fixed; the scenario-level interval of the completion difference is in
    :func:`completion`).

    Args:
        done_a: Completions of ``a`` (bool), any shape; paired element by element with ``done_b``.
        done_b: Completions of ``b``.

    Returns:
        ``p`` (1.0 without discordant missions), ``statistic`` (the smaller discordant count when
        exact, else the chi-square), ``method`` (``"exact binomial"`` or ``"chi-square, continuity
        corrected"``), ``a_only``, ``b_only``, ``both``, ``neither`` (missions).
    """
    from statsmodels.stats.contingency_tables import mcnemar

    a = np.asarray(done_a, dtype=bool).ravel()
    b = np.asarray(done_b, dtype=bool).ravel()
    if a.shape != b.shape:
        raise ValueError(f"done_a has {a.size} missions, done_b {b.size}")
    both, a_only, b_only = int((a & b).sum()), int((a & ~b).sum()), int((~a & b).sum())
    neither = int(a.size - both - a_only - b_only)
    exact = a_only + b_only < 25
    method = "exact binomial" if exact else "chi-square, continuity corrected"
    if a_only + b_only == 0:
        p, stat = 1.0, 0.0
    else:
        res = mcnemar(np.array([[both, a_only], [b_only, neither]]), exact=exact, correction=True)
        p, stat = float(res.pvalue), float(res.statistic)
    return {"p": p, "statistic": stat, "method": method, "a_only": a_only, "b_only": b_only,
            "both": both, "neither": neither}


def completion(done_a: np.ndarray, done_b: np.ndarray, n_boot: int = 2000, level: float = 0.95,
               seed: int = 0) -> dict[str, Any]:
    """Missions completed: McNemar over missions and the scenario-level difference of rates.

    Args:
        done_a: Completions of ``a`` (bool), shape ``(trials, scenarios)``.
        done_b: Completions of ``b``, paired mission by mission.
        n_boot: Bootstrap replicates.
        level: Coverage of the interval.
        seed: Seed of the resampling.

    Returns:
        ``mcnemar_p``, ``mcnemar_statistic``, ``mcnemar_method``, ``a_only``, ``b_only``, ``both``,
        ``neither`` (:func:`mcnemar_test`); ``rate_a``, ``rate_b`` (shares of missions completed);
        ``rate_diff`` (``rate_a - rate_b``, = the mean over scenarios of the per-scenario difference
        of rates; positive: ``a`` completes more) with ``rate_diff_low``, ``rate_diff_high`` (its
        two-level interval, :func:`two_level_mean`).
    """
    a, b = _grid(done_a, "done_a", bool), _grid(done_b, "done_b", bool)
    m = mcnemar_test(a, b)
    est, lo, hi = two_level_mean(a.astype(np.float64) - b, n_boot=n_boot, level=level, seed=seed)
    return {"mcnemar_p": m["p"], "mcnemar_statistic": m["statistic"], "mcnemar_method": m["method"],
            "a_only": m["a_only"], "b_only": m["b_only"], "both": m["both"], "neither": m["neither"],
            "rate_a": float(a.mean()), "rate_b": float(b.mean()), "rate_diff": est, "rate_diff_low": lo,
            "rate_diff_high": hi}


def log_ratio(steps_a: np.ndarray, steps_b: np.ndarray, done_a: np.ndarray,
              done_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``log(steps_a / steps_b)`` on the missions both sides completed (0 elsewhere) and the 0/1
    mask of those missions, both float64 of the inputs' shape ``(trials, scenarios)``."""
    sa, sb = _grid(steps_a, "steps_a"), _grid(steps_b, "steps_b")
    mask = _grid(done_a, "done_a", bool) & _grid(done_b, "done_b", bool) & (sa > 0) & (sb > 0)
    lr = np.zeros_like(sa)
    lr[mask] = np.log(sa[mask] / sb[mask])
    return lr, mask.astype(np.float64)


def time_ratio(steps_a: np.ndarray, steps_b: np.ndarray, done_a: np.ndarray, done_b: np.ndarray,
               n_boot: int = 2000, level: float = 0.95, seed: int = 0) -> dict[str, float]:
    """Time on missions both sides complete: the geometric mean of ``steps_a / steps_b``.

    Over the missions with ``done_a & done_b`` (each such mission weighs the same), the paired
    ratio of steps, summarised as ``exp(mean(log(steps_a / steps_b)))``, with a two-level interval
    (:func:`two_level_mean` of the log ratio masked to those missions, exponentiated).

    Args:
        steps_a: Steps run by ``a``, shape ``(trials, scenarios)``.
        steps_b: Steps run by ``b``, paired mission by mission.
        done_a: Completions of ``a`` (bool).
        done_b: Completions of ``b`` (bool).
        n_boot: Bootstrap replicates.
        level: Coverage of the interval.
        seed: Seed of the resampling.

    Returns:
        ``ratio`` (below 1: ``a`` is faster), ``low``, ``high`` (nan when no mission is completed by
        both), ``missions`` (how many both completed).
    """
    lr, mask = log_ratio(steps_a, steps_b, done_a, done_b)
    est, lo, hi = two_level_mean(lr, mask, n_boot=n_boot, level=level, seed=seed)
    return {"ratio": math.exp(est), "low": math.exp(lo), "high": math.exp(hi), "missions": int(mask.sum())}


def time_ratio_estimate(steps_a: np.ndarray, steps_b: np.ndarray, done_a: np.ndarray, done_b: np.ndarray) -> tuple[float, int]:
    """:func:`time_ratio`'s estimate alone (no interval: no resampling), for many comparisons at once.

    Returns:
        ``(ratio, missions)``: the geometric mean of ``steps_a / steps_b`` over the missions both
        sides complete (nan without one), and how many those are.
    """
    lr, mask = log_ratio(steps_a, steps_b, done_a, done_b)
    n = int(mask.sum())
    return (math.exp(float(lr.sum()) / n) if n else math.nan), n


def fisher_interval(r: float, n: int, level: float = 0.95) -> tuple[float, float]:
    """The interval of a Pearson correlation ``r`` over ``n`` independent pairs by Fisher's z
    (``atanh(r) +- z / sqrt(n - 3)``, back through ``tanh``); nan when ``n <= 3`` or ``r`` is nan."""
    from scipy.stats import norm

    if n <= 3 or not math.isfinite(r):
        return math.nan, math.nan
    z = math.atanh(min(max(r, -0.999999), 0.999999))
    h = float(norm.ppf(0.5 + level / 2)) / math.sqrt(n - 3)
    return math.tanh(z - h), math.tanh(z + h)


def variance_components(S: np.ndarray) -> dict[str, float]:
    """The variance of weight sets' true scores and of the noise in a score, from a crossed design.

    ``S`` holds each set's suite score in each trial, the trials common to every set (common random
    numbers), so a trial's luck shifts every set alike. A two-way analysis of variance without
    replication separates it: with ``n`` sets and ``T`` trials, ``MS_sets = T var(row means)`` and
    ``MS_resid`` the mean square of ``S - row mean - column mean + grand mean``; the sets' true
    scores vary by ``between = (MS_sets - MS_resid) / T`` and what a set's score in one trial adds
    beyond the trial's common luck is ``resid = MS_resid``. ``between`` is **not clipped at 0**: a
    negative estimate says the sets differ less than the trials can show, and is reported so.

    Args:
        S: Suite scores, shape ``(sets, trials)``, at least two of each.

    Returns:
        ``between``, ``resid`` (variances, steps squared), ``trial`` (the variance of the trials'
        common luck, ``(MS_trials - MS_resid) / n``, unclipped too), and ``reliability_T`` per
        ``T`` of 1, 2, 4, 8, 16, 32: ``between / (between + resid / T)``, the share of the
        differences between two sets' T-trial scores on common trials that is theirs (nan when
        ``between + resid / T`` is 0; negative when ``between`` is).
    """
    S = _grid(S, "S")
    n, T = S.shape
    if n < 2 or T < 2:
        raise ValueError(f"needs at least two sets and two trials, got {S.shape}")
    rows, cols, grand = S.mean(axis=1), S.mean(axis=0), float(S.mean())
    ms_sets = T * float(rows.var(ddof=1))
    ms_trials = n * float(cols.var(ddof=1))
    resid = S - rows[:, None] - cols[None, :] + grand
    ms_resid = float((resid**2).sum()) / ((n - 1) * (T - 1))
    between = (ms_sets - ms_resid) / T
    out = {"between": between, "resid": ms_resid, "trial": (ms_trials - ms_resid) / n}
    for t in (1, 2, 4, 8, 16, 32):
        den = between + ms_resid / t
        out[f"reliability_{t}"] = between / den if den != 0 else math.nan
    return out


def tost(x: np.ndarray, margin: float, alpha: float = 0.05) -> dict[str, float]:
    """The two one-sided t-tests of equivalence (Schuirmann 1987) of the mean of ``x`` to 0 within
    ``(-margin, margin)``, over independent units (an optimiser's runs, say).

    Args:
        x: The units' values, shape ``(n,)``, n at least 2.
        margin: The equivalence margin (> 0), in the units of ``x``.
        alpha: The level: equivalence holds when ``p < alpha``, which is when the ``1 - 2 alpha``
            t interval of the mean lies within the margin.

    Returns:
        ``mean``, ``low`` and ``high`` (the ``1 - 2 alpha`` t interval of the mean), ``p`` (the
        larger of the two one-sided p values; nan with fewer than two units), ``equivalent``
        (1.0 or 0.0).
    """
    from scipy.stats import t as student, ttest_1samp

    x = np.asarray(x, dtype=np.float64).ravel()
    if x.size < 2:
        return {"mean": float(x.mean()) if x.size else math.nan, "low": math.nan, "high": math.nan, "p": math.nan, "equivalent": 0.0}
    mean, se = float(x.mean()), float(x.std(ddof=1) / math.sqrt(x.size))
    if se == 0.0:  # every unit alike: equivalent exactly when that value lies within the margin
        inside = -margin < mean < margin
        return {"mean": mean, "low": mean, "high": mean, "p": 0.0 if inside else 1.0, "equivalent": float(inside)}
    p_low = float(ttest_1samp(x, -margin, alternative="greater").pvalue)
    p_high = float(ttest_1samp(x, margin, alternative="less").pvalue)
    q = float(student.ppf(1 - alpha, x.size - 1))
    p = max(p_low, p_high)
    return {"mean": mean, "low": mean - q * se, "high": mean + q * se, "p": p, "equivalent": float(p < alpha)}


def between_groups(groups: Sequence[np.ndarray]) -> dict[str, Any]:
    """Independent groups of units compared: the Kruskal-Wallis test of all of them, and the
    two-sided Mann-Whitney U test of every pair, Holm-corrected over the pairs.

    Args:
        groups: Each group's values, shape ``(n_g,)`` (an optimiser's runs, say), at least two groups.

    Returns:
        ``kruskal_p`` (1.0 when every value is alike) and ``pairs``: a list of ``(i, j, p, p_holm,
        rank_biserial)`` for groups ``i < j``, ``rank_biserial`` the rank-biserial correlation
        ``2 U / (n_i n_j) - 1`` (positive: group ``i`` tends higher).
    """
    from scipy.stats import kruskal, mannwhitneyu

    gs = [np.asarray(g, dtype=np.float64).ravel() for g in groups]
    if len(gs) < 2:
        raise ValueError("needs at least two groups")
    allv = np.concatenate(gs)
    kp = 1.0 if np.all(allv == allv[0]) else float(kruskal(*gs).pvalue)
    raw = []
    for i in range(len(gs)):
        for j in range(i + 1, len(gs)):
            res = mannwhitneyu(gs[i], gs[j], alternative="two-sided")
            raw.append((i, j, float(res.pvalue), 2 * float(res.statistic) / (gs[i].size * gs[j].size) - 1))
    adj = holm([r[2] for r in raw])
    return {"kruskal_p": kp, "pairs": [(i, j, p, float(a), rb) for (i, j, p, rb), a in zip(raw, adj)]}


def crossed_bootstrap(d: np.ndarray, n_boot: int = 2000, level: float = 0.95, seed: int = 0,
                      weight: np.ndarray | None = None, scale: np.ndarray | None = None) -> tuple[float, float, float]:
    """The mean over independent units (an optimiser's runs) of each unit's paired mean, with a
    percentile interval that resamples the units AND the missions they share.

    Every unit is compared with one evaluation of a reference on the same trials, so the
    reference's luck is common to all: resampling the units alone (a test over runs) leaves it
    out. Each replicate draws the units with replacement, and, common to them all, the scenarios
    with replacement and the trials within each drawn scenario (as :func:`two_level_bootstrap`).

    Args:
        d: Per unit, the paired values of each mission, shape ``(units, trials, scenarios)``; with
            ``weight=None`` the statistic of a unit is its mean suite difference (the sum over
            scenarios of the mean over trials), else the ratio ``sum(weight * d) / sum(weight)``
            over its missions (a masked mean: the log time ratio over missions both complete).
        n_boot: Replicates.
        level: Coverage of the interval.
        seed: Seed of the resampling.
        weight: Non-negative mission weights of ``d``'s shape, or None.
        scale: The shared reference's own missions, shape ``(trials, scenarios)``, or None: the
            statistic is then divided by the reference's mean suite score, resampled with the same
            scenarios and trials in every replicate (a share of the reference that its luck moves
            too; with ``d`` a difference from the reference, never below -1).

    Returns:
        ``(estimate, low, high)``: the mean over units of their statistics (over the reference's
        mean suite score with ``scale``), and its interval (nan with fewer than two units or
        scenarios).
    """
    d = np.asarray(d, dtype=np.float64)
    n, T, K = d.shape
    w = None if weight is None else np.asarray(weight, dtype=np.float64)

    def stat(dd: np.ndarray, ww: np.ndarray | None) -> np.ndarray:  # per unit, over its (resampled) missions
        if ww is None:
            return dd.mean(axis=1).sum(axis=1) if dd.ndim == 3 else dd.mean(axis=-2).sum(axis=-1)
        num, den = (dd * ww).sum(axis=(-2, -1)), ww.sum(axis=(-2, -1))
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(den > 0, num / den, np.nan)

    ref = None if scale is None else np.asarray(scale, dtype=np.float64)
    est = float(np.nanmean(stat(d, w)))
    if ref is not None:
        est /= float(ref.mean(axis=0).sum())
    if n < 2 or K < 2:
        return est, math.nan, math.nan
    rng = _rng(seed)
    reps = np.empty(n_boot)
    for b in range(n_boot):
        units = rng.integers(0, n, n)
        scen = rng.integers(0, K, K)
        trials = rng.integers(0, T, (T, K))  # trial t of drawn scenario k
        idx_t, idx_s = trials, np.broadcast_to(scen[None, :], (T, K))
        dd = d[units][:, idx_t, idx_s]
        ww = None if w is None else w[units][:, idx_t, idx_s]
        reps[b] = np.nanmean(stat(dd, ww))
        if ref is not None:
            reps[b] /= float(ref[idx_t, idx_s].mean(axis=0).sum())
    return (est, *_percentile(reps, level))


def benjamini_hochberg(pvalues: Sequence[float] | np.ndarray) -> np.ndarray:
    """Benjamini-Hochberg adjusted p values (``multipletests(method="fdr_bh")``): the false
    discovery rate's, for describing how many of a large family of tests are discoveries (the
    calls of a report use :func:`holm`). nan entries pass through and do not count."""
    from statsmodels.stats.multitest import multipletests

    p = np.asarray(pvalues, dtype=np.float64).ravel()
    out = np.full(p.shape, math.nan)
    ok = ~np.isnan(p)
    if ok.any():
        out[ok] = multipletests(p[ok], method="fdr_bh")[1]
    return out


def holm(pvalues: Sequence[float] | np.ndarray) -> np.ndarray:
    """Holm-adjusted p values (``statsmodels.stats.multitest.multipletests(method="holm")``).

    Args:
        pvalues: Raw p values of one family of tests, shape ``(n,)``; nan entries (tests not run)
            pass through as nan and do not count in the family.

    Returns:
        Adjusted p values, shape ``(n,)``, in the order given.
    """
    from statsmodels.stats.multitest import multipletests

    p = np.asarray(pvalues, dtype=np.float64).ravel()
    out = np.full(p.shape, math.nan)
    ok = ~np.isnan(p)
    if ok.any():
        out[ok] = multipletests(p[ok], method="holm")[1]
    return out


def _direction(total: float, scale: float) -> int:
    """-1 (a better), +1 (b better) or 0 for a suite difference, 0 within rounding of ``scale``."""
    return 0 if abs(total) <= 1e-9 * max(scale, 1.0) else (1 if total > 0 else -1)


def leave_one_out(d: np.ndarray, names: Sequence[str] | None = None, alpha: float = 0.05) -> dict[str, Any]:
    """The scenarios a finding's call hinges on.

    The call's two parts are recomputed with each scenario left out: the direction of the mean
    suite difference, scaled back to the full suite (``sum of the other scenarios' mean
    differences * scenarios / (scenarios - 1)``), and whether the scenario-level signed-rank p
    (unadjusted) is below ``alpha``. A scenario is flagged when its removal changes either part.
    (The bootstrap interval is not recomputed: the direction stands in for it.)

    Args:
        d: Paired differences ``a - b``, shape ``(trials, scenarios)`` (steps).
        names: Scenario names, ``scenarios`` of them (optional).
        alpha: Threshold of the unadjusted scenario-level p (in a Holm family, the finding's
            own Holm threshold, ``alpha / (tests left at its step)``, mirrors :func:`call` closer).

    Returns:
        ``direction`` (-1: a better, 0, +1: b better) and ``significant`` of the full suite;
        ``scaled_mean`` (per left-out scenario, steps) and ``p`` (per left-out scenario), lists of
        ``scenarios`` floats; ``flips`` (indices of the flagged scenarios) and ``flip_names`` (their
        names, when given). With one scenario nothing can be left out: the lists are empty.
    """
    return _leave_one_out_effects(scenario_effects(d), names, alpha)


def _leave_one_out_effects(m: np.ndarray, names: Sequence[str] | None, alpha: float) -> dict[str, Any]:
    """:func:`leave_one_out` from the per-scenario mean differences ``m`` (scenarios,)."""
    m = np.asarray(m, dtype=np.float64)
    K = m.size
    if names is not None and len(names) != K:
        raise ValueError(f"{len(names)} names for {K} scenarios")
    scale = float(np.abs(m).sum())
    full_dir = _direction(float(m.sum()), scale)
    full_sig = signed_rank(m)["p"] < alpha
    scaled, ps, flips = [], [], []
    if K > 1:
        keep = ~np.eye(K, dtype=bool)
        for k in range(K):
            rest = m[keep[k]]
            total = float(rest.sum()) * K / (K - 1)
            p = signed_rank(rest)["p"]
            scaled.append(total)
            ps.append(p)
            if _direction(total, scale) != full_dir or (p < alpha) != full_sig:
                flips.append(k)
    return {"direction": full_dir, "significant": bool(full_sig), "scaled_mean": scaled, "p": ps, "flips": flips,
            "flip_names": [str(names[k]) for k in flips] if names is not None else []}


def holm_leave_one_out(findings: Sequence[dict[str, Any]], p_adjusted: Sequence[float], alpha: float = 0.05) -> None:
    """Redo each finding's ``leave_one_out`` against the Holm-corrected call (in place).

    :func:`paired_finding` checks each scenario left out against ``alpha``; in a family of tests
    the call uses the Holm-adjusted p. For a finding whose raw scenario p is ``p`` and adjusted
    ``q``, the raw p that would give ``q = alpha`` is ``alpha * p / q``: that is the threshold its
    leave-one-out check uses here. A scenario is named only when leaving it out would change the
    call: a significant finding that loses its significance or the direction of its mean, or a
    finding of no difference that becomes significant (a mean that only changes sign while
    nothing is significant changes no call).

    Args:
        findings: Dicts of :func:`paired_finding` (uses ``scenario_effects``, ``names``,
            ``scenario_p``; sets ``leave_one_out`` and ``leave_one_out_alpha``).
        p_adjusted: Their Holm-adjusted scenario p values (:func:`holm`), in the same order.
        alpha: The family's level.
    """
    for f, q in zip(findings, p_adjusted):
        p = float(f["scenario_p"])
        threshold = alpha * p / float(q) if np.isfinite(q) and q > 0 else alpha
        lo = _leave_one_out_effects(np.asarray(f["scenario_effects"]), f.get("names"), threshold)
        # only what would change the call: a significant finding that loses its significance or
        # its direction; a finding of no difference that becomes significant
        scale = float(np.abs(np.asarray(f["scenario_effects"], dtype=np.float64)).sum())
        if lo["significant"]:
            keep = [k for k in lo["flips"] if lo["p"][k] >= threshold or _direction(lo["scaled_mean"][k], scale) != lo["direction"]]
        else:
            keep = [k for k in lo["flips"] if lo["p"][k] < threshold]
        lo["flips"] = keep
        lo["flip_names"] = [str(f["names"][k]) for k in keep] if f.get("names") is not None else []
        f["leave_one_out"] = lo
        f["leave_one_out_alpha"] = threshold


def _evaluation(e: Mapping[str, Any], side: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    try:
        scores, steps, done = e["scores"], e["steps"], e["done"]
    except KeyError as err:
        raise ValueError(f"evaluation {side} lacks {err}: it needs scores, steps and done") from None
    scores, steps, done = _grid(scores, f"{side}.scores"), _grid(steps, f"{side}.steps"), _grid(done, f"{side}.done", bool)
    if not scores.shape == steps.shape == done.shape:
        raise ValueError(f"evaluation {side}: scores, steps and done differ in shape")
    return scores, steps, done


def paired_finding(a: Mapping[str, Any], b: Mapping[str, Any], *, names: Sequence[str] | None = None, seed: int = 0,
                   n_boot: int = 2000, alpha: float = 0.05) -> dict[str, Any]:
    """Everything a report states about two paired evaluations of one suite (lower is better).

    All two-level intervals come from one pass of the same replicates (level ``1 - alpha``): the
    numbers of :func:`two_level_bootstrap`, :func:`two_level_mean`, :func:`completion` and
    :func:`time_ratio` called alone with this seed (to rounding).

    Args:
        a: Evaluation ``a``: ``scores`` (steps, or the penalty), ``steps`` (steps run), ``done``
            (bool), each of shape ``(trials, scenarios)``.
        b: Evaluation ``b`` of the same suite, seed and trials (paired mission by mission).
        names: Scenario names (optional), ``scenarios`` of them.
        seed: Seed of the resampling.
        n_boot: Bootstrap replicates.
        alpha: Level of the tests; intervals are ``1 - alpha``.

    Returns:
        A JSON-serialisable dict (plain floats, ints, strings and lists; undefined values nan):

        - design: ``n_trials``, ``n_scenarios``, ``names``, ``seed``, ``n_boot``, ``level``, ``alpha``;
        - the mean suite difference ``a - b`` (steps): ``mean_diff``, ``mean_diff_low``,
          ``mean_diff_high`` (two-level); ``scenario_effects`` (per-scenario mean differences);
        - tests: ``scenario_p``, ``scenario_n``, ``scenario_rank_biserial`` (across scenarios, the
          p of the call before Holm), ``trial_p``, ``trial_n``, ``trial_rank_biserial``
          (trial level), ``share_a_lower`` (share of trials with ``S_a < S_b``);
        - the median: ``median_diff`` (the trial-level median paired suite difference) with
          ``median_diff_low``, ``median_diff_high`` (two-level, median over pseudo-trials);
        - each side: ``mean_a``, ``mean_a_low``, ``mean_a_high`` (mean S, two-level), ``median_a``,
          ``median_a_low``, ``median_a_high`` (median S, distribution-free over trials,
          :func:`median_interval`), and the same for ``b``;
        - completion: ``mcnemar_p``, ``mcnemar_statistic``, ``mcnemar_method``, ``a_only``,
          ``b_only``, ``both_done``, ``neither_done``, ``completion_a``, ``completion_b``,
          ``completion_diff``, ``completion_diff_low``, ``completion_diff_high``;
        - time on missions both complete: ``time_ratio``, ``time_ratio_low``, ``time_ratio_high``,
          ``time_missions``;
        - ``leave_one_out``: the dict of :func:`leave_one_out` at ``alpha``.
    """
    sa, ta, da = _evaluation(a, "a")
    sb, tb, db = _evaluation(b, "b")
    if sa.shape != sb.shape:
        raise ValueError(f"a has shape {sa.shape}, b has {sb.shape}: not a paired design")
    T, K = sa.shape
    if names is not None and len(names) != K:
        raise ValueError(f"{len(names)} names for {K} scenarios")
    level = 1.0 - alpha
    d = sa - sb
    cdiff = da.astype(np.float64) - db
    lr, both = log_ratio(ta, tb, da, db)
    S_a, S_b, S_d = sa.sum(axis=1), sb.sum(axis=1), d.sum(axis=1)
    out: dict[str, Any] = {"n_trials": T, "n_scenarios": K, "names": None if names is None else [str(n) for n in names],
                           "seed": seed, "n_boot": n_boot, "level": level, "alpha": alpha}

    # One pass over the replicates (the replicates of the standalone functions for this seed).
    if K >= 2:
        n = T * K
        totals, meds = _resample([d, sa, cdiff, both, lr], n_boot, seed, medians=(0,))
        tot = {"d": totals[:, 0], "a": totals[:, 1], "b": totals[:, 1] - totals[:, 0], "c": totals[:, 2],
               "both": totals[:, 3], "lr": totals[:, 4]}
        with np.errstate(invalid="ignore", divide="ignore"):
            lr_reps = np.where(tot["both"] > 0, tot["lr"] / tot["both"], math.nan)
        iv = {"mean_diff": _percentile(tot["d"] / T, level), "median_diff": _percentile(meds[:, 0], level),
              "mean_a": _percentile(tot["a"] / T, level), "mean_b": _percentile(tot["b"] / T, level),
              "completion_diff": _percentile(tot["c"] / n, level), "time": _percentile(lr_reps, level)}
    else:
        iv = dict.fromkeys(("mean_diff", "median_diff", "mean_a", "mean_b", "completion_diff", "time"),
                           (math.nan, math.nan))

    out.update(mean_diff=float(S_d.mean()), mean_diff_low=iv["mean_diff"][0], mean_diff_high=iv["mean_diff"][1],
               scenario_effects=[float(v) for v in scenario_effects(d)])
    out.update(paired_tests(d))
    out["share_a_lower"] = float((S_d < 0).mean())
    out.update(median_diff=float(np.median(S_d)), median_diff_low=iv["median_diff"][0],
               median_diff_high=iv["median_diff"][1])
    for side, S in (("a", S_a), ("b", S_b)):
        med, lo, hi = median_interval(S, level)
        out.update({f"mean_{side}": float(S.mean()), f"mean_{side}_low": iv[f"mean_{side}"][0],
                    f"mean_{side}_high": iv[f"mean_{side}"][1], f"median_{side}": med, f"median_{side}_low": lo,
                    f"median_{side}_high": hi})
    m = mcnemar_test(da, db)
    out.update(mcnemar_p=m["p"], mcnemar_statistic=m["statistic"], mcnemar_method=m["method"], a_only=m["a_only"],
               b_only=m["b_only"], both_done=m["both"], neither_done=m["neither"], completion_a=float(da.mean()),
               completion_b=float(db.mean()), completion_diff=float(cdiff.mean()),
               completion_diff_low=iv["completion_diff"][0], completion_diff_high=iv["completion_diff"][1])
    n_both = int(both.sum())
    gm = math.exp(float(lr.sum()) / n_both) if n_both else math.nan
    t_lo, t_hi = (math.exp(v) for v in iv["time"]) if n_both else (math.nan, math.nan)
    out.update(time_ratio=gm, time_ratio_low=t_lo, time_ratio_high=t_hi, time_missions=n_both)
    out["leave_one_out"] = leave_one_out(d, names, alpha)
    return out


def call(finding: Mapping[str, Any], p_adjusted: float, alpha: float = 0.05, *, directed: bool = False) -> str:
    """The finding's call: "a better", "b better" or "no difference" (lower is better).

    The rule (module docstring): the two-level interval of the mean suite difference ``a - b``
    excludes 0 AND the Holm-adjusted scenario-level p is below ``alpha``; the interval's side
    gives the direction. Nothing else (median, completion, time, trial-level test) enters.

    With ``directed``, the signed-rank test must also lean the interval's way: a mean lowered by
    a few scenarios (a deadlock avoided, say) while most scenarios are worse (rank-biserial of the
    other sign) is ``"mixed"``, not a better side. The reports written before this option pass
    without it.

    Args:
        finding: A dict of :func:`paired_finding` (uses ``mean_diff_low`` and ``mean_diff_high``;
            with ``directed``, ``scenario_rank_biserial``).
        p_adjusted: Its ``scenario_p`` after :func:`holm` over the report's family.
        alpha: The threshold of ``p_adjusted``.
        directed: Ask the signed-rank test's direction to agree with the interval's.

    Returns:
        ``"a better"``, ``"b better"``, ``"no difference"`` (also when the interval or p is nan) or,
        with ``directed``, ``"mixed"``.
    """
    lo, hi = float(finding["mean_diff_low"]), float(finding["mean_diff_high"])
    if not (float(p_adjusted) < alpha):  # nan p: no call
        return "no difference"
    lean = float(finding["scenario_rank_biserial"]) if directed else 0.0
    if hi < 0:
        return "mixed" if lean > 0 else "a better"
    if lo > 0:
        return "mixed" if lean < 0 else "b better"
    return "no difference"


def unpaired_scenarios(scores_a: np.ndarray, scores_b: np.ndarray) -> dict[str, float]:
    """The unpaired counterpart, for designs that do not pair (two different suites).

    Only the simple part: the two-sided Mann-Whitney U over the per-scenario mean scores of each
    suite (each scenario one observation), and Cliff's delta. No two-level interval is offered
    for unpaired designs.

    Args:
        scores_a: Scores of ``a``, shape ``(trials_a, scenarios_a)`` (steps).
        scores_b: Scores of ``b``, shape ``(trials_b, scenarios_b)``; shapes may differ.

    Returns:
        ``U`` (for ``a``), ``p`` (1.0 when every per-scenario mean is equal), ``cliffs_delta``
        (``P(a > b) - P(a < b)`` over scenario means; negative: ``a`` scores lower, better),
        ``mean_a``, ``mean_b`` (the mean over scenarios of the per-scenario mean score, steps),
        ``n_a``, ``n_b`` (scenarios).
    """
    from scipy.stats import mannwhitneyu

    ma, mb = _grid(scores_a, "scores_a").mean(axis=0), _grid(scores_b, "scores_b").mean(axis=0)
    if np.all(ma == ma[0]) and np.all(mb == ma[0]):
        u, p = ma.size * mb.size / 2.0, 1.0
    else:
        res = mannwhitneyu(ma, mb, alternative="two-sided")
        u, p = float(res.statistic), float(res.pvalue)
    return {"U": u, "p": p, "cliffs_delta": 2.0 * u / (ma.size * mb.size) - 1.0, "mean_a": float(ma.mean()),
            "mean_b": float(mb.mean()), "n_a": int(ma.size), "n_b": int(mb.size)}
