"""The report of a study, built from the store alone (``rescuebots study``).

Writes ``report.md`` (figures embedded), ``tables/`` (Markdown and CSV) and ``figures/`` (PNG and
SVG), all at once (:func:`rescuebots.fileio.write_folder`): a failed report leaves no half-written
one, and a folder holding anything this program did not write is refused, untouched.

Per cell, pooled over its missions (trials x scenarios): the median mission time (the mission's
score: steps to deliver every part, or the penalty) with its 95% interval from order statistics
(:func:`rescuebots.experiment.stats.median_interval`), the share of missions completed with a 95%
Wilson interval, and the median messages broadcast per mission with its 95% interval; and the
measures the study asks for. A figure per factor, a table of
every cell, the study's own analysis (team size, composition, failures) and the answer in words.

Every cell runs the same missions (the same scenarios by name and order, one seed, the same
trials: common random numbers), so cells pair mission by mission, team factors included (a
rebuilt team stands on the same sites with the same luck; the team is what the factor varies).
Each level of a factor is compared with the factor's reference level (:func:`reference`) on the
lines the answer speaks of (:func:`_lines`), paired with the scenario as the unit of inference
(:func:`rescuebots.experiment.stats.paired_finding`, MODEL.md 18), and the study's whole family of
those comparisons is Holm-corrected together (:func:`study_findings`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.engine.api import FAILURE_CAUSES
from rescuebots.experiment import stats
from rescuebots.experiment.findings import (
    ALPHA,
    FINDING_HEADER,
    Finding,
    finding_cells,
    holm_adjust,
    interval_text,
    regime_sentence,
    scenario_floor,
    wall_text,
    write_table,
)
from rescuebots.experiment.stats import median_interval
from rescuebots.experiment.study.design import cell_label, cells, factor_names
from rescuebots.experiment.study.runner import Cell, load_cells
from rescuebots.formatting import level_text, percent
from rescuebots.runs.kinds import find_experiment
from rescuebots.store import Store


@dataclass
class StudyData:
    """What the report shows, read from the store."""

    key: str
    settings: dict[str, Any]
    cells: list[Cell]
    parts: np.ndarray  # parts per scenario (S,)
    robots: list[np.ndarray] = field(default_factory=list)  # robots per scenario, per cell
    rows: dict[int, dict[str, Any]] = field(default_factory=dict)  # each cell's measures, once (see cell_row)
    names: list[str] = field(default_factory=list)  # the scenarios, in order (the same in every cell)
    family: dict[tuple[str, str, str], Finding] | None = None  # (factor, line, level) -> its comparison (see study_findings)
    wall_s: float = 0.0
    sessions: int = 0
    versions: dict[str, str] = field(default_factory=dict)


def load_study_data(store: Store, key: str | None = None) -> StudyData:
    """Read the study ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished study, or several and no key.
    """
    from rescuebots.experiment.study.design import team_size

    key = find_experiment(store, "study", key)
    settings = store.experiments("study")[key]
    base = store.suite(settings["suite_hash"])
    data = StudyData(key=key, settings=settings, cells=load_cells(store, key, settings),
                     parts=np.array([len(s.parts) for s in base], dtype=np.int64))
    data.robots = [team_size(settings, c.levels, base) for c in data.cells]
    data.names = [sc.name for sc in base]
    data.wall_s, data.sessions = store.wall_time(key)
    first = store.chunks(key, arrays=False)
    data.versions = first[0]["versions"] if first else {}
    return data


def wilson(k: float, n: int, z: float = 1.959964) -> tuple[float, float]:
    """The 95% Wilson score interval of a share ``k / n``."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1 + z * z / n
    mid = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, mid - half), min(1.0, mid + half)


def _counter(c: Cell, name: str) -> np.ndarray:
    from rescuebots.engine.kernel import COUNTER_NAMES

    return c.counters[..., COUNTER_NAMES.index(name)]


def messages(c: Cell) -> np.ndarray:
    """Messages broadcast per mission (trials, scenarios)."""
    from rescuebots.engine.kernel import MESSAGE_COUNTERS

    return sum(_counter(c, k) for k in MESSAGE_COUNTERS)


