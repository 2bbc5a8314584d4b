"""The report of a comparison of allocation policies, built from the store alone (``rescuebots compare``).

Writes ``report.md`` (figures embedded), ``tables/`` (Markdown and CSV) and ``figures/`` (PNG and
SVG), all at once (:func:`rescuebots.fileio.write_folder`): a failed report leaves no half-written
one, and a folder holding anything this program did not write is refused, untouched.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.experiment.compare import ARMS, REFERENCE, conditions
from rescuebots.experiment.report import unfinished, wall_text, write_table
from rescuebots.experiment.stats import bootstrap_median, compare, magnitude
from rescuebots.store import Store

#: The presets whose report opens with the warning that it is a smoke test, not a result.
SMOKE_PRESETS = ("compare-quick",)

#: Significance level of the words of the report.
ALPHA = 0.05


@dataclass
class CompareData:
    """What the report shows, read from the store: per (arm, condition label), the missions' arrays
    (trials, scenarios) and the wall time."""

    key: str
    settings: dict[str, Any]
    missions: dict[tuple[str, str], dict[str, np.ndarray]] = field(default_factory=dict)
    wall: dict[tuple[str, str], float] = field(default_factory=dict)
    robots: np.ndarray = field(default_factory=lambda: np.zeros(0))  # robots per scenario
    wall_s: float = 0.0
    sessions: int = 0
    versions: dict[str, str] = field(default_factory=dict)


def load_compare_data(store: Store, key: str | None = None) -> CompareData:
    """Read the comparison ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished comparison, or several and no key.
    """
    key = store.find_experiment("compare", key)
    settings = store.experiments("compare")[key]
    data = CompareData(key=key, settings=settings)
    data.robots = np.array([len(sc.robots) for sc in store.suite(settings["suite_hash"])], dtype=np.int64)
    chunks: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for c in store.comparison_chunks(key):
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


def _name(arm: str) -> str:
    return f"{arm} (upper bound)" if ARMS[arm][0] == "oracle" else arm


def results(data: CompareData) -> list[dict[str, Any]]:
    """One row per condition and arm: S's median and interval, completion, messages, and the test against the reference."""
    rows = []
    for cond in conditions(data.settings):
        ref = data.missions[(REFERENCE, cond.label)]["scores"].sum(axis=1)
        for arm in data.settings["arms"]:
            m = data.missions[(arm, cond.label)]
            S = m["scores"].sum(axis=1)
            med, lo, hi = bootstrap_median(S)
            row = {"condition": cond.label, "loss": cond.loss, "range": cond.crange, "arm": arm, "median": med, "low": lo, "high": hi,
                   "completed": float(m["done"].mean()), "messages": float(m["messages"].sum(axis=1).mean()),
                   "bytes": float(m["bytes"].sum(axis=1).mean()), "p": None, "delta": None}
            if arm != REFERENCE:
                st = compare(S, ref)
                row["p"], row["delta"] = st["p"], st["cliffs_delta"]
            rows.append(row)
    return rows


def speeds(data: CompareData) -> dict[str, float]:
    """Each arm's robot-steps per second of wall time over the whole run (every core of the machine that ran it)."""
    out = {}
    for arm in data.settings["arms"]:
        rs = sum(float((data.missions[(arm, c.label)]["steps"] * data.robots[None, :]).sum()) for c in conditions(data.settings))
        wall = sum(data.wall[(arm, c.label)] for c in conditions(data.settings))
        out[arm] = rs / wall if wall > 0 else float("nan")
    return out


