"""The report of a comparison of allocation policies, built from the store alone (``rescuebots compare``).

Writes ``report.md`` (figures embedded), ``tables/`` (Markdown and CSV) and ``figures/`` (PNG and
SVG), all at once (:func:`rescuebots.fileio.write_folder`): a failed report leaves no half-written
one, and a folder holding anything this program did not write is refused, untouched.

Every arm runs the same missions as the reference arm under every condition (one seed, the same
trials, a scenario's luck from its name: common random numbers), so each arm is compared with the
reference, condition by condition, paired mission by mission, with the scenario as the unit of
inference (:func:`rescuebots.experiment.stats.paired_finding`, MODEL.md 18), and the report's
whole family of those tests is Holm-corrected together (:func:`findings`). A comparison's call is
the reproduction's (:class:`rescuebots.experiment.findings.Finding`), and its table has the
reproduction's columns (:func:`finding_cells`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.experiment import stats
from rescuebots.experiment.compare.spec import ARMS, REFERENCE, conditions
from rescuebots.experiment.findings import (
    ALPHA,
    FINDING_HEADER,
    Finding,
    finding_cells,
    holm_adjust,
    interval_text,
    regime_sentence,
    scenario_floor,
    signed_text,
    unfinished,
    wall_text,
    write_table,
)
from rescuebots.formatting import percent
from rescuebots.scenarios.relaxation import SMALL, best_bounds
from rescuebots.runs.kinds import find_experiment
from rescuebots.store import Store

#: The presets whose report opens with the warning that it is a smoke test, not a result.
SMOKE_PRESETS = ("compare-quick",)


@dataclass
class CompareData:
    """What the report shows, read from the store: per (arm, condition label), the missions' arrays
    (trials, scenarios) and the wall time."""

    key: str
    settings: dict[str, Any]
    missions: dict[tuple[str, str], dict[str, np.ndarray]] = field(default_factory=dict)
    wall: dict[tuple[str, str], float] = field(default_factory=dict)
    robots: np.ndarray = field(default_factory=lambda: np.zeros(0))  # robots per scenario
    bounds: np.ndarray = field(default_factory=lambda: np.zeros(0))  # each scenario's lower bound on a mission's steps
    exact: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))  # whether it is the exact relaxation's
    names: list[str] = field(default_factory=list)  # the suite's scenarios, in order
    wall_s: float = 0.0
    sessions: int = 0
    versions: dict[str, str] = field(default_factory=dict)


def load_compare_data(store: Store, key: str | None = None) -> CompareData:
    """Read the comparison ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished comparison, or several and no key.
    """
    key = find_experiment(store, "compare", key)
    settings = store.experiments("compare")[key]
    data = CompareData(key=key, settings=settings)
    suite = store.suite(settings["suite_hash"])
    data.robots = np.array([len(sc.robots) for sc in suite], dtype=np.int64)
    data.names = [sc.name for sc in suite]
    data.bounds, data.exact = best_bounds(suite)
    chunks: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for c in store.chunks(key):
        chunks.setdefault((c["arm"], c["condition"]), []).append(c)
    for arm in settings["arms"]:
        for cond in conditions(settings):
            got = sorted(chunks.get((arm, cond.label), []), key=lambda c: c["chunk"])
            if sum(c["trials"] for c in got) != settings["trials"]:
                raise unfinished(store, key, "compare", f"{arm}, {cond.label}")
            data.missions[(arm, cond.label)] = {k: np.concatenate([np.asarray(c[k], dtype=np.int64) for c in got])
                                                for k in ("scores", "steps", "done", "failures", "messages", "bytes")}
            data.wall[(arm, cond.label)] = float(sum(c["wall_s"] for c in got))
            data.versions = got[0]["versions"]
    data.wall_s, data.sessions = store.wall_time(key)
    return data


#: A call in words of the arm against the reference.
_AGAINST = {"first better": "better", "second better": "worse", "no difference": "no difference"}


def _name(arm: str) -> str:
    return f"{arm} (full information)" if ARMS[arm][0] == "oracle" else arm


def _evaluation(data: CompareData, arm: str, label: str) -> dict[str, np.ndarray]:
    m = data.missions[(arm, label)]
    return {"scores": m["scores"], "steps": m["steps"], "done": m["done"].astype(bool)}


def findings(data: CompareData) -> list[Finding]:
    """Every test of the report, Holm-corrected together: each arm against the reference arm under
    each condition (the oracle's included), paired mission by mission."""
    from rescuebots.scenarios.regimes import stored_regime

    s = data.settings
    out = []
    for cond in conditions(s):
        ref = _evaluation(data, REFERENCE, cond.label)
        for arm in s["arms"]:
            if arm != REFERENCE:
                r = stats.paired_finding(_evaluation(data, arm, cond.label), ref, names=data.names, seed=s["seed"], alpha=ALPHA)
                out.append(Finding("compare", stored_regime(s), cond.label, arm, arm, REFERENCE,
                                   f"{_name(arm)} against {REFERENCE}", r))
    return holm_adjust(out)


def results(data: CompareData, family: list[Finding]) -> list[dict[str, Any]]:
    """One row per condition and arm: S's median (distribution-free 95% interval over trials) and
    mean (two-level 95% interval), completion, messages, and the arm's finding against the
    reference (None for the reference)."""
    by = {(f.tag, f.first): f for f in family}
    rows = []
    for cond in conditions(data.settings):
        for arm in data.settings["arms"]:
            m = data.missions[(arm, cond.label)]
            S = m["scores"].sum(axis=1)
            f = by.get((cond.label, arm))
            med, lo, hi = stats.median_interval(S, 1.0 - ALPHA)
            f0 = next((g for g in family if g.tag == cond.label), None)
            if f is not None:
                mean = (f.result["mean_a"], f.result["mean_a_low"], f.result["mean_a_high"])
            elif f0 is not None:  # the reference: any finding of the condition has its interval (the same replicates)
                mean = (f0.result["mean_b"], f0.result["mean_b_low"], f0.result["mean_b_high"])
            else:  # the reference alone
                k = m["scores"].shape[1]
                mean = tuple(k * v for v in stats.two_level_mean(m["scores"], level=1.0 - ALPHA, seed=data.settings["seed"]))
            rows.append({"condition": cond.label, "loss": cond.loss, "range": cond.crange, "arm": arm, "median": med, "low": lo,
                         "high": hi, "mean": mean[0], "mean_low": mean[1], "mean_high": mean[2],
                         "completed": float(m["done"].mean()), "messages": float(m["messages"].sum(axis=1).mean()),
                         "bytes": float(m["bytes"].sum(axis=1).mean()), "finding": f})
    return rows


def bound_gaps(data: CompareData) -> list[dict[str, Any]]:
    """Per condition and arm, the completed missions' steps against their scenario's lower bound
    (:func:`rescuebots.scenarios.relaxation.best_bounds`): median and mean of steps / bound, the closest any came, and
    how many took fewer steps than the bound (none can; a count above zero is a bug, and the report
    says so)."""
    rows = []
    for cond in conditions(data.settings):
        for arm in data.settings["arms"]:
            m = data.missions[(arm, cond.label)]
            done = m["done"].astype(bool)
            ratio = (m["steps"] / data.bounds[None, :])[done]
            below = int((ratio < 1.0).sum())  # steps below the bound (every bound is at least one step)
            rows.append({"condition": cond.label, "arm": arm, "completed": int(done.sum()), "missions": int(done.size),
                         "median": float(np.median(ratio)) if ratio.size else float("nan"),
                         "mean": float(ratio.mean()) if ratio.size else float("nan"),
                         "closest": float(ratio.min()) if ratio.size else float("nan"), "below": below})
    return rows


def mission_gaps(data: CompareData) -> list[list[Any]]:
    """Per condition, arm and scenario: the bound (and which), the share of trials completed, and the
    median steps and median steps / bound over the completed trials (empty where none completed)."""
    rows = []
    for cond in conditions(data.settings):
        for arm in data.settings["arms"]:
            m = data.missions[(arm, cond.label)]
            done = m["done"].astype(bool)
            for i, name in enumerate(data.names):
                st = m["steps"][:, i][done[:, i]]
                rows.append([cond.label, arm, name, int(data.bounds[i]), "relaxation" if data.exact[i] else "first",
                             round(float(done[:, i].mean()), 4), float(np.median(st)) if st.size else "",
                             round(float(np.median(st) / data.bounds[i]), 3) if st.size else ""])
    return rows


def write_missions(data: CompareData, path: Path) -> None:
    """Every trial's every mission, as a gzipped CSV (the same bytes for the same store: no time in
    the gzip header): condition, arm, trial, scenario, score, steps, completed, failure cause
    (an index of :data:`rescuebots.engine.api.FAILURE_CAUSES`; -1 when completed), messages and bytes."""
    import csv
    import gzip
    import io

    s = data.settings
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["condition", "arm", "trial", "scenario", "score", "steps", "completed", "failure", "messages", "bytes"])
    for cond in conditions(s):
        for arm in s["arms"]:
            m = data.missions[(arm, cond.label)]
            for t in range(m["scores"].shape[0]):
                for i, name in enumerate(data.names):
                    w.writerow([cond.label, arm, t, name, int(m["scores"][t, i]), int(m["steps"][t, i]), int(m["done"][t, i]),
                                int(m["failures"][t, i]), int(m["messages"][t, i]), int(m["bytes"][t, i])])
    with open(path, "wb") as f, gzip.GzipFile(fileobj=f, mode="wb", mtime=0, filename="") as g:
        g.write(buf.getvalue().encode())


