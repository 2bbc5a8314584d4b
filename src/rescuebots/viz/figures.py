"""The report's figures, each written as PNG and SVG. Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "rescuebots"  # stable ids in SVG files: the same data, the same bytes
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig: "plt.Figure", stem: Path, tight: bool = True, outside: bool = False) -> Path:
    """Write ``fig`` as PNG and SVG; ``outside``: a legend lies outside the axes (keep it in the file)."""
    if tight:
        fig.tight_layout()
    box = {"bbox_inches": "tight"} if outside else {}
    fig.savefig(stem.with_suffix(".png"), dpi=110, **box)
    fig.savefig(stem.with_suffix(".svg"), metadata={"Date": None}, **box)  # no date: a rebuilt report is byte-identical
    plt.close(fig)
    return stem.with_suffix(".png")


def score_by_generation(stem: Path, histories: Sequence[Sequence[float]], best_index: int, *, validated: bool,
                        title: str = "Figure 2: the GA's best score by generation") -> Path:
    """Figure 2: each GA run's score by generation, the run of Table 2 in bold.

    Args:
        histories: Per run, one score per generation: the best validated score so far (with
            ``validated``), or the generation's best training score (the paper's GA).
        best_index: The run of Table 2.
        validated: Which of the two the histories are (the axis and the note say it).
    """
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    for i, h in enumerate(histories):
        if i != best_index:
            ax.plot(range(len(h)), h, color="0.65", lw=0.9, marker="o", ms=2.5, label="other runs" if i == (1 if best_index == 0 else 0) else None)
    h = histories[best_index]
    ax.plot(range(len(h)), h, color="C0", lw=2.2, marker="o", ms=3.5, label=f"run {best_index + 1} (Table 2)")
    ax.set_xlabel("generation")
    ax.xaxis.get_major_locator().set_params(integer=True)
    if validated:
        ax.set_ylabel("best validated suite score S so far\n(lower is better)")
        note = "each generation's champion scored on the same validation batch of fresh trials"
    else:
        ax.set_ylabel("best suite score S of the generation\n(lower is better)")
        note = "each point is measured on that generation's own fresh trials (one per weight set): noise, not only progress"
    ax.set_title(f"{title}\n{note}", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return _save(fig, stem, outside=True)


def paired_scores(stem: Path, a: np.ndarray, b: np.ndarray, label_a: str, label_b: str, title: str) -> Path:
    """Figures 3 to 5: two evaluations on the same trials, shown as pairs.

    Left, one point per trial (``a`` across, ``b`` up) on log axes, so that the penalty of a failed
    mission does not flatten the rest; below the diagonal, ``b`` scored lower (better). Right, the
    paired differences ``b - a`` on a symmetric log axis, with their median.
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(10, 4.6), gridspec_kw={"width_ratios": [1, 1.25]})
    lo, hi = min(a.min(), b.min()) * 0.95, max(a.max(), b.max()) * 1.05
    better = b < a
    ax.plot(a[better], b[better], ".", ms=3, color="C0", label=f"{label_b} lower ({better.sum()} trials)")
    ax.plot(a[~better], b[~better], ".", ms=3, color="C3", label=f"{label_b} not lower ({(~better).sum()} trials)")
    ax.plot([lo, hi], [lo, hi], color="k", lw=0.8, label="equal")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter, NullLocator

    ticks = sorted({float(f"{t:.2g}") for t in np.geomspace(lo, hi, 5)})
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(FixedLocator(ticks))
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))
        axis.set_minor_locator(NullLocator())
        axis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(f"first: {label_a}\nsuite score S (log)", fontsize=8)
    ax.set_ylabel(f"second: {label_b}\nsuite score S (log)", fontsize=8)
    ax.grid(alpha=0.3, which="both")
    d = b - a
    span = max(1.0, float(np.abs(d).max()))
    edges = np.concatenate([-np.geomspace(span, 100, 12), np.linspace(-100, 100, 9)[1:-1], np.geomspace(100, span, 12)])
    hx.hist(d, bins=np.unique(edges), color="0.55")
    hx.set_xscale("symlog", linthresh=100)
    med = float(np.median(d))
    hx.axvline(0, color="k", lw=0.8)
    hx.axvline(med, color="C1", lw=1.6, label=f"median difference {med:+,.0f}")
    hx.set_xlabel("paired difference, second - first (symmetric log; < 0: second better)", fontsize=8)
    hx.set_ylabel("trials")
    hx.yaxis.get_major_locator().set_params(integer=True)
    fig.suptitle(title, fontsize=10)
    handles = ax.get_legend_handles_labels()[0] + hx.get_legend_handles_labels()[0]
    labels = ax.get_legend_handles_labels()[1] + hx.get_legend_handles_labels()[1]
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    return _save(fig, stem, tight=False, outside=True)


