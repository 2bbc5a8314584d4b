"""The study report's figures (each as PNG and SVG). Plain data in, files out."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from rescuebots.formatting import level_text, percent
from rescuebots.viz.figures import _save, plt


def _level(v: Any, factor: str | None = None) -> str:
    return level_text(v, factor)


def factor_figure(stem: Path, factor: str, series: Sequence[tuple[str, Sequence[dict[str, Any]]]]) -> Path:
    """Median mission time, completion and median messages (each with its 95% interval) against the
    levels of one factor, a line per combination of the other factors."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.1))
    for k, (label, rows) in enumerate(series):
        x = np.arange(len(rows))
        for ax, (m, scale) in zip(axes, (("time", 1.0), ("completed", 100.0), ("messages", 1.0))):
            y = np.array([r[m] for r in rows]) * scale
            lo = np.array([r[f"{m}_low"] for r in rows]) * scale
            hi = np.array([r[f"{m}_high"] for r in rows]) * scale
            # a bootstrap interval of a median may sit beside it (ties): the bars never go negative
            ax.errorbar(x + 0.04 * (k - (len(series) - 1) / 2), y, yerr=[np.maximum(y - lo, 0), np.maximum(hi - y, 0)], marker="o", ms=4, capsize=3, color=f"C{k}",
                        label=label)
    labels = [_level(r[factor], factor) for r in series[0][1]]
    for ax, title in zip(axes, ("median mission time (steps; lower is better)", "missions completed (%)", "median messages per mission")):
        ax.set_xticks(np.arange(len(labels)))
        ax.set_xticklabels(labels, rotation=30 if max(len(t) for t in labels) > 6 else 0, fontsize=8)
        ax.set_xlabel(factor)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    if len(series) > 1 or series[0][0] != "all":
        axes[-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
    return _save(fig, stem, outside=True)


def speedup_figure(stem: Path, rows: Sequence[dict[str, Any]], fit: dict[str, float] | None) -> Path:
    """Speed-up T(N0)/T(N) and efficiency against team size, with the fitted scalability law."""
    n = np.array([r["N"] for r in rows], dtype=np.float64)
    sp = np.array([r["speedup"] for r in rows])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.1))
    a1.plot(n, sp, "o", color="C0", label="measured (median mission time)")
    a1.plot(n, n / n[0], ":", color="0.5", label="linear")
    if fit is not None:
        g = np.linspace(1, n.max(), 300)
        a1.plot(g, g / (1 + fit["sigma"] * (g - 1) + fit["kappa"] * g * (g - 1)), "-", color="C1",
                label=f"USL fit: sigma {fit['sigma']:.3f}, kappa {fit['kappa']:.2e}")
    a1.set_ylim(0, max(sp.max() * 1.3, 1.5))
    a1.set_xlabel("robots N")
    a1.set_ylabel(f"speed-up T({int(n[0])}) / T(N)")
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3)
    a2.plot(n, [r["efficiency"] for r in rows], "o-", color="C2")
    a2.set_xlabel("robots N")
    a2.set_ylabel("efficiency (speed-up per robot)")
    a2.grid(alpha=0.3)
    for ax in (a1, a2):
        if n.max() / max(n.min(), 1) > 20:
            ax.set_xscale("log")
    return _save(fig, stem)


def composition_heatmap(stem: Path, rows: Sequence[dict[str, Any]], team: dict[str, Any]) -> Path:
    """Median mission time over the shares of the first two robot types of the compositions
    (the third share is what is left), and the share of missions completed in each cell."""
    from rescuebots.scenarios.generator import ROBOT_TYPES

    comps = [r["team.composition"] for r in rows]
    types = [t for t in ROBOT_TYPES if t in comps[0]]
    a, b = types[0], types[1]
    xs = sorted({round(c.get(a, 0.0), 6) for c in comps})
    ys = sorted({round(c.get(b, 0.0), 6) for c in comps})
    grid = np.full((len(ys), len(xs)), np.nan)
    done = np.full((len(ys), len(xs)), np.nan)
    for r, c in zip(rows, comps):
        i, j = ys.index(round(c.get(b, 0.0), 6)), xs.index(round(c.get(a, 0.0), 6))
        grid[i, j], done[i, j] = r["time"], r["completed"]
    fig, ax = plt.subplots(figsize=(6.8, 5.4))
    im = ax.imshow(grid, origin="lower", cmap="viridis_r", aspect="auto")
    for i in range(len(ys)):
        for j in range(len(xs)):
            if not np.isnan(grid[i, j]):
                ax.text(j, i, f"{grid[i, j]:,.0f}\n{percent(done[i, j])}", ha="center", va="center", fontsize=7,
                        color="white" if grid[i, j] > np.nanmedian(grid) else "black")
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels([f"{v:g}" for v in xs])
    ax.set_yticks(range(len(ys)))
    ax.set_yticklabels([f"{v:g}" for v in ys])
    rest = ", ".join(t for t in types[2:]) or "none"
    ax.set_xlabel(f"share of {a}")
    ax.set_ylabel(f"share of {b}")
    lead = " + 1 lead all-rounder" if team and team.get("lead") else ""
    ax.set_title(f"median mission time (and completed); the rest: {rest}{lead}", fontsize=9)
    fig.colorbar(im, ax=ax, label="median mission time (steps)")
    return _save(fig, stem)


def failures_figure(stem: Path, rows: Sequence[dict[str, Any]]) -> Path:
    """Completion, time lost and effectiveness against the number of robots failing."""
    k = [r["k"] for r in rows]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.9))
    c = np.array([r["completed"] for r in rows]) * 100
    axes[0].errorbar(k, c, yerr=[np.maximum(c - 100 * np.array([r["completed_low"] for r in rows]), 0),
                                 np.maximum(100 * np.array([r["completed_high"] for r in rows]) - c, 0)], marker="o", capsize=3)
    axes[0].set_ylabel("missions completed (%)")
    lost = np.array([r["lost"] for r in rows])
    axes[1].errorbar(k, lost, yerr=[np.maximum(lost - np.array([r["lost_low"] for r in rows]), 0),
                                    np.maximum(np.array([r["lost_high"] for r in rows]) - lost, 0)], marker="o", capsize=3, color="C1")
    axes[1].set_ylabel("time lost per mission (mean paired, steps)")
    axes[2].plot(k, [r["effectiveness"] for r in rows], "o-", color="C2")
    axes[2].set_ylabel("effectiveness (1: fault-free)")
    for ax in axes:
        ax.set_xlabel("robots failing k")
        ax.grid(alpha=0.3)
    return _save(fig, stem)