def cell_row(data: StudyData, c: Cell, robots: np.ndarray | None = None, parts: np.ndarray | None = None) -> dict[str, Any]:
    """One cell's measures (pooled over its missions); ``robots`` and ``parts`` per scenario
    column (default: the cell's own and the suite's)."""
    own = robots is None and parts is None
    if own and c.index in data.rows:
        return data.rows[c.index]  # the table, the figures and the analyses read one cell many times
    robots = data.robots[c.index] if robots is None else robots
    parts = data.parts if parts is None else parts
    t = c.scores.ravel()
    med, lo, hi = median_interval(t)
    mm, ml, mh = median_interval(messages(c))
    n = c.done.size
    k = int(c.done.sum())
    wl, wh = wilson(k, n)
    row = {"cell": c.index, "label": cell_label(c.levels), **{f: c.levels[f] for f in c.levels}, "missions": n,
           "time": med, "time_low": lo, "time_high": hi, "completed": k / n, "completed_low": wl, "completed_high": wh,
           "messages": mm, "messages_low": ml, "messages_high": mh,
           "delivered": float((_counter(c, "deliveries") / parts[None, :]).mean()),
           "deadlocked": float((_counter(c, "ended_deadlocked") > 0).mean()),
           "waits_abandoned": float(_counter(c, "waits_abandoned").mean()),
           "robots": float(robots.mean()), "wall_s": c.wall_s,
           "causes": {name: int((c.failures == k).sum()) for k, name in enumerate(FAILURE_CAUSES)}}
    if own:
        data.rows[c.index] = row
    return row


def results(data: StudyData) -> list[dict[str, Any]]:
    """One row per cell."""
    return [cell_row(data, c) for c in data.cells]


def _others(settings: dict[str, Any], factor: str) -> list[dict[str, Any]]:
    """The combinations of the levels of every factor but ``factor``."""
    rest = [k for k in factor_names(settings) if k != factor]
    return cells({"factors": {k: settings["factors"][k] for k in rest}, "order": rest}) if rest else [{}]


def _matches(levels: dict[str, Any], sub: dict[str, Any]) -> bool:
    return all(levels[k] == v for k, v in sub.items())


def _lines(settings: dict[str, Any], factor: str, max_lines: int = 6) -> list[tuple[str, dict[str, Any]]]:
    """The lines a factor is read on, each ``(label, sub)``: the cells whose levels match ``sub``
    (a partial choice of the other factors' levels) taken together. A line per level of the series
    factor, each pooled over the rest (one pooled line for the series itself), when the study has
    a series and more than two factors; else a line per combination of the other factors when
    there are at most ``max_lines``; else one line pooled over them all."""
    combos = _others(settings, factor)
    series = settings.get("series")
    if series is not None and len(settings["factors"]) > 2 and max_lines > 1:
        subs = [{series: v} for v in settings["factors"][series]] if factor != series else [{}]
        return [(cell_label(sub) or "all", sub) for sub in subs]
    if len(combos) <= max_lines:
        return [(cell_label(sub) or "all", sub) for sub in combos]
    return [(f"pooled over the other factors ({len(combos)} combinations)", {})]


def factor_series(data: StudyData, factor: str, max_lines: int = 6) -> list[tuple[str, list[dict[str, Any]]]]:
    """For a factor's figure: per line (:func:`_lines`), one row of measures per level of ``factor``."""
    return [(label, [_pooled(data, [c for c in data.cells if c.levels[factor] == v and _matches(c.levels, sub)], factor, v)
                     for v in data.settings["factors"][factor]])
            for label, sub in _lines(data.settings, factor, max_lines)]


def _pooled(data: StudyData, group: list[Cell], factor: str, level: Any) -> dict[str, Any]:
    """The measures of several cells' missions together (one level of ``factor``)."""
    if len(group) == 1:
        return cell_row(data, group[0])
    pooled = Cell(group[0].index, {factor: level}, *(np.concatenate([getattr(c, k) for c in group], axis=1)
                                                     for k in ("scores", "steps", "done", "failures", "counters")),
                  sum(c.wall_s for c in group))
    robots = np.concatenate([data.robots[c.index] for c in group])
    parts = np.concatenate([data.parts for _ in group])
    return cell_row(data, pooled, robots, parts) | {factor: level}


