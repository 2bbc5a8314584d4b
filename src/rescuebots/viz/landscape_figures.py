"""The landscape report's figures (each as PNG and SVG). Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from rescuebots.viz.figures import _save, plt

_CALL_COLOURS = {"better": "C2", "worse": "C3", "no difference": "0.6"}


def _linear_to(values: np.ndarray) -> float:
    """Where a symmetric-log axis of ``values`` turns from linear to logarithmic: the median
    magnitude (at least 1), so that the many small differences stay apart and the few huge ones
    (a failed mission adds its penalty) still fit."""
    v = np.abs(np.asarray(values, dtype=np.float64))
    v = v[np.isfinite(v) & (v > 0)]
    return float(max(1.0, np.median(v))) if v.size else 1.0


def _called(ax: Any, x: np.ndarray, y: np.ndarray, calls: Sequence[str], size: float = 9) -> None:
    calls = np.asarray(calls)
    for c in ("no difference", "worse", "better"):
        m = calls == c
        if m.any():
            ax.scatter(x[m], y[m], s=size, color=_CALL_COLOURS[c], alpha=0.55 if c == "no difference" else 0.85, lw=0,
                       label=f"{c} ({int(m.sum())})")


def cosines(stem: Path, D: np.ndarray, diff: np.ndarray, calls: Sequence[str], terms: Sequence[str], reference: np.ndarray,
            reference_name: str) -> Path:
    """Each direction's mean paired difference in S against the reference (direction minus
    reference, training suite) against its cosine with each term's axis: a panel per term, the
    colour the paired, Holm-corrected call, a line through the median of each tenth of the axis.

    Args:
        D: The directions, unit vectors (n, 7).
        diff: Their mean paired differences (n,), steps.
        calls: Their calls against the reference: ``better``, ``worse`` or ``no difference``.
        terms: The seven terms' names.
        reference: The reference's direction (7,): a vertical line in each panel.
    """
    fig, axes = plt.subplots(2, 4, figsize=(14, 6.4), sharey=True)
    edges = np.linspace(-1, 1, 11)
    for t, ax in enumerate(axes.flat[:7]):
        x = D[:, t]
        _called(ax, x, diff, calls, size=7)
        mid, med = [], []
        for a, b in zip(edges[:-1], edges[1:]):
            m = (x >= a) & (x < b)
            if m.sum() >= 5:
                mid.append((a + b) / 2)
                med.append(float(np.median(diff[m])))
        ax.plot(mid, med, color="k", lw=1.4)
        ax.axhline(0, color="k", lw=0.6, ls=":")
        ax.axvline(reference[t], color="C0", lw=1, ls="--")
        ax.set_yscale("symlog", linthresh=_linear_to(diff))
        ax.set_title(terms[t], fontsize=10)
        ax.set_xlim(-1, 1)
        ax.grid(alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel(f"mean S minus {reference_name}'s (steps)")
    for ax in axes[1, :3]:
        ax.set_xlabel("direction cosine with the term")
    leg = axes.flat[7]
    leg.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], color="C0", ls="--"))
    labels.append(f"{reference_name}'s cosine")
    handles.append(plt.Line2D([], [], color="k"))
    labels.append("median by tenth of the axis")
    leg.legend(handles, labels, loc="center", fontsize=9, title="call against the reference", title_fontsize=9)
    fig.suptitle("The landscape on the training suite: each direction against the reference, by term", fontsize=11)
    return _save(fig, stem)


def transfer(stem: Path, train: np.ndarray, test: np.ndarray, calls_test: Sequence[str], marks: Sequence[tuple[str, float, float]],
             reference_name: str) -> Path:
    """Each direction's mean paired difference against the reference on the training suite (x)
    and on the held-out scenarios (y), coloured by the held-out call; named points marked.

    Args:
        train, test: Mean paired differences (n,), steps.
        calls_test: The held-out calls.
        marks: ``(label, x, y)`` points to name (the other references, the confirmed directions).
    """
    fig, ax = plt.subplots(figsize=(6.8, 5.2))
    _called(ax, train, test, calls_test)
    for k, (label, x, y) in enumerate(marks):
        ax.scatter([x], [y], marker="x" if label.startswith("paper") else "+", s=40, color="k", zorder=3)
        ax.annotate(label, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.axhline(0, color="k", lw=0.6, ls=":")
    ax.axvline(0, color="k", lw=0.6, ls=":")
    ax.set_xscale("symlog", linthresh=_linear_to(train))
    ax.set_yscale("symlog", linthresh=_linear_to(test))
    ax.set_xlabel(f"training suite: mean S minus {reference_name}'s (steps)")
    ax.set_ylabel(f"held-out scenarios: mean S minus {reference_name}'s (steps)")
    ax.set_title("Does the training landscape hold on held-out scenarios?", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title="held-out call", title_fontsize=8)
    return _save(fig, stem)


def slice_map(stem: Path, xy: np.ndarray, panels: Sequence[tuple[str, np.ndarray, float, str]], n: int,
              marks: Sequence[tuple[str, float, float]]) -> Path:
    """The slice round the best confirmed direction (the chart's centre): a heat map per measure,
    named points marked where they fall on the chart.

    Args:
        xy: Chart coordinates (n * n, 2), row by row.
        panels: ``(title, values (n * n,), centre value of the colour scale, colour-bar label)``:
            each measure's values; the colour scale is symmetric about its centre (blue below).
        n: Points on a side.
        marks: ``(label, x, y)``.
    """
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels), 5.0), squeeze=False)
    half = 1.0 / (n - 1)
    for ax, (title, values, centre, label) in zip(axes[0], panels):
        grid = np.asarray(values, dtype=np.float64).reshape(n, n)
        lim = float(np.nanmax(np.abs(grid - centre))) or 1.0
        im = ax.imshow(grid, origin="lower", extent=(-1 - half, 1 + half, -1 - half, 1 + half), cmap="RdBu_r",
                       vmin=centre - lim, vmax=centre + lim)
        fig.colorbar(im, ax=ax, label=label, shrink=0.85)
        for name, x, y in marks:
            if abs(x) <= 1 + half and abs(y) <= 1 + half:
                ax.scatter([x], [y], marker="o" if name == "centre" else "x", s=40, color="k",
                           facecolor="none" if name == "centre" else "k")
                ax.annotate(name, (x, y), fontsize=8, xytext=(4, 4), textcoords="offset points")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("toward the intuitive weights (tangent coordinate)")
    axes[0][0].set_ylabel("across the best directions' spread (tangent coordinate)")
    fig.suptitle("A slice through the best region (training suite)", fontsize=11)
    return _save(fig, stem)
