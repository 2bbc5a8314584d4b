"""The report of a reproduction, built from the store alone (``rescuebots report``).

Writes into the output folder: ``report.md`` (readable on its own, figures embedded), ``tables/``
(each table as Markdown and CSV) and ``figures/`` (each figure as PNG and SVG). Everything is
written to a folder beside it first and renamed into place at the end
(:func:`rescuebots.fileio.write_folder`), so a failed report never leaves a half-written one, and
a folder holding anything this program did not write there is refused, untouched.

Everything comes from the store: the settings, the scenarios (their full data), every mission's
result and the time of every session. Moving or deleting the suite's files changes nothing in a
rebuilt report.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.errors import RescueError
from rescuebots.experiment.stats import compare, magnitude
from rescuebots.store import Store
from rescuebots.model.cost import TERMS
from rescuebots.model.weights import NAMED, as_mapping, as_vector

#: The paper's reported figures (Table 3 and the findings of section 5).
PAPER_TABLE3 = {"std": 1368.7, "median": 90623.0, "mean": 90535.63}
#: The paper's comparisons: (figure, first, second, what the paper found).
COMPARISONS = (
    ("Figure 3", "intuitive-nocr", "ga-nocr", "GA weights beat intuitive ones without conflict resolution"),
    ("Figure 4", "intuitive-cr", "ga-cr", "GA weights beat intuitive ones with conflict resolution"),
    ("Figure 5", "ga-nocr", "ga-cr", "conflict resolution beats none (GA weights of each)"),
)
LABELS = {"ga-cr": "GA weights, conflict resolution", "ga-nocr": "GA weights, no conflict resolution",
          "intuitive-cr": "intuitive weights, conflict resolution", "intuitive-nocr": "intuitive weights, no conflict resolution"}
#: Figures 6 to 11 of the paper, then ours for obstacles.
WEIGHT_FIGURES = (("Figure 6", "angle"), ("Figure 7", "distance"), ("Figure 8", "velocity"), ("Figure 9", "priority"),
                  ("Figure 10", "cost"), ("Figure 11", "effort"), ("Figure 12 (ours)", "obstacles"))


@dataclass
class ReportData:
    """What the report shows, read from the store."""

    key: str
    settings: dict[str, Any]
    ga: dict[str, list[dict[str, Any]]] = field(default_factory=dict)  # label -> runs (with "history")
    evals: dict[str, dict[str, Any]] = field(default_factory=dict)  # label -> weights, S, completed, missions
    wall_s: float = 0.0
    sessions: int = 0
    scenarios: list[str] = field(default_factory=list)
    patience: list[int] = field(default_factory=list)  # the suite's wait_patience values (0: none, wait for ever)
    versions: dict[str, str] = field(default_factory=dict)


def load_report_data(store: Store, key: str | None = None) -> ReportData:
    """Read the reproduction ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished reproduction, or several and no key.
    """
    key = store.find_experiment("reproduce", key)
    settings = store.experiments("reproduce")[key]
    data = ReportData(key=key, settings=settings)
    suite = store.suite(settings["suite_hash"])
    data.scenarios = [sc.name for sc in suite]
    data.patience = sorted({sc.protocol.wait_patience or 0 for sc in suite})
    for label in ("ga-cr", "ga-nocr"):
        runs = []
        for exp_key, exp in store.experiments(f"reproduce-{label}").items():
            if exp.get("parent") != key:
                continue
            for r in store.runs(exp_key):
                if r["status"] != "finished":
                    raise RescueError(f"its reproduction is not finished ({label} run {r['idx'] + 1}); add --resume to finish it",
                                      source=str(store.path))
                r["history"] = store.generations(r["id"])
                runs.append(r)
        if len(runs) != settings["ga_runs"]:
            raise RescueError(f"its reproduction is not finished ({label}); add --resume to finish it", source=str(store.path))
        data.ga[label] = runs
        data.versions = runs[0]["versions"]
    for label in ("ga-cr", "ga-nocr", "intuitive-nocr", "intuitive-cr"):
        chunks = store.evaluation_chunks(key, label)
        S = [v for c in chunks for v in c["suite_scores"]]
        if len(S) != settings["final_trials"]:
            raise RescueError(f"its reproduction is not finished (evaluation {label}); add --resume to finish it", source=str(store.path))
        data.evals[label] = {"weights": chunks[0]["weights"], "conflicts": chunks[0]["conflicts"], "S": np.array(S),
                             "completed": np.array([v for c in chunks for v in c["completed"]]), "seed": chunks[0]["seed"],
                             "failures": np.array([v for c in chunks for v in c["failures"]], dtype=np.int64)}
    sessions = store.sessions(key)
    data.wall_s = sum(x["elapsed"] for x in sessions)
    data.sessions = len(sessions)
    return data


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


def tables(data: ReportData, folder: Path) -> dict[str, str]:
    """Write every table; returns their Markdown by name."""
    folder.mkdir(parents=True, exist_ok=True)
    out: dict[str, str] = {}
    n_scen = len(data.scenarios)
    runs = data.ga["ga-cr"]
    best_run = min(runs, key=lambda r: r["best_score"])
    out["table2"] = write_table(folder / "table2", ["weight", "value"], [[t, round(v, 4)] for t, v in as_mapping(best_run["best_weights"]).items()])
    bests = np.array([r["best_score"] for r in runs])
    t3 = [["standard deviation", float(np.std(bests, ddof=1)) if bests.size > 1 else 0.0],
          ["median", float(np.median(bests))], ["mean", float(np.mean(bests))], ["runs", len(bests)]]
    out["table3"] = write_table(folder / "table3", ["statistic of the best scores of the GA runs", "value"], t3)
    intuitive = as_mapping(as_vector(NAMED["intuitive"]))
    ga_cr = as_mapping(data.evals["ga-cr"]["weights"])
    ga_nocr = as_mapping(data.evals["ga-nocr"]["weights"])
    out["table4"] = write_table(folder / "table4", ["weight", "CR: intuitive", "CR: GA", "no CR: intuitive", "no CR: GA"],
                           [[t, intuitive[t], round(ga_cr[t], 4), intuitive[t], round(ga_nocr[t], 4)] for t in TERMS])
    comparisons = {fig: compare(data.evals[a]["S"], data.evals[b]["S"], seed=data.settings["seed"]) for fig, a, b, _ in COMPARISONS}
    rows = []
    for fig, a, b, _ in COMPARISONS:
        c = comparisons[fig]
        rows.append([fig, LABELS[a], LABELS[b], round(c["median_a"], 1), f"[{c['low_a']:,.0f}, {c['high_a']:,.0f}]",
                     round(c["median_b"], 1), f"[{c['low_b']:,.0f}, {c['high_b']:,.0f}]", c["U"], f"{c['p']:.3g}",
                     round(c["cliffs_delta"], 3), magnitude(c["cliffs_delta"]),
                     f"{100 * data.evals[a]['completed'].mean() / max(1, n_scen or 1):.1f}%",
                     f"{100 * data.evals[b]['completed'].mean() / max(1, n_scen or 1):.1f}%"])
    out["stats"] = write_table(folder / "comparisons", ["comparison", "first", "second", "median S (first)", "95% CI", "median S (second)",
                                                    "95% CI", "Mann-Whitney U", "p", "Cliff's delta", "effect",
                                                    "missions completed (first)", "missions completed (second)"], rows)
    verdict = []
    for fig, a, b, finding in COMPARISONS:
        c = comparisons[fig]
        holds = c["median_b"] < c["median_a"] and c["p"] < 0.05
        verdict.append([fig, finding, "yes" if holds else "no",
                        f"median S {c['median_a']:,.0f} vs {c['median_b']:,.0f}, p = {c['p']:.3g}, delta = {c['cliffs_delta']:.2f}"])
    verdict += [["Table 3", "median of the best GA scores (CR)", f"paper {PAPER_TABLE3['median']:,.0f}", f"this run {np.median(bests):,.0f}"],
                ["Table 3", "mean of the best GA scores (CR)", f"paper {PAPER_TABLE3['mean']:,.2f}", f"this run {np.mean(bests):,.2f}"],
                ["Table 3", "standard deviation (CR)", f"paper {PAPER_TABLE3['std']:,.1f}", f"this run {t3[0][1]:,.1f}"]]
    from rescuebots.engine.api import FAILURE_CAUSES

    causes = []
    for label in ("intuitive-nocr", "intuitive-cr", "ga-nocr", "ga-cr"):
        f = data.evals[label]["failures"]
        causes.append([LABELS[label], int(f.size), int((f >= 0).sum())] + [int((f == k).sum()) for k in range(len(FAILURE_CAUSES))])
    out["failures"] = write_table(folder / "failures", ["weights and setting", "missions", "failed"] + list(FAILURE_CAUSES), causes)
    out["paper"] = write_table(folder / "paper_vs_run", ["where", "the paper's finding or figure", "holds here / paper", "this run"], verdict)
    s = data.settings
    out["settings"] = write_table(folder / "settings", ["setting", "value"],
                             [[k, json.dumps(v) if not isinstance(v, (int, float, str)) else v] for k, v in sorted(s.items())]
                             + [["experiment id", data.key], ["versions", json.dumps(data.versions)],
                                ["wall time (s), all sessions", round(data.wall_s, 1)], ["sessions (1: never resumed)", data.sessions]])
    return out


def _patience(data: ReportData) -> str:
    """The suite's waiting patience, in words."""
    words = ["never (the paper's protocol)" if p == 0 else f"{p} steps, or up to half as long again" for p in data.patience]
    return " or ".join(words)