def speeds(data: CompareData) -> dict[str, float]:
    """Each arm's robot-steps per second of wall time over the whole run (every core of the machine that ran it)."""
    out = {}
    for arm in data.settings["arms"]:
        rs = sum(float((data.missions[(arm, c.label)]["steps"] * data.robots[None, :]).sum()) for c in conditions(data.settings))
        wall = sum(data.wall[(arm, c.label)] for c in conditions(data.settings))
        out[arm] = rs / wall if wall > 0 else float("nan")
    return out


def summary(rows: list[dict[str, Any]], settings: dict[str, Any], n_tests: int) -> list[str]:
    """The findings in words: per range and loss who scores best, and how each policy stands against
    the reference (the call of its paired comparison, Holm-corrected over the report's ``n_tests``)."""
    lines = []
    arms = [a for a in settings["arms"] if ARMS[a][0] != "oracle"]
    for crange in settings["ranges"]:
        where = "global messaging" if crange is None else f"a communication range of {crange:g}"
        sub = [r for r in rows if r["range"] == crange]
        best = []
        for loss in settings["losses"]:
            cand = [r for r in sub if r["loss"] == loss and r["arm"] in arms]
            b = min(cand, key=lambda r: r["median"])
            best.append(f"{b['arm']} at loss {loss:g} (median S {b['median']:,.0f}, mean {b['mean']:,.0f})")
        lines.append(f"- With {where}, the lowest median suite score among the competitors: " + "; ".join(best) + ".")
        for arm in settings["arms"]:
            if arm == REFERENCE:
                continue
            vs = [r for r in sub if r["arm"] == arm]
            by_call: dict[str, list[str]] = {}
            for r in vs:
                by_call.setdefault(r["finding"].call, []).append(f"{r['loss']:g}")
            parts = []
            for call, words in _AGAINST.items():
                if call in by_call:
                    parts.append(f"{words}{f' than {REFERENCE}' if call == 'first better' else ''} at loss {', '.join(by_call[call])}")
            diffs = ", ".join(f"{signed_text(r['finding'].result['mean_diff'])} "
                              f"{interval_text(r['finding'].result['mean_diff_low'], r['finding'].result['mean_diff_high'])}" for r in vs)
            hinge = [f"at loss {r['loss']:g} without {', '.join(r['finding'].result['leave_one_out']['flip_names'])}" for r in vs
                     if r["finding"].call != "no difference" and r["finding"].result["leave_one_out"]["flip_names"]]
            lines.append(f"  - {_name(arm)}: {'; '.join(parts)} (paired, Holm-corrected over the report's {n_tests} tests); "
                         f"mean paired difference in S by loss {diffs}"
                         + (f"; the call would flip {'; '.join(hinge)}" if hinge else "") + ".")
    return lines