def reference(settings: dict[str, Any], factor: str) -> Any:
    """The level every other level of ``factor`` is compared with: 0 (no failure) for
    ``faults.count`` when studied, else the first level listed."""
    levels = settings["factors"][factor]
    return 0 if factor == "faults.count" and 0 in levels else levels[0]


def _answer_max_lines(settings: dict[str, Any]) -> int:
    """The lines the answer reads every factor on (:func:`_answer_generic`)."""
    return 6 if settings.get("series") else 1


def _compare_level(data: StudyData, factor: str, label: str, sub: dict[str, Any], level: Any) -> Finding:
    """``factor`` at ``level`` against its reference on one line, paired mission by mission: each
    of the line's cells at ``level`` with the cell of the same other levels at the reference, the
    line's cell pairs stacked as further trials of the same scenarios (the scenario stays the unit)."""
    from rescuebots.scenarios.regimes import stored_regime

    ref = reference(data.settings, factor)

    def key(c: Cell) -> str:
        return cell_label({k: v for k, v in c.levels.items() if k != factor})

    at_ref = {key(c): c for c in data.cells if c.levels[factor] == ref and _matches(c.levels, sub)}
    at_level = [c for c in data.cells if c.levels[factor] == level and _matches(c.levels, sub)]
    sides = [[c for c in at_level], [at_ref[key(c)] for c in at_level]]
    a, b = ({k: np.concatenate([getattr(c, k) for c in side], axis=0) for k in ("scores", "steps", "done")} for side in sides)
    r = stats.paired_finding(a, b, names=data.names, seed=data.settings["seed"], alpha=ALPHA)
    first, second = level_text(level, factor), level_text(ref, factor)
    return Finding("study", stored_regime(data.settings), label, factor, first, second,
                   f"{factor}={first} against {factor}={second}", r)


def study_findings(data: StudyData) -> dict[tuple[str, str, str], Finding]:
    """Every test of the report, Holm-corrected together, by ``(factor, line, level)``: each level
    of each factor against the factor's reference (:func:`reference`) on each line the answer
    reads it on (:func:`_lines`), and, for the failures analysis, each count of failures against
    none for each combination of the other factors (those not already among them)."""
    if data.family is not None:
        return data.family
    s = data.settings
    plan: list[tuple[str, str, dict[str, Any]]] = [(f, label, sub) for f in factor_names(s)
                                                   for label, sub in _lines(s, f, _answer_max_lines(s))]
    if s["analysis"] == "failures":
        plan += [("faults.count", cell_label(sub) or "all", sub) for sub in _others(s, "faults.count")]
    family: dict[tuple[str, str, str], Finding] = {}
    for factor, label, sub in plan:
        ref = reference(s, factor)
        for v in s["factors"][factor]:
            k = (factor, label, level_text(v, factor))
            if v != ref and k not in family:
                family[k] = _compare_level(data, factor, label, sub, v)
    holm_adjust(list(family.values()))
    data.family = family
    return family


def _where(settings: dict[str, Any], factor: str, label: str) -> str:
    """A line's label as the findings table writes it."""
    if label != "all":
        return label
    return "pooled over the other factors" if len(settings["factors"]) > 1 else "-"


#: A call in words of a level against the reference.
_AGAINST = {"first better": "better", "second better": "worse", "no difference": "no difference"}


#: The column of the time ratio on missions both sides complete.
_TIME_RATIO = "time ratio on missions both complete [95% CI]"


#: A count of failures against none, in words.
_FAILURE_CALL = {"first better": "faster than none", "second better": "slower than none", "no difference": "no difference"}