def summary(rows: list[dict[str, Any]], settings: dict[str, Any]) -> list[str]:
    """The findings in words: per range and loss who scores best, and how each policy stands against the reference."""
    lines = []
    arms = [a for a in settings["arms"] if ARMS[a][0] != "oracle"]
    for crange in settings["ranges"]:
        where = "global messaging" if crange is None else f"a communication range of {crange:g}"
        sub = [r for r in rows if r["range"] == crange]
        best = []
        for loss in settings["losses"]:
            cand = [r for r in sub if r["loss"] == loss and r["arm"] in arms]
            b = min(cand, key=lambda r: r["median"])
            best.append(f"{b['arm']} at loss {loss:g} (median S {b['median']:,.0f})")
        lines.append(f"- With {where}, the lowest median suite score among the competitors: " + "; ".join(best) + ".")
        for arm in settings["arms"]:
            if arm == REFERENCE:
                continue
            vs = [r for r in sub if r["arm"] == arm]
            better = [f"{r['loss']:g}" for r in vs if r["p"] < ALPHA and r["delta"] < 0]
            worse = [f"{r['loss']:g}" for r in vs if r["p"] < ALPHA and r["delta"] > 0]
            tie = [f"{r['loss']:g}" for r in vs if r["p"] >= ALPHA]
            parts = []
            if better:
                parts.append(f"better than {REFERENCE} at loss {', '.join(better)}")
            if worse:
                parts.append(f"worse at loss {', '.join(worse)}")
            if tie:
                parts.append(f"not distinguishable at loss {', '.join(tie)}")
            deltas = ", ".join(f"{r['delta']:+.2f} ({magnitude(r['delta'])})" for r in vs)
            lines.append(f"  - {_name(arm)}: {'; '.join(parts)} (two-sided Mann-Whitney test at the {100 * ALPHA:g}% level); "
                         f"Cliff's delta by loss {deltas}.")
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
    rows = results(data)
    (tmp / "tables").mkdir(parents=True)
    header = ["condition", "policy", "median S", "95% interval", "completed", "messages / mission", "bytes / mission",
              f"p vs {REFERENCE}", "Cliff's delta", "effect"]
    body = [[r["condition"], _name(r["arm"]), r["median"], f"[{r['low']:,.0f}, {r['high']:,.0f}]", f"{100 * r['completed']:.1f}%",
             round(r["messages"] / s["n_scenarios"], 1), round(r["bytes"] / s["n_scenarios"], 1),
             "" if r["p"] is None else f"{r['p']:.3g}", "" if r["delta"] is None else f"{r['delta']:+.2f}",
             "" if r["delta"] is None else magnitude(r["delta"])] for r in rows]
    md_results = write_table(tmp / "tables" / "results", header, body)
    sp = speeds(data)
    md_speed = write_table(tmp / "tables" / "speed", ["policy", "robot-steps per second"], [[_name(a), round(v)] for a, v in sp.items()])
    arms_md = write_table(tmp / "tables" / "arms", ["arm", "policy", "weights", "what it is"],
                     [[a, ARMS[a][0], s["ga_weights"] if ARMS[a][1] == "ga" else ("intuitive" if ARMS[a][0] == "immune" else "not used"),
                       ARMS[a][2]] for a in s["arms"]])
    fig = tmp / "figures"
    fig.mkdir()
    f1 = compare_figures.score_against_loss(fig / "score_vs_loss", rows, s["arms"], s["ranges"], s["losses"])
    f2 = compare_figures.messages_against_score(fig / "messages_vs_score", rows, s["arms"], s["n_scenarios"])
    wall = wall_text(data.wall_s, data.sessions)
    text = [f"# Allocation policies compared ({s['preset']} preset)", ""]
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
            "lower is better. The oracle knows every part and sends no messages: it is an upper bound on what allocation "
            "can do in this world, not a competitor.", "",
            "## Who wins where", "", *summary(rows, s), "",
            "## The arms", "", arms_md, "",
            "## Results", "",
            f"Median S with a 95% bootstrap interval, the share of missions finished within the step limit, messages and "
            f"bytes broadcast per mission, and the two-sided Mann-Whitney U test and Cliff's delta of each arm against "
            f"{REFERENCE} (negative delta: the arm scores lower, i.e. better).", "", md_results, "",
            "## Speed", "", "Robot-steps simulated per second of wall time over this run, on every core of the machine that ran it.",
            "", md_speed, "",
            "## Figures", "", f"![Median S against message loss](figures/{f1.name})", "",
            f"![Messages per mission against median S](figures/{f2.name})", ""]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