def weight_runs(stem: Path, panels: Sequence[tuple[str, Sequence[float], bool]], title: str) -> Path:
    """Figures 6 to 12: one weight's value in each GA run's winner, one panel per setting.

    Args:
        panels: ``(setting, values by run, used)``; a weight the setting never uses is drawn grey
            and hatched and marked as such: its values are arbitrary, not findings.
    """
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4), squeeze=False)
    for ax, (setting, values, used) in zip(axes[0], panels):
        x = np.arange(1, len(values) + 1)
        v = np.asarray(values, dtype=np.float64)
        from matplotlib.patches import Patch

        if used:
            ax.bar(x, v, color=["C0" if y >= 0 else "C3" for y in v])
            keys = [Patch(color="C0", label="positive"), Patch(color="C3", label="negative")]
        else:
            ax.bar(x, v, color="0.8", hatch="//", edgecolor="0.5")
            keys = [Patch(facecolor="0.8", hatch="//", edgecolor="0.5", label="never used: arbitrary")]
            ax.text(0.5, 0.5, "not used in this setting\n(equation 3 has no such term)", transform=ax.transAxes, ha="center",
                    va="center", fontsize=8, color="0.25", bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "0.7"})
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylim(-1.05, 1.05)
        ax.set_xticks(x)
        ax.set_xlabel("GA run")
        ax.set_ylabel("weight of the run's winner")
        ax.set_title(setting, fontsize=9)
        ax.legend(handles=keys, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=2, frameon=False)
    fig.suptitle(title, fontsize=10)
    return _save(fig, stem, outside=True)


def validated_by_budget(stem: Path, curves: dict[str, list[tuple[np.ndarray, np.ndarray]]]) -> Path:
    """Best validated S against simulated missions, per optimiser (each run a line).

    Args:
        curves: Optimiser -> per run ``(missions simulated so far, best validated S so far)``.
    """
    fig, ax = plt.subplots(figsize=(8, 4.4))
    for i, (name, runs) in enumerate(curves.items()):
        for k, (x, y) in enumerate(runs):
            ax.plot(x, y, color=f"C{i}", lw=1.4, alpha=0.85, marker="o", ms=2, label=name if k == 0 else None)
    ax.set_xlabel("missions simulated (training and validation)")
    ax.set_ylabel("best validated suite score S so far\n(lower is better)")
    ax.set_title("Optimisers at equal budget, with conflict resolution (one line per run)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return _save(fig, stem, outside=True)


def pareto_front(stem: Path, runs: Sequence[tuple[np.ndarray, np.ndarray]], names: Sequence[str]) -> Path:
    """NSGA-II's last generation per run (grey) and its first front (coloured), two objectives.

    Args:
        runs: Per run ``(objectives of the last generation (n, 2), mask of its first front (n,))``.
        names: The two objectives' axis labels.
    """
    fig, ax = plt.subplots(figsize=(7, 4.4))
    for k, (F, front) in enumerate(runs):
        ax.plot(F[~front, 0], F[~front, 1], "o", ms=3, color="0.7", label="dominated (last generation)" if k == 0 else None)
        order = np.argsort(F[front, 0])
        ax.plot(F[front, 0][order], F[front, 1][order], "-o", ms=4, color=f"C{k}", label=f"run {k + 1}: first front")
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_title("NSGA-II: the trade-off found (both lower is better)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return _save(fig, stem, outside=True)