def usl_fit(n: np.ndarray, speedup: np.ndarray) -> dict[str, float] | None:
    """Fit the universal scalability law ``S(N) = N / (1 + sigma (N - 1) + kappa N (N - 1))`` to
    speed-ups (``S(1) = 1``) by non-negative least squares on ``N / S - 1``.

    Returns:
        ``sigma`` (contention), ``kappa`` (coherence), the team size of the peak
        ``sqrt((1 - sigma) / kappa)`` (inf without coherence) and R^2 of the speed-ups; None with
        fewer than three sizes.
    """
    from scipy.optimize import nnls

    n = np.asarray(n, dtype=np.float64)
    sp = np.asarray(speedup, dtype=np.float64)
    if n.size < 3 or np.any(sp <= 0):
        return None
    A = np.stack([n - 1, n * (n - 1)], axis=1)
    (sigma, kappa), _ = nnls(A, n / sp - 1)
    pred = n / (1 + sigma * (n - 1) + kappa * n * (n - 1))
    ss = float(((sp - sp.mean()) ** 2).sum())
    r2 = 1 - float(((sp - pred) ** 2).sum()) / ss if ss > 0 else float("nan")
    peak = math.sqrt((1 - sigma) / kappa) if kappa > 0 and sigma < 1 else math.inf
    return {"sigma": float(sigma), "kappa": float(kappa), "peak": peak, "r2": r2}


