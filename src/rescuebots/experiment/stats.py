"""The statistics the paper lacks: bootstrap intervals, the Mann-Whitney U test, an effect size, and
the paired (Wilcoxon signed-rank) test for evaluations scored on the same trials."""

from __future__ import annotations

import numpy as np


def bootstrap_median(x: np.ndarray, n_boot: int = 2000, level: float = 0.95, seed: int = 0) -> tuple[float, float, float]:
    """The median of ``x`` and a percentile bootstrap interval (seeded, so reports repeat).

    Returns:
        ``(median, low, high)``.
    """
    x = np.asarray(x, dtype=np.float64)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    meds = np.median(x[rng.integers(0, x.size, size=(n_boot, x.size))], axis=1)
    a = (1.0 - level) / 2.0
    return float(np.median(x)), float(np.quantile(meds, a)), float(np.quantile(meds, 1.0 - a))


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
