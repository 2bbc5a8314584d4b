"""What every report states, whatever the experiment: a finding (a paired comparison of two arms
over the scenarios, with its interval and its Holm-corrected p-value; :mod:`.stats`), its table
cells, the sentence naming a run's regime, tables written as CSV and Markdown, the wall time,
and the error for an experiment not stored in full."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.experiment import stats
from rescuebots.formatting import percent
from rescuebots.runs.kinds import kind as kind_of
from rescuebots.store import Store

#: The level of every test and interval.
ALPHA = 0.05


def unfinished(store: Store, key: str, kind: str, what: str) -> RescueError:
    """The error for the experiment ``key`` (of ``kind``: reproduce, compare or study) not stored in
    full (``what`` is missing), with the command that finishes it: the last one that worked on it,
    with ``--store`` and ``--resume`` (``report`` itself only reads)."""
    import shlex

    name = kind_of(kind).one
    sessions = store.sessions(key)
    if not sessions:
        return RescueError(f"its {name} is not finished ({what}); finish it with 'rescuebots {kind}', its settings, "
                           f"--store {shlex.quote(str(store.path))} and --resume", source=str(store.path))
    cmd = " ".join(sessions[-1]["command"].split())
    try:
        words = shlex.split(cmd)
    except ValueError:
        words = cmd.split()
    if "--store" not in words and not any(w.startswith("--store=") for w in words):
        cmd += f" --store {shlex.quote(str(store.path))}"
    if "--resume" not in words:
        cmd += " --resume"
    return RescueError(f"its {name} is not finished ({what}); finish it with '{cmd}'", source=str(store.path))


def wall_text(wall_s: float, sessions: int) -> str:
    """``1,234 s of wall time in 2 sessions``: what a report says of the time its experiment took."""
    return f"{wall_s:,.0f} s of wall time in {sessions} session{'s' if sessions != 1 else ''}"


def write_table(path: Path, header: list[str], rows: list[list[Any]]) -> str:
    """Write a table as CSV and Markdown; returns the Markdown."""
    with open(path.with_suffix(".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)

    def cell(v: Any) -> str:
        return f"{v:,.2f}" if isinstance(v, float) else str(v)

    md = "| " + " | ".join(header) + " |\n| " + " | ".join("---" for _ in header) + " |\n"
    md += "".join("| " + " | ".join(cell(v) for v in r) + " |\n" for r in rows)
    path.with_suffix(".md").write_text(md)
    return md


@dataclass
class Finding:
    """One paired comparison of the report: ``first`` against ``second`` on one suite in one regime."""

    kind: str  # "paper" (one of the paper's findings) or "decision" (conflict resolution taken apart)
    regime: str
    tag: str
    name: str  # the figure (Figure 3 ...) or the decision's label
    first: str
    second: str
    text: str
    result: dict[str, Any]
    p_adjusted: float = float("nan")
    directed: bool = False  # the call asks the signed-rank test to lean the interval's way (else "mixed"; stats.call)

    @property
    def call(self) -> str:
        """What the data say: ``first better``, ``second better`` or ``no difference`` (Holm-corrected;
        with ``directed``, also ``mixed``: :func:`rescuebots.experiment.stats.call`)."""
        c = stats.call(self.result, self.p_adjusted, alpha=ALPHA, directed=self.directed)
        return {"a better": "first better", "b better": "second better"}.get(c, c)


def signed_text(v: float) -> str:
    return "nan" if not np.isfinite(v) else f"{v:+,.0f}"


def interval_text(lo: float, hi: float) -> str:
    return f"[{signed_text(lo)}, {signed_text(hi)}]"


def holm_adjust(family: list[Finding]) -> list[Finding]:
    """Set every finding's ``p_adjusted``: its scenario-level p, Holm-corrected over ``family``
    (a report's whole family of tests, :func:`rescuebots.experiment.stats.holm`), and redo its
    leave-one-scenario-out check against the corrected call (:func:`~rescuebots.experiment.stats.holm_leave_one_out`)."""
    adjusted = stats.holm([f.result["scenario_p"] for f in family])
    for f, p in zip(family, adjusted):
        f.p_adjusted = float(p)
    stats.holm_leave_one_out([f.result for f in family], adjusted, ALPHA)
    return family


def finding_cells(f: Finding) -> list[Any]:
    """A finding's cells under ``FINDING_HEADER[5:]`` (from the medians of S to the call): the
    columns every report's comparison table shares."""
    r = f.result
    flips = r["leave_one_out"]["flip_names"]
    eff = np.asarray(r["scenario_effects"])
    return [round(r["median_a"], 1), round(r["median_b"], 1), round(r["mean_a"], 1), round(r["mean_b"], 1),
            signed_text(r["median_diff"]), interval_text(r["median_diff_low"], r["median_diff_high"]),
            signed_text(r["mean_diff"]), interval_text(r["mean_diff_low"], r["mean_diff_high"]),
            f"{int((eff < 0).sum())} / {int((eff > 0).sum())}",
            f"{r['scenario_p']:.3g}", f"{f.p_adjusted:.3g}", f"{r['trial_p']:.3g}",
            f"{percent(r['completion_a'])} / {percent(r['completion_b'])}", f"{r['mcnemar_p']:.3g}",
            "nan" if not np.isfinite(r["time_ratio"]) else f"{r['time_ratio']:.3f} [{r['time_ratio_low']:.3f}, {r['time_ratio_high']:.3f}]",
            ", ".join(flips) if flips else "none", f.call]


FINDING_HEADER = ["regime", "suite", "comparison", "first", "second", "median S (first)", "median S (second)", "mean S (first)",
                  "mean S (second)", "median paired difference (trials)", "95% CI (two-level)", "mean paired difference",
                  "95% CI (two-level)", "scenarios where first / second is better", "signed-rank p across scenarios",
                  "Holm-adjusted p", "signed-rank p across trials (for comparison)", "missions completed (first / second)",
                  "McNemar p", "time ratio on missions both complete [95% CI]", "leave-one-scenario-out: the call flips without",
                  "call"]


def regime_sentence(settings: dict[str, Any]) -> str:
    """The report's line naming the regime its results hold in (MODEL.md 17): the stored one, or
    ``extended`` for an experiment stored before regimes were named, said so."""
    from rescuebots.errors import RescueError
    from rescuebots.scenarios.regimes import get_regime, stored_regime

    name = stored_regime(settings)
    try:
        reg = get_regime(name)
        what = reg.summary + "".join(f"; {k} {'none' if v is None else v}" for k, v in reg.settings.items())
    except RescueError:  # a regime this version does not know
        what = "a regime this version of rescuebots does not know"
    legacy = "recorded before regimes were named; " if "regime" not in settings else ""
    return f"Regime **{name}** ({legacy}{what}): every result below holds in this regime (MODEL.md 17)."


def scenario_floor(n_scenarios: int) -> str:
    """A sentence for suites too small for the test across scenarios to reach ``ALPHA`` (its
    smallest two-sided p is 2 / 2^n), else the empty string."""
    if 2.0 / 2**n_scenarios < ALPHA:
        return ""
    return (f" With {n_scenarios} scenario{'s' if n_scenarios != 1 else ''} the signed-rank test across scenarios cannot give "
            f"p below {2.0 / 2**n_scenarios:.3g}, so no comparison here can hold, whatever the trials say.")