def _wall(data: ReportData) -> str:
    if data.sessions <= 1:
        return f"wall time {data.wall_s:,.0f} s"
    return f"wall time {data.wall_s:,.0f} s summed over {data.sessions} sessions (resumed {data.sessions - 1} time{'s' if data.sessions > 2 else ''})"


def build_report(store: Store, out: Path, key: str | None = None) -> Path:
    """Write the whole report of reproduction ``key`` in ``store`` into ``out``; returns report.md.

    Args:
        store: The store (opened for reading is enough).
        out: The report folder: missing, empty, or an earlier report (replaced); anything else is
            refused, untouched.
        key: The experiment's id or a prefix of it; None when the store holds only one.
    """
    from rescuebots.fileio import write_folder

    data = load_report_data(store, key)
    write_folder(out, lambda tmp: _write_report(data, tmp), kind="report")
    return out / "report.md"


def _write_report(data: ReportData, tmp: Path) -> None:
    """Every file of the report, into the folder ``tmp``."""
    from rescuebots.viz import figures

    md = tables(data, tmp / "tables")
    fig = tmp / "figures"
    fig.mkdir()
    best_run = min(data.ga["ga-cr"], key=lambda r: r["best_score"])
    files = {"fig2": figures.score_by_generation(fig / "fig2", [[g["best"] for g in r["history"]] for r in data.ga["ga-cr"]],
                                                 best_index=data.ga["ga-cr"].index(best_run))}
    for name, (figname, a, b, _) in zip(("fig3", "fig4", "fig5"), COMPARISONS):
        files[name] = figures.trial_scores(fig / name, data.evals[a]["S"], data.evals[b]["S"], LABELS[a], LABELS[b],
                                           f"{figname}: {LABELS[a]} against {LABELS[b]}")
    for i, (figname, term) in enumerate(WEIGHT_FIGURES):
        values = [as_mapping(r["best_weights"])[term] for r in data.ga["ga-cr"]]
        files[f"fig{6 + i}"] = figures.weight_trend(fig / f"fig{6 + i}_{term}", values, f"{figname}: best {term} weight across GA runs")
    s = data.settings
    text = [f"# Reproduction of the immunized multi-robot search and rescue experiment ({s['preset']} preset)", "",
            f"Experiment `{data.key}`. Suite `{s['suite']}` ({len(data.scenarios)} scenarios, hash {s['suite_hash']}, kept in the store); "
            f"{s['ga_runs']} GA runs per setting, population {s['population']}, at most {s['max_generations']} generations; "
            f"{s['final_trials']} trials per evaluation; seed {s['seed']}; {_wall(data)}; "
            f"versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
            "## What holds", "", md["paper"], "",
            "## Table 2: the best weight set of the GA (conflict resolution)", "", md["table2"], "",
            "## Table 3: the best scores of the GA runs (conflict resolution)", "", md["table3"], "",
            "## Table 4: the four weight sets", "", md["table4"], "",
            "## The comparisons, with the statistics the paper lacks", "",
            "Median suite score S with a 95% bootstrap interval, the two-sided Mann-Whitney U test, Cliff's delta "
            "(negative: the first scores lower, i.e. better) and the share of missions that finished within the step limit.", "",
            md["stats"], "",
            "## Why missions failed", "",
            "A mission that did not finish within the step limit ended in a *deadlock* (every robot able to help "
            "was waiting at a part for helpers), was *lost in the search* (a part was never sensed by any robot), "
            f"or failed for another reason (parts found but not brought in time). Waiting robots give up after "
            f"{_patience(data)}.", "", md["failures"], "", "## Figures", ""]
    captions = {"fig2": "Figure 2: best score by generation (the run of Table 2 in bold)",
                "fig3": "Figure 3", "fig4": "Figure 4", "fig5": "Figure 5"}
    for name, path in files.items():
        cap = captions.get(name, path.stem.replace("_", " "))
        text += [f"![{cap}](figures/{path.name})", ""]
    text += ["## Settings", "", md["settings"]]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
