"""The report's figures, each written as PNG and SVG. Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "rescuebots"  # stable ids in SVG files: the same data, the same bytes
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig: "plt.Figure", stem: Path) -> Path:
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=110)
    fig.savefig(stem.with_suffix(".svg"), metadata={"Date": None})  # no date: a rebuilt report is byte-identical
    plt.close(fig)
    return stem.with_suffix(".png")


def score_by_generation(stem: Path, histories: Sequence[Sequence[float]], best_index: int) -> Path:
    """Best score by generation of each GA run (Figure 2)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, h in enumerate(histories):
        ax.plot(range(len(h)), h, color="C0" if i == best_index else "0.7", lw=2.2 if i == best_index else 0.9, marker="o", ms=3)
    ax.set_xlabel("generation")
    ax.set_ylabel("best suite score S of the generation")
    ax.set_title("Figure 2: improvement in scores as the GA progresses")
    ax.grid(alpha=0.3)
    return _save(fig, stem)


def trial_scores(stem: Path, a: np.ndarray, b: np.ndarray, label_a: str, label_b: str, title: str) -> Path:
    """Trial scores of two evaluations, trial by trial (Figures 3 to 5)."""
    fig, ax = plt.subplots(figsize=(8, 4))
    t = np.arange(len(a))
    ax.plot(t, a, ".", ms=3, color="C3", label=f"{label_a} (median {np.median(a):,.0f})")
    ax.plot(t, b, ".", ms=3, color="C0", label=f"{label_b} (median {np.median(b):,.0f})")
    ax.set_xlabel("trial")
    ax.set_ylabel("suite score S")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, stem)


def weight_trend(stem: Path, values: Sequence[float], title: str) -> Path:
    """One weight's best value across the GA runs (Figures 6 to 11, and obstacles)."""
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.bar(np.arange(1, len(values) + 1), values, color=["C0" if v >= 0 else "C3" for v in values])
    ax.axhline(0, color="k", lw=0.8)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xlabel("GA run")
    ax.set_ylabel("best weight")
    ax.set_title(title, fontsize=10)
    return _save(fig, stem)
