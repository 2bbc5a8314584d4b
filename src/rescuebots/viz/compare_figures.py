"""The comparison report's figures (each as PNG and SVG). Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

from rescuebots.viz.figures import _save, plt


def score_against_loss(stem: Path, rows: Sequence[dict[str, Any]], arms: Sequence[str], ranges: Sequence[float | None],
                       losses: Sequence[float]) -> Path:
    """Median suite score S (with its interval) against message loss, one line per arm, one panel per range."""
    fig, axes = plt.subplots(1, len(ranges), figsize=(5.5 * len(ranges), 4), squeeze=False, sharey=True)
    for ax, crange in zip(axes[0], ranges):
        for k, arm in enumerate(arms):
            rs = sorted((r for r in rows if r["arm"] == arm and r["range"] == crange), key=lambda r: r["loss"])
            x = [100 * r["loss"] for r in rs]
            y = [r["median"] for r in rs]
            err = [[r["median"] - r["low"] for r in rs], [r["high"] - r["median"] for r in rs]]
            full_info = arm.startswith("oracle")
            ax.errorbar(x, y, yerr=err, marker="o", ms=4, capsize=3, color=f"C{k}", ls="--" if full_info else "-",
                        label=f"{arm} (full information)" if full_info else arm)
        ax.set_title("global messaging" if crange is None else f"communication range {crange:g}", fontsize=10)
        ax.set_xlabel("message loss (%)")
        ax.set_xticks([100 * v for v in losses])
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("median suite score S (lower is better)")
    axes[0][-1].legend(fontsize=8)
    return _save(fig, stem)


def messages_against_score(stem: Path, rows: Sequence[dict[str, Any]], arms: Sequence[str], n_scenarios: int) -> Path:
    """Messages broadcast per mission against median S, a point per arm and condition."""
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for k, arm in enumerate(arms):
        rs = [r for r in rows if r["arm"] == arm]
        ax.scatter([r["messages"] / n_scenarios for r in rs], [r["median"] for r in rs], color=f"C{k}", s=22,
                   marker="x" if arm.startswith("oracle") else "o", label=f"{arm} (full information)" if arm.startswith("oracle") else arm)
    ax.set_xlabel("messages broadcast per mission")
    ax.set_ylabel("median suite score S")
    ax.set_title("What the messages buy", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, stem)


def differences(stem: Path, rows: Sequence[dict[str, Any]], arms: Sequence[str], conditions: Sequence[str], reference: str) -> Path:
    """Each arm's mean paired difference in S against the reference (arm minus reference, with its
    two-level 95% interval), one marker per condition, a row per arm; filled where the paired,
    Holm-corrected call is a difference.

    Args:
        rows: One per (arm, condition): ``arm``, ``condition``, ``mean_diff``, ``low``, ``high``, ``called`` (bool).
        arms: The arms compared with the reference, top to bottom.
        conditions: The conditions' labels, in order (a colour and marker each).
    """
    fig, ax = plt.subplots(figsize=(7.5, 0.55 * len(arms) * max(1, len(conditions)) / 3 + 1.8))
    markers = "osD^vP*Xh<>p"
    k = len(conditions)
    for i, arm in enumerate(arms):
        for c, label in enumerate(conditions):
            r = next((x for x in rows if x["arm"] == arm and x["condition"] == label), None)
            if r is None:
                continue
            y = i + (c - (k - 1) / 2) * 0.8 / max(k, 1)
            ax.errorbar([r["mean_diff"]], [y], xerr=[[r["mean_diff"] - r["low"]], [r["high"] - r["mean_diff"]]],
                        marker=markers[c % len(markers)], ms=5, capsize=2, color=f"C{c}", lw=1,
                        mfc=f"C{c}" if r["called"] else "white", label=label if i == 0 else None)
    ax.axvline(0.0, color="0.3", lw=0.8)
    ax.set_yticks(range(len(arms)))
    ax.set_yticklabels([f"{a} (full information)" if a.startswith("oracle") else a for a in arms], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel(f"mean paired difference in S, arm minus {reference} (below 0: the arm is better)")
    ax.set_title("Against the reference, paired by mission (filled: a difference after Holm)", fontsize=10)
    ax.grid(alpha=0.3, axis="x")
    ax.legend(fontsize=7, loc="best")
    return _save(fig, stem)
