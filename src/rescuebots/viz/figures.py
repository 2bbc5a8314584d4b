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
                        title: str = "Figure 2: the GA's best score by generation", stopping: str = "") -> Path:
    """Figure 2: each GA run's score by generation, the run of Table 2 in bold.

    Args:
        histories: Per run, one score per generation: the best validated score so far (with
            ``validated``), or the generation's best training score (the paper's GA).
        best_index: The run of Table 2.
        validated: Which of the two the histories are (the axis and the note say it).
        stopping: A line saying how the runs ended (e.g. how often the paper's stopping rule fired).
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
    ax.set_title(f"{title}\n{note}" + (f"\n{stopping}" if stopping else ""), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return _save(fig, stem, outside=True)


def paired_scores(stem: Path, first: np.ndarray, second: np.ndarray, label_first: str, label_second: str, title: str, *,
                  penalised_first: np.ndarray, penalised_second: np.ndarray, scenario_diff: np.ndarray,
                  scenario_names: Sequence[str]) -> Path:
    """Figures 3 to 5: two evaluations on the same trials, the finding's better side first.

    Left: the empirical distribution (ECDF) of the paired differences ``first - second`` in suite
    score S, on a linear axis, over the trials in which neither side had a failed (penalised)
    mission; the trials in which a penalty entered either side are counted apart in the legend (a
    penalty moves S by tens of thousands and would hide every other difference). Right: the mean
    paired difference in each scenario (the unit of inference), sorted, with zero marked.

    Args:
        first, second: Suite scores S by trial, shape (trials,); lower is better.
        penalised_first, penalised_second: Whether some mission of the trial failed, (trials,).
        scenario_diff: Per-scenario mean paired difference ``first - second`` (steps), (scenarios,).
        scenario_names: The scenarios' names, (scenarios,).
    """
    a = np.asarray(first, dtype=np.float64)
    b = np.asarray(second, dtype=np.float64)
    pa, pb = np.asarray(penalised_first, dtype=bool), np.asarray(penalised_second, dtype=bool)
    clean = ~(pa | pb)
    fig, (ax, sx) = plt.subplots(1, 2, figsize=(10.5, 4.6), gridspec_kw={"width_ratios": [1.1, 1]})
    d = np.sort((a - b)[clean])
    if d.size:
        ax.step(d, np.arange(1, d.size + 1) / d.size, where="post", color="C0", lw=1.6,
                label=f"{d.size} trials without a failed mission on either side")
        med = float(np.median(d))
        ax.axvline(med, color="C1", lw=1.4, label=f"their median difference {med:+,.0f}")
    ax.axvline(0, color="k", lw=0.8)
    for n, what in ((int((pa & ~pb).sum()), "a failed mission on the first side only"),
                    (int((pb & ~pa).sum()), "a failed mission on the second side only"),
                    (int((pa & pb).sum()), "failed missions on both sides")):
        ax.plot([], [], " ", label=f"{n} trials with {what} (not drawn)")
    ax.set_xlabel("paired difference in S, first - second (steps; < 0: the first is better)", fontsize=8)
    ax.set_ylabel("share of those trials at or below")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", frameon=False)
    sd = np.asarray(scenario_diff, dtype=np.float64)
    order = np.argsort(sd, kind="stable")
    y = np.arange(sd.size)
    sx.barh(y, sd[order], color=["C0" if v < 0 else "C3" if v > 0 else "0.6" for v in sd[order]], height=0.8)
    sx.axvline(0, color="k", lw=0.8)
    if sd.size <= 60:
        sx.set_yticks(y)
        sx.set_yticklabels([scenario_names[i] for i in order], fontsize=5 if sd.size > 20 else 7)
    else:
        sx.set_yticks([])
    sx.set_xlabel("mean paired difference in each scenario, first - second (steps)", fontsize=8)
    sx.set_title(f"by scenario: first better in {int((sd < 0).sum())}, second in {int((sd > 0).sum())}, "
                 f"equal in {int((sd == 0).sum())}", fontsize=8)
    sx.grid(alpha=0.3, axis="x")
    fig.suptitle(f"{title}\nfirst: {label_first}; second: {label_second}", fontsize=9)
    fig.tight_layout()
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
