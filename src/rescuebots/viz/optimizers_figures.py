"""The figures of the comparison of optimisers over runs (each as PNG and SVG). Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from rescuebots.viz.figures import _save, plt


def run_outcomes(stem: Path, panels: Sequence[tuple[str, dict[str, np.ndarray], str, float | None]]) -> Path:
    """Each run's outcome, a point per run and a column per optimiser, a panel per measure and
    sample (two panels a row); the median of each optimiser's runs a bar, an equivalence margin
    shaded where one is given.

    Args:
        panels: ``(title, optimiser -> outcomes (runs,) in percent, y label, margin in percent or None)``.
    """
    rows = (len(panels) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(10.4, 4.0 * rows), squeeze=False)
    rng = np.random.default_rng(0)  # the points' horizontal jitter only
    for ax, (title, groups, ylabel, margin) in zip(axes.flat, panels):
        if margin is not None:
            ax.axhspan(-margin, margin, color="C2", alpha=0.12, lw=0, label=f"equivalence margin ±{margin:g}%")
            ax.legend(fontsize=8, loc="upper right")
        ax.axhline(0, color="k", lw=0.7, ls=":")
        for k, (opt, x) in enumerate(groups.items()):
            y = np.asarray(x, dtype=np.float64)
            ax.scatter(k + rng.uniform(-0.15, 0.15, y.size), y, s=16, color=f"C{k}", alpha=0.8, lw=0)
            ax.plot([k - 0.28, k + 0.28], [np.median(y)] * 2, color="k", lw=1.6)
        ax.set_xticks(range(len(groups)), list(groups))
        ax.set_title(title, fontsize=10)
        ax.set_ylabel(ylabel, fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle("Each run's winner against the intuitive weights (below 0: better)", fontsize=11)
    return _save(fig, stem)


def fronts(stem: Path, runs: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]],
           reference: tuple[Sequence[float], Sequence[float]], hypervolumes: np.ndarray) -> Path:
    """NSGA-II's fronts, each run a colour: as chosen (hollow, dashed) and on fresh trials (filled,
    with 95% intervals in both objectives), the intuitive weights a black star; beside them each
    run's hypervolume as chosen and on the fresh trials, joined.

    Args:
        runs: Per run ``(chosen (k, 2), fresh (k, 2), S (k, 3), messages (k, 3))``: the objectives
            (mean S, messages per mission) as chosen and as scored again, and the fresh ones with
            their intervals ``(estimate, low, high)``.
        reference: The intuitive weights' ``(S, messages)``, each ``(estimate, low, high)``.
        hypervolumes: ``(runs, 2)``: as chosen, on the fresh trials.
    """
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(11.5, 4.8), gridspec_kw={"width_ratios": [3, 1]})
    cmap = plt.get_cmap("tab10")
    for k, (chosen, fresh, S, m) in enumerate(runs):
        c = cmap(k % 10)
        o = np.argsort(chosen[:, 0], kind="stable")
        ax.plot(chosen[o, 0], chosen[o, 1], ls="--", lw=0.8, color=c, marker="o", mfc="none", ms=4, alpha=0.7)
        o = np.argsort(fresh[:, 0], kind="stable")
        ax.errorbar(S[o, 0], m[o, 0], xerr=[S[o, 0] - S[o, 1], S[o, 2] - S[o, 0]], yerr=[m[o, 0] - m[o, 1], m[o, 2] - m[o, 0]],
                    color=c, marker="o", ms=4, lw=1.0, elinewidth=0.6, capsize=1.5, alpha=0.85, label=f"run {k}")
    (rs, rm) = reference
    ax.errorbar([rs[0]], [rm[0]], xerr=[[rs[0] - rs[1]], [rs[2] - rs[0]]], yerr=[[rm[0] - rm[1]], [rm[2] - rm[0]]], color="k",
                marker="*", ms=12, lw=1.2, capsize=3, label="intuitive weights", zorder=5)
    ax.set_xlabel("mean S (steps; lower is better)")
    ax.set_ylabel("messages per mission")
    ax.set_title("Fronts as chosen (hollow, dashed) and on fresh trials (filled, 95% CI)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="best")
    for k, (a, b) in enumerate(hypervolumes):
        hx.plot([0, 1], [a, b], color=cmap(k % 10), marker="o", lw=1)
    hx.set_xticks([0, 1], ["as chosen", "fresh trials"])
    hx.set_xlim(-0.3, 1.3)
    hx.set_ylabel("hypervolume (normalised)")
    hx.set_title("Each run's hypervolume", fontsize=10)
    hx.grid(alpha=0.3, axis="y")
    return _save(fig, stem)
