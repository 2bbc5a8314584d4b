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