def team_size_rows(data: StudyData, sub: dict[str, Any]) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The team-size analysis for one combination of the other factors: per size N, T(N) (median
    mission time), speed-up T(N0)/T(N) (N0: the smallest size studied, 1 in the shipped study),
    efficiency (speed-up x N0 / N), the gain per robot added since the previous size; and the
    "optimal number" (the size beyond which one robot more saves less than ``cost_per_robot``
    steps) with the fitted universal scalability law."""
    sizes = sorted(data.settings["factors"]["team.size"])
    rows = []
    for nn in sizes:
        c = next(c for c in data.cells if c.levels["team.size"] == nn and _matches(c.levels, sub))
        rows.append(cell_row(data, c) | {"N": nn})
    t0 = rows[0]["time"]
    for k, r in enumerate(rows):
        r["speedup"] = t0 / r["time"] if r["time"] > 0 else float("nan")
        r["efficiency"] = r["speedup"] * sizes[0] / r["N"]
        r["gain"] = float("nan") if k == 0 else (rows[k - 1]["time"] - r["time"]) / (r["N"] - rows[k - 1]["N"])
    cost = data.settings["cost_per_robot"]
    optimal = sizes[-1]
    for k in range(len(rows) - 1):
        if not rows[k + 1]["gain"] >= cost:  # nan counts as not worth it
            optimal = rows[k]["N"]
            break
    fit = usl_fit(np.array(sizes), np.array([r["speedup"] for r in rows])) if sizes[0] == 1 else None
    return rows, {"optimal": optimal, "cost": cost, "fit": fit}


def failure_rows(data: StudyData, sub: dict[str, Any]) -> list[dict[str, Any]]:
    """The failures analysis for one combination of the other factors: per number k of robots
    failing, completion, median time, the time lost against no failure on the same missions
    (the mean paired difference per mission, with its two-level 95% interval, its Holm-adjusted
    scenario-level p and call: :func:`study_findings`) and the effectiveness.

    Effectiveness, after Kannan and Parker (2007)'s performance-based measure (the reward of the
    tasks done less the cost of the failures, over the reward of all tasks): each part delivered
    earns 1, and the failures cost the time they lost, counted in fault-free part-times (the
    fault-free mission's time over its parts). Per mission, paired with the same mission without
    failures: ``delivered / parts - (T_k - T_0) / T_0``, T the mission's steps. A fault-free
    mission scores 1; a mission that delivers everything but takes twice as long scores 0.
    """
    ks = sorted(data.settings["factors"]["faults.count"])
    base = next(c for c in data.cells if c.levels["faults.count"] == 0 and _matches(c.levels, sub))
    t0 = base.steps.astype(np.float64)
    family = study_findings(data)
    n = len(data.names)
    rows = []
    for k in ks:
        c = next(c for c in data.cells if c.levels["faults.count"] == k and _matches(c.levels, sub))
        r = cell_row(data, c) | {"k": k, "finding": None}
        if k == 0:
            r["lost"] = r["lost_low"] = r["lost_high"] = 0.0
        else:
            f = family["faults.count", cell_label(sub) or "all", level_text(k, "faults.count")]
            res = f.result
            r["lost"], r["lost_low"], r["lost_high"] = res["mean_diff"] / n, res["mean_diff_low"] / n, res["mean_diff_high"] / n
            r["finding"] = f
        eff = _counter(c, "deliveries") / data.parts[None, :] - (c.steps - t0) / np.maximum(t0, 1.0)
        r["effectiveness"] = float(eff.mean())
        rows.append(r)
    return rows


def build_study_report(store: Store, out: Path, key: str | None = None) -> Path:
    """Write the whole report of study ``key`` in ``store`` into ``out``; returns report.md.

    Args:
        store: The store (opened for reading is enough).
        out: The report folder: missing, empty, or an earlier report (replaced); anything else is
            refused, untouched.
        key: The experiment's id or a prefix of it; None when the store holds only one study.
    """
    from rescuebots.fileio import write_folder

    data = load_study_data(store, key)
    write_folder(out, lambda tmp: _write(data, tmp), kind="report")
    return out / "report.md"


def _fmt_interval(lo: float, hi: float, pct: bool = False) -> str:
    return f"[{percent(lo)}, {percent(hi)}]" if pct else f"[{lo:,.0f}, {hi:,.0f}]"


def _answer_generic(data: StudyData) -> list[str]:
    """Per factor (and per level of the series factor, if any), where the median mission time is
    lowest and highest, and the range of completion."""
    lines = []
    family = study_findings(data)
    for f in factor_names(data.settings):
        ref = level_text(reference(data.settings, f), f)
        for label, rows in factor_series(data, f, max_lines=_answer_max_lines(data.settings)):
            best = min(rows, key=lambda r: r["time"])
            worst = max(rows, key=lambda r: r["time"])
            comp = [r["completed"] for r in rows]
            where = "" if label == "all" else f" ({label})"
            if best["time"] == worst["time"]:
                said = f"the median mission time is {best['time']:,.0f} steps at every level"
            else:
                said = (f"the median mission time is lowest at {level_text(best[f], f)} ({best['time']:,.0f} steps) and highest at "
                        f"{level_text(worst[f], f)} ({worst['time']:,.0f})")
            extra = []
            for m, words in (("deadlocked", "missions ending in a deadlock"), ("waits_abandoned", "waits given up per mission"),
                             ("delivered", "parts delivered")):
                if m in data.settings["measures"]:
                    lo, hi = min(rows, key=lambda r: r[m]), max(rows, key=lambda r: r[m])
                    fmt = percent if m != "waits_abandoned" else (lambda x: f"{x:.2f}")
                    if fmt(lo[m]) == fmt(hi[m]):
                        extra.append(f"{words} {fmt(lo[m])} at every level")
                    else:
                        extra.append(f"{words} from {fmt(lo[m])} ({level_text(lo[f], f)}) to {fmt(hi[m])} ({level_text(hi[f], f)})")
            by_call: dict[str, list[str]] = {}
            for r in rows:
                g = family.get((f, label, level_text(r[f], f)))
                if g is not None:
                    by_call.setdefault(g.call, []).append(level_text(r[f], f))
            paired = "; ".join(f"{words} at {', '.join(by_call[c])}" for c, words in _AGAINST.items() if c in by_call)
            lines.append(f"- **{f}**{where}: {said}; the share of missions completed ranges from {percent(min(comp))} to "
                         f"{percent(max(comp))}" + "".join(f"; {e}" for e in extra) + "."
                         + (f" Paired against {ref} (Holm-corrected; lower time is better): {paired}." if paired else ""))
    return lines


def _write(data: StudyData, tmp: Path) -> None:
    from rescuebots.viz import study_figures

    s = data.settings
    rows = results(data)
    (tmp / "tables").mkdir(parents=True)
    fig_dir = tmp / "figures"
    fig_dir.mkdir()
    factors = factor_names(s)
    extra = [m for m in s["measures"] if m not in ("time", "completed", "messages")]
    header = [*factors, "robots", "missions", "median time", "95% interval", "completed", "95% interval ", "median messages",
              "95% interval  ", *extra, f"not completed ({' / '.join(FAILURE_CAUSES)})"]
    body = [[*(level_text(r[f], f) for f in factors), f"{r['robots']:g}", r["missions"], round(r["time"], 1),
             _fmt_interval(r["time_low"], r["time_high"]), percent(r['completed']),
             _fmt_interval(r["completed_low"], r["completed_high"], pct=True), round(r["messages"], 1),
             _fmt_interval(r["messages_low"], r["messages_high"]),
             *(percent(r[m]) if m in ("delivered", "deadlocked") else round(r[m], 2) for m in extra),
             " / ".join(str(r["causes"][k]) for k in FAILURE_CAUSES)] for r in rows]
    md_cells = write_table(tmp / "tables" / "cells", header, body)
    figures = []
    for f in factors:
        if f == "team.composition":
            continue  # drawn as a heat map below
        figures.append((f"{f}", study_figures.factor_figure(fig_dir / f"factor_{f.replace('.', '_')}", f, factor_series(data, f))))
    answer: list[str] = []
    analysis: list[str] = []
    if s["analysis"] == "team-size":
        for sub in _others(s, "team.size"):
            trows, res = team_size_rows(data, sub)
            tag = cell_label(sub)
            stem = "team_size" + ("_" + str(len(analysis)) if analysis else "")
            md = write_table(tmp / "tables" / stem, ["N", "median time T(N)", "completed", "speed-up T(N0)/T(N)", "efficiency",
                                                      "steps saved per robot added"],
                             [[r["N"], round(r["time"], 1), percent(r['completed']), round(r["speedup"], 3),
                               round(r["efficiency"], 3), "" if math.isnan(r["gain"]) else round(r["gain"], 1)] for r in trows])
            figures.append((f"speed-up {tag}".strip(), study_figures.speedup_figure(fig_dir / f"{stem}_speedup", trows, res["fit"])))
            fit = res["fit"]
            fit_text = ("no fit (the smallest team studied is not 1)" if fit is None else
                        f"the universal scalability law S(N) = N / (1 + sigma (N - 1) + kappa N (N - 1)) fits with sigma = "
                        f"{fit['sigma']:.4f} (contention), kappa = {fit['kappa']:.6f} (coherence), R^2 = {fit['r2']:.3f}; "
                        + (f"its peak is at N = {fit['peak']:.0f}" if math.isfinite(fit["peak"]) else "it has no peak (no coherence cost)"))
            best = max(trows, key=lambda r: r["speedup"])
            analysis += [f"### Team size{(' (' + tag + ')') if tag else ''}", "", md, "",
                         f"The speed-up is T(N0)/T(N) with N0 = {trows[0]['N']}; efficiency is the speed-up per robot (x N0). "
                         f"The last column is the median mission time saved per robot added since the previous size. "
                         f"With a cost of {res['cost']:g} steps per robot, {fit_text}.", ""]
            answer.append(f"- **Team size**{(' (' + tag + ')') if tag else ''}: the largest speed-up measured is {best['speedup']:.1f} "
                          f"at N = {best['N']} (median mission time {trows[0]['time']:,.0f} steps with N = {trows[0]['N']}, "
                          f"{best['time']:,.0f} with N = {best['N']}); efficiency falls from 1 to {trows[-1]['efficiency']:.2f} at "
                          f"N = {trows[-1]['N']}. The optimal number, beyond which one robot more saves fewer than "
                          f"{res['cost']:g} steps of median mission time, is **{res['optimal']}**"
                          + ("" if fit is None else f"; the fitted scalability law peaks at N = {fit['peak']:.0f}"
                             if math.isfinite(fit["peak"]) else "; the fitted scalability law has no peak") + ".")
    if s["analysis"] == "composition" or "team.composition" in factors:
        for sub in _others(s, "team.composition"):
            tag = cell_label(sub)
            crow = [cell_row(data, c) for c in data.cells if _matches(c.levels, sub)]
            stem = "composition" + ("_" + str(len([a for a in figures if a[0].startswith("composition")])) if figures else "")
            figures.append((f"composition {tag}".strip(), study_figures.composition_heatmap(fig_dir / stem, crow, s["base"]["team"])))
            best = min(crow, key=lambda r: r["time"])
            worst = max(crow, key=lambda r: r["time"])
            answer.append(f"- **Composition**{(' (' + tag + ')') if tag else ''}: the fastest team is {level_text(best['team.composition'])} "
                          f"(median mission time {best['time']:,.0f} steps, {percent(best['completed'])} completed), the slowest "
                          f"{level_text(worst['team.composition'])} ({worst['time']:,.0f} steps, {percent(worst['completed'])} completed).")
    if s["analysis"] == "failures":
        for sub in _others(s, "faults.count"):
            tag = cell_label(sub)
            frows = failure_rows(data, sub)
            stem = "failures" + ("_" + "_".join(level_text(v) for v in sub.values()) if sub else "")
            md = write_table(tmp / "tables" / stem.replace(" ", "_"), ["k failing", "completed", "95% interval", "median time",
                                                                       "time lost per mission (mean paired)", "95% interval (two-level)",
                                                                       "Holm-adjusted p", "call",
                                                                       "time ratio on missions both complete [95% CI]", "effectiveness"],
                             [[r["k"], percent(r['completed']), _fmt_interval(r["completed_low"], r["completed_high"], pct=True),
                               round(r["time"], 1), round(r["lost"], 1),
                               "-" if r["finding"] is None else interval_text(r["lost_low"], r["lost_high"]),
                               "-" if r["finding"] is None else f"{r['finding'].p_adjusted:.3g}",
                               "-" if r["finding"] is None else _FAILURE_CALL[r["finding"].call],
                               "-" if r["finding"] is None else finding_cells(r["finding"])[FINDING_HEADER[5:].index(_TIME_RATIO)],
                               round(r["effectiveness"], 3)] for r in frows])
            analysis += [f"### Failures{(' (' + tag + ')') if tag else ''}", "", md, ""]
            figures.append((f"failures {tag}".strip(), study_figures.failures_figure(fig_dir / stem.replace(" ", "_"), frows)))
            last = frows[-1]
            answer.append(f"- **Failures**{(' (' + tag + ')') if tag else ''}: with {last['k']} robots failing, "
                          f"{percent(last['completed'])} of missions still complete (against {percent(frows[0]['completed'])} "
                          f"with none); "
                          + ("" if last["finding"] is None else
                             f"the time lost per mission on the same missions is {last['lost']:,.0f} steps on average "
                             f"{interval_text(last['lost_low'], last['lost_high'])} ({_FAILURE_CALL[last['finding'].call]}, "
                             f"Holm-adjusted p {last['finding'].p_adjusted:.2g}), and ")
                          + f"the effectiveness falls from {frows[0]['effectiveness']:.2f} to {last['effectiveness']:.2f}.")
    if s["analysis"] == "failures":
        analysis += ["Effectiveness, after Kannan and Parker (2007)'s performance-based measure (the reward of the tasks done less "
                     "the cost of the failures, over the reward of all tasks): each part delivered earns 1, and the failures cost "
                     "the time they lost, in fault-free part-times. Per mission, paired with the same mission without failures: "
                     "delivered / parts - (T_k - T_0) / T_0. A fault-free mission scores 1; one that delivers everything in twice "
                     "the time scores 0. The time lost is the mean paired difference of mission time (the score: the penalty "
                     "for a mission not completed) against k = 0, per mission (the mean paired difference in S over the "
                     "scenarios), with its two-level 95% interval: a mission not completed counts at its penalty, so this is "
                     "mostly the cost of the missions lost; the call is the paired comparison's (below, Holm-corrected with the "
                     "study's other tests). The time ratio is that of the missions completed both with k failing and with none "
                     "(geometric mean, two-level 95% interval): the slowdown of the missions that survive.", ""]
    answer += _answer_generic(data)
    family = study_findings(data)
    md_paired = write_table(tmp / "tables" / "comparisons", ["factor", "where (the other factors)", "first (the level)",
                                                             "second (the reference)"] + FINDING_HEADER[5:],
                            [[f.name, _where(s, f.name, f.tag), f.first, f.second, *finding_cells(f)] for f in family.values()])
    refs = "; ".join(f"{f} {level_text(reference(s, f), f)}" for f in factors)
    teams = [f for f in factors if f.startswith("team.")]
    paired_text = [
        "Every cell runs the same missions (the same scenarios, seed and trials: common random numbers), so each level of a "
        f"factor is compared with the factor's reference level ({refs}) **paired**, mission by mission, on the lines the answer "
        "speaks of: within a level of the series factor, within each combination of the other factors, or pooled over them "
        "(then each pair of cells with the same other levels adds its trials, as further trials of the same scenarios). "
        + (f"{' and '.join(teams)} rebuild{'s' if len(teams) == 1 else ''} the team on the same sites (the scenarios keep their "
           "names, hence their luck, and the teams are nested): the sites and the luck pair, the team is what varies. "
           if teams else "")
        + "**The unit of inference is the scenario.** A level is *better* (or *worse*) than the reference when the mean paired "
        "difference in S (the trial's sum over the scenarios of the mission times; the level minus the reference) has a 95% "
        "interval from a two-level bootstrap (scenarios, then trials within them) wholly below (above) zero, and the "
        "signed-rank test across scenarios (of the per-scenario mean differences) gives p < 0.05 after a **Holm correction "
        f"over the study's {len(family)} tests**; *no difference* otherwise." + scenario_floor(len(data.names)),
        "", "The columns are the reproduction's: medians and means of S; the median of the trials' paired differences and the "
        "mean paired difference, each with its two-level 95% interval; in how many scenarios each side is better on average; "
        "the signed-rank test across scenarios (the test that decides, Holm-adjusted beside it) and, for comparison, across "
        "trials (which treats the trials of these fixed scenarios as the sample, and so overstates what is known); missions "
        "completed with McNemar's test (paired by mission); the ratio of steps on the missions both sides complete (geometric "
        "mean, two-level interval; below 1: the level is faster); and the scenarios without which the call would flip "
        "(leave-one-scenario-out).", "", md_paired, ""]
    shape = " x ".join(f"{len(s['factors'][k])} {k}" for k in factors)
    wall = wall_text(data.wall_s, data.sessions)
    b = s["base"]
    source = f"suite `{b['suite']}`" if "suite" in b else ("generated scenarios (" + ", ".join(f"{k} {v}" for k, v in b["generate"].items()) + ")")
    team = b["team"]
    team_text = ("" if team is None else
                 f" Teams are rebuilt from robot types (composition {level_text(team['composition'])}"
                 f"{', a lead all-rounder able to move any part alone' if team['lead'] else ''}; default size {team['size']}).")
    text = [f"# Study: {s['name']}", "", regime_sentence(s), "", s["description"], "",
            *([f"**Question.** {s['question']}", ""] if s["question"] else []),
            f"Experiment `{data.key}`. Base: {source}, {s['n_scenarios']} scenarios (hash {s['suite_hash']}, kept in the store); "
            f"weights {b['weights']}, allocation policy {b['allocator']}, conflicts {'on' if b['conflicts'] else 'off'}"
            + (f", every scenario with {b['scenario']}" if b["scenario"] else "") + f".{team_text} "
            f"{len(data.cells)} cells ({shape}), {s['trials']} trials each, "
            f"on common random numbers (seed {s['seed']}, trials 0 to {s['trials'] - 1}); {wall}; "
            f"versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
            "Mission time is a mission's score: the steps it took to deliver every part, or the penalty when it did not finish "
            "within the step limit; lower is better. Medians carry 95% distribution-free intervals (order statistics), shares 95% Wilson intervals.", "",
            "## The answer", "", *answer, "",
            *(["## Analysis", "", *analysis] if analysis else []),
            "## Paired comparisons", "", *paired_text,
            "## Every cell", "", md_cells, "",
            "## Figures", "", *(f"![{t}](figures/{p.name})\n" for t, p in figures)]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
    (tmp / "answer.md").write_text("\n".join(answer) + "\n")