def build_compare_report(store: Store, out: Path, key: str | None = None) -> Path:
    """Write the whole report of comparison ``key`` in ``store`` into ``out``; returns report.md.

    Args:
        store: The store (opened for reading is enough).
        out: The report folder: missing, empty, or an earlier report (replaced); anything else is
            refused, untouched.
        key: The experiment's id or a prefix of it; None when the store holds only one.
    """
    from rescuebots.fileio import write_folder

    data = load_compare_data(store, key)
    write_folder(out, lambda tmp: _write(data, tmp), kind="report")
    return out / "report.md"


def _write(data: CompareData, tmp: Path) -> None:
    from rescuebots.viz import compare_figures

    s = data.settings
    family = findings(data)
    rows = results(data, family)
    n_tests = len(family)
    (tmp / "tables").mkdir(parents=True)
    header = ["condition", "policy", "median S", "95% interval (over trials)", "mean S", "95% interval (two-level)", "completed",
              "messages / mission", "bytes / mission", f"call against {REFERENCE} (paired, Holm-corrected)"]
    body = [[r["condition"], _name(r["arm"]), r["median"], f"[{r['low']:,.0f}, {r['high']:,.0f}]", round(r["mean"], 1),
             interval_text(r["mean_low"], r["mean_high"]).replace("+", ""), percent(r["completed"]),
             round(r["messages"] / s["n_scenarios"], 1), round(r["bytes"] / s["n_scenarios"], 1),
             "(the reference)" if r["finding"] is None else _AGAINST[r["finding"].call]] for r in rows]
    md_results = write_table(tmp / "tables" / "results", header, body)
    md_paired = write_table(tmp / "tables" / "comparisons", ["condition", "first (the policy)", "second (the reference)"]
                            + FINDING_HEADER[5:], [[f.tag, _name(f.first), f.second, *finding_cells(f)] for f in family])
    gaps = bound_gaps(data)
    md_bound = write_table(tmp / "tables" / "bound", ["condition", "policy", "missions completed", "steps / bound: median", "mean",
                                                       "closest to the bound", "missions below the bound"],
                           [[g["condition"], _name(g["arm"]), f"{g['completed']:,} of {g['missions']:,}", round(g["median"], 2),
                             round(g["mean"], 2), round(g["closest"], 2), g["below"]] for g in gaps])
    n_below = sum(g["below"] for g in gaps)
    write_missions(data, tmp / "tables" / "missions.csv.gz")
    write_table(tmp / "tables" / "bound-missions", ["condition", "arm", "scenario", "bound", "bound from", "completed",
                                                    "median steps (completed)", "median steps / bound"], mission_gaps(data))
    n_exact = int(data.exact.sum())
    exact_text = ("" if n_exact == 0 else
                  f" On {'the one scenario' if n_exact == 1 else f'the {n_exact} scenarios'} of at most {SMALL[0]} robots and {SMALL[1]} parts "
                  f"({', '.join(n for n, e in zip(data.names, data.exact) if e)}), the bound is the tighter optimum of a relaxation "
                  "that keeps one rule more, that a robot pushes one part at a time, solved exactly by MILP "
                  "(`rescuebots scenarios bound --exact`; `rescuebots/scenarios/relaxation.py` proves it a bound).")
    sp = speeds(data)
    md_speed = write_table(tmp / "tables" / "speed", ["policy", "robot-steps per second"], [[_name(a), round(v)] for a, v in sp.items()])
    arms_md = write_table(tmp / "tables" / "arms", ["arm", "policy", "weights", "what it is"],
                     [[a, ARMS[a][0], s["ga_weights"] if ARMS[a][1] == "ga" else ("intuitive" if ARMS[a][0] == "immune" else "not used"),
                       ARMS[a][2]] for a in s["arms"]])
    fig = tmp / "figures"
    fig.mkdir()
    f1 = compare_figures.score_against_loss(fig / "score_vs_loss", rows, s["arms"], s["ranges"], s["losses"])
    others = [a for a in s["arms"] if a != REFERENCE]
    f3 = compare_figures.differences(fig / "differences", [
        {"arm": f.first, "condition": f.tag, "mean_diff": f.result["mean_diff"], "low": f.result["mean_diff_low"],
         "high": f.result["mean_diff_high"], "called": f.call != "no difference"} for f in family],
        others, [c.label for c in conditions(s)], REFERENCE)
    f2 = compare_figures.messages_against_score(fig / "messages_vs_score", rows, s["arms"], s["n_scenarios"])
    wall = wall_text(data.wall_s, data.sessions)
    n_other = len(s["arms"]) - 1
    n_cond = len(conditions(s))
    text = [f"# Allocation policies compared ({s['preset']} preset)", "", regime_sentence(s), ""]
    if s["preset"] in SMOKE_PRESETS:
        text += [f"> **A smoke test, not a result.** The {s['preset']} preset runs {s['trials']} trials on {s['n_scenarios']} small "
                 f"scenarios (`{s['suite']}`), to show that every policy and condition runs in seconds. Its rankings, tests "
                 "and effect sizes mean nothing; run compare-paper for results.", ""]
    text += [f"Experiment `{data.key}`. Suite `{s['suite']}` ({s['n_scenarios']} scenarios, hash {s['suite_hash']}, kept in the store); "
            f"{s['trials']} trials of every arm under every condition, on common random numbers (seed {s['seed']}, trials "
            f"0 to {s['trials'] - 1}); message loss {', '.join(f'{x:g}' for x in s['losses'])}; communication range "
            f"{', '.join('global' if r is None else f'{r:g}' for r in s['ranges'])}; {wall}; "
            f"versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
            "The suite score S of a trial is the sum of its missions' scores (steps to deliver every part, or the penalty); "
            "lower is better. The oracle is the full-information reference: it knows every part and the whole map from the "
            "start, sends no messages and matches free robots to parts by travel time; it skips the search the others must "
            "do, and it is neither optimal nor a bound. The bound is below (*Against the bound*).", "",
            "Every comparison is **paired**: each arm runs the same missions as the reference arm, "
            f"{REFERENCE}, under each condition (the same scenarios, seed and trials: common random numbers), and is compared "
            "with it mission by mission. **The unit of inference is the scenario**: the suite is a sample of scenarios, and a "
            "finding should hold on scenarios of the kind, not only on these. An arm is *better* (or *worse*) than the "
            "reference when the mean paired difference in S (arm minus reference) has a 95% interval from a two-level bootstrap "
            "(scenarios, then trials within them) wholly below (above) zero, and the signed-rank test across scenarios (of the "
            "per-scenario mean differences) gives p < 0.05 after a **Holm correction over the report's "
            f"{n_tests} tests** ({n_other} arm{'s' if n_other != 1 else ''} against the reference under each of {n_cond} "
            f"condition{'s' if n_cond != 1 else ''}, the oracle's included); *no difference* otherwise."
            + scenario_floor(s["n_scenarios"]), "",
            "## Who wins where", "", *summary(rows, s, n_tests), "",
            "## The arms", "", arms_md, "",
            "## Results", "",
            "Per condition and arm: the median S with its 95% distribution-free interval (order statistics over the trials), "
            "the mean S with its two-level 95% interval, the share of missions finished within the step limit, messages and "
            f"bytes broadcast per mission, and the call of the arm's paired comparison with {REFERENCE} (below). Every "
            "mission of every trial, arm and condition (score, steps, completion, failure cause, messages, bytes) is in "
            "`tables/missions.csv.gz`.", "",
            md_results, "",
            f"## Against {REFERENCE}, paired", "",
            "Per condition, each arm (first) against the reference (second): medians and means of S; the median of the trials' "
            "paired differences and the mean paired difference, each with its two-level 95% interval; in how many scenarios each "
            "side is better on average; the signed-rank test across scenarios (the test that decides, Holm-adjusted beside it) "
            "and, for comparison, across trials (which treats the trials of these fixed scenarios as the sample, and so "
            "overstates what is known); missions completed on each side with McNemar's test (paired by mission; exact when "
            "fewer than 25 missions differ); the ratio of steps on the missions both sides complete (geometric mean, two-level "
            "interval; below 1: the arm is faster); and the scenarios without which the call would flip (leave-one-scenario-out).",
            "", md_paired, "",
            "## Against the bound", "",
            "No mission of any policy can end before its scenario's lower bound (`rescuebots scenarios bound`; "
            "`rescuebots/scenarios/bound.py` proves it): for each part, the earliest step at which capable robots of enough "
            "capacity could all reach it going straight at full speed, plus the fewest steps the fastest coalition able to "
            "move it could push it straight to the goal; the mission's bound is its slowest part's. It knows everything and "
            "ignores debris, search, agreement and that a robot pushes one part at a time, so a policy's distance from it "
            "measures all of those together, not allocation alone. Per condition and arm, over the completed missions: "
            f"steps divided by the bound (median, mean, and the closest any mission came). The suite's bounds sum to "
            f"{data.bounds.sum():,.0f} steps (from {data.bounds.min():,.0f} to {data.bounds.max():,.0f} a mission)."
            + exact_text + " Each mission's bound and each arm's median steps on it, per condition: `tables/bound-missions.csv`. "
            + ("No mission took fewer steps than its bound." if n_below == 0 else
               f"**{n_below} missions took fewer steps than their bound: the bound or the engine is wrong; report it.**"), "",
            md_bound, "",
            "## Speed", "", "Robot-steps simulated per second of wall time over this run, on every core of the machine that ran it.",
            "", md_speed, "",
            "## Figures", "", f"![Median S against message loss](figures/{f1.name})", "",
            f"![Messages per mission against median S](figures/{f2.name})", "",
            f"![Each arm against {REFERENCE}, paired](figures/{f3.name})", ""]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
