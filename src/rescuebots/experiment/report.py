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
from rescuebots.experiment.stats import compare, magnitude, paired
from rescuebots.store import Store
from rescuebots.model.cost import TERMS
from rescuebots.model.weights import NAMED, as_mapping, as_vector

#: The paper's reported figures (Table 3 and the findings of section 5).
PAPER_TABLE3 = {"std": 1368.7, "median": 90623.0, "mean": 90535.63}
#: The paper's comparisons: (figure, the side the finding says is better, the other, the finding).
COMPARISONS = (
    ("Figure 3", "ga-nocr", "intuitive-nocr", "GA weights beat intuitive ones without conflict resolution"),
    ("Figure 4", "ga-cr", "intuitive-cr", "GA weights beat intuitive ones with conflict resolution"),
    ("Figure 5", "ga-cr", "ga-nocr", "conflict resolution beats none (GA weights of each)"),
)
LABELS = {"ga-cr": "GA weights, conflict resolution", "ga-nocr": "GA weights, no conflict resolution",
          "intuitive-cr": "intuitive weights, conflict resolution", "intuitive-nocr": "intuitive weights, no conflict resolution",
          "opt-cma": "CMA-ES weights, conflict resolution", "opt-random": "random-search weights, conflict resolution",
          "opt-nsga2": "NSGA-II weights (fastest of its front), conflict resolution"}
SHORT = {"ga-cr": "GA (CR)", "ga-nocr": "GA (no CR)", "intuitive-cr": "intuitive (CR)", "intuitive-nocr": "intuitive (no CR)",
         "opt-cma": "CMA-ES (CR)", "opt-random": "random search (CR)", "opt-nsga2": "NSGA-II (CR)"}
#: Figures 6 to 11 of the paper, then ours for obstacles.
WEIGHT_FIGURES = (("Figure 6", "angle"), ("Figure 7", "distance"), ("Figure 8", "velocity"), ("Figure 9", "priority"),
                  ("Figure 10", "cost"), ("Figure 11", "effort"), ("Figure 12 (ours)", "obstacles"))
#: Terms the cost never uses without conflict resolution: equation 3 (the bid) has neither.
UNUSED_WITHOUT_CR = ("priority", "obstacles")
ARM_NAMES = {"ga": "GA (robust)", "cma": "CMA-ES", "random": "random search", "nsga2": "NSGA-II"}


@dataclass
class ReportData:
    """What the report shows, read from the store."""

    key: str
    settings: dict[str, Any]
    ga: dict[str, list[dict[str, Any]]] = field(default_factory=dict)  # label -> runs (with "history", "validations")
    evals: dict[str, dict[str, Any]] = field(default_factory=dict)  # label -> weights, S, completed, failures
    opt: dict[str, list[dict[str, Any]]] = field(default_factory=dict)  # optimiser arm -> runs (as ga), with their settings
    study: dict[str, Any] | None = None  # the trials study's figures
    wall_s: float = 0.0
    sessions: int = 0
    scenarios: list[str] = field(default_factory=list)
    test_scenarios: list[str] = field(default_factory=list)
    patience: list[int] = field(default_factory=list)  # the suite's wait_patience values (0: none, wait for ever)
    versions: dict[str, str] = field(default_factory=dict)

    @property
    def validated(self) -> bool:
        """Whether the GA runs chose their winners on a validation batch."""
        return bool(self.settings.get("validation_trials", 0))

    @property
    def test(self) -> bool:
        """Whether the experiment has a held-out test suite."""
        return bool(self.settings.get("test_suite"))


def unfinished(store: Store, key: str, kind: str, what: str) -> RescueError:
    """The error for the experiment ``key`` (of ``kind``: reproduce, compare or study) not stored in
    full (``what`` is missing), with the command that finishes it: the last one that worked on it,
    with ``--store`` and ``--resume`` (``report`` itself only reads)."""
    import shlex

    name = {"reproduce": "reproduction", "compare": "comparison"}.get(kind, kind)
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


def _runs(store: Store, key: str, kind: str, expect: int, what: str) -> list[dict[str, Any]]:
    runs = []
    for exp_key, exp in store.experiments(kind).items():
        if exp.get("parent") != key:
            continue
        for r in store.runs(exp_key):
            if r["status"] != "finished":
                raise unfinished(store, key, "reproduce", f"{what} run {r['idx'] + 1}")
            r["history"] = store.generations(r["id"])
            r["validations"] = store.validations(r["id"])
            r["last_state"] = store.last_generation(r["id"])["state"]
            r["experiment_settings"] = exp
            runs.append(r)
    if len(runs) != expect:
        raise unfinished(store, key, "reproduce", what)
    return runs


def load_report_data(store: Store, key: str | None = None) -> ReportData:
    """Read the reproduction ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished reproduction, or several and no key.
    """
    from rescuebots.experiment.reproduce import evaluation_plan, option
    from rescuebots.experiment.robust import OPTIMIZER_ARMS, study_figures

    key = store.find_experiment("reproduce", key)
    settings = store.experiments("reproduce")[key]
    data = ReportData(key=key, settings=settings)
    suite = store.suite(settings["suite_hash"])
    data.scenarios = [sc.name for sc in suite]
    if data.test:
        data.test_scenarios = [sc.name for sc in store.suite(settings["test_suite_hash"])]
    data.patience = sorted({sc.protocol.wait_patience or 0 for sc in suite})
    if settings["ga_trials"] == 0:
        data.study = study_figures(store, key)
    for label in ("ga-cr", "ga-nocr"):
        data.ga[label] = _runs(store, key, f"reproduce-{label}", settings["ga_runs"], label)
        data.versions = data.ga[label][0]["versions"]
    if option(settings, "optimizer_runs"):
        for arm in OPTIMIZER_ARMS:
            data.opt[arm] = _runs(store, key, f"reproduce-opt-{arm}", settings["optimizer_runs"], f"optimiser {arm}")
    for label, *_ in evaluation_plan(settings):
        chunks = store.evaluation_chunks(key, label)
        S = [v for c in chunks for v in c["suite_scores"]]
        if len(S) != settings["final_trials"]:
            raise unfinished(store, key, "reproduce", f"evaluation {label}")
        data.evals[label] = {"weights": chunks[0]["weights"], "conflicts": chunks[0]["conflicts"], "S": np.array(S),
                             "completed": np.array([v for c in chunks for v in c["completed"]]), "seed": chunks[0]["seed"],
                             "failures": np.array([v for c in chunks for v in c["failures"]], dtype=np.int64)}
    data.wall_s, data.sessions = store.wall_time(key)
    return data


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


def _verdict(data: ReportData, prefix: str, fig: str, better: str, other: str) -> dict[str, Any]:
    """One of the paper's comparisons on one suite (``prefix`` "" or "test:"): the two medians in
    the finding's order, the paired test and Cliff's delta, and whether the finding holds."""
    a, b = data.evals[prefix + better]["S"], data.evals[prefix + other]["S"]
    c = compare(a, b, seed=data.settings["seed"])
    pr = paired(a, b, seed=data.settings["seed"])
    holds = pr["median_diff"] < 0 and pr["p"] < 0.05
    text = (f"{SHORT[better]} {c['median_a']:,.0f} vs {SHORT[other]} {c['median_b']:,.0f} (median S); paired difference "
            f"{pr['median_diff']:+,.0f} [{pr['low']:+,.0f}, {pr['high']:+,.0f}], Wilcoxon p = {pr['p']:.3g}; "
            f"lower in {100 * pr['share_lower']:.0f}% of trials; Cliff's delta {c['cliffs_delta']:+.2f} ({magnitude(c['cliffs_delta'])})")
    return {"c": c, "paired": pr, "holds": holds, "text": text}


def tables(data: ReportData, folder: Path) -> dict[str, str]:
    """Write every table; returns their Markdown by name."""
    from rescuebots.engine.api import FAILURE_CAUSES

    folder.mkdir(parents=True, exist_ok=True)
    out: dict[str, str] = {}
    s = data.settings
    n_scen = len(data.scenarios)
    runs = data.ga["ga-cr"]
    best_run = min(runs, key=lambda r: r["best_score"])
    out["table2"] = write_table(folder / "table2", ["weight", "value"], [[t, round(v, 4)] for t, v in as_mapping(best_run["best_weights"]).items()])
    bests = np.array([r["best_score"] for r in runs])
    what = "validated" if data.validated else "best training"
    t3 = [["standard deviation", float(np.std(bests, ddof=1)) if bests.size > 1 else 0.0],
          ["median", float(np.median(bests))], ["mean", float(np.mean(bests))], ["runs", len(bests)]]
    out["table3"] = write_table(folder / "table3", [f"statistic of the GA runs' {what} scores", "value"], t3)
    intuitive = as_mapping(as_vector(NAMED["intuitive"]))
    ga_cr = as_mapping(data.evals["ga-cr"]["weights"])
    ga_nocr = as_mapping(data.evals["ga-nocr"]["weights"])
    out["table4"] = write_table(folder / "table4", ["weight", "CR: intuitive", "CR: GA", "no CR: intuitive", "no CR: GA"],
                                [[t, intuitive[t], round(ga_cr[t], 4), intuitive[t],
                                  round(ga_nocr[t], 4) if t not in UNUSED_WITHOUT_CR else f"{ga_nocr[t]:.4f} (never used)"] for t in TERMS])
    prefixes = [""] + (["test:"] if data.test else [])
    verdicts = {(pre, fig): _verdict(data, pre, fig, a, b) for pre in prefixes for fig, a, b, _ in COMPARISONS}
    rows = []
    for pre in prefixes:
        for fig, a, b, _ in COMPARISONS:
            v = verdicts[pre, fig]
            c, pr = v["c"], v["paired"]
            rows.append([s["test_suite"] if pre else s["suite"], fig, LABELS[a], LABELS[b], round(c["median_a"], 1),
                         f"[{c['low_a']:,.0f}, {c['high_a']:,.0f}]", round(c["median_b"], 1), f"[{c['low_b']:,.0f}, {c['high_b']:,.0f}]",
                         round(pr["median_diff"], 1), f"[{pr['low']:,.0f}, {pr['high']:,.0f}]", f"{pr['p']:.3g}", f"{c['p']:.3g}",
                         round(c["cliffs_delta"], 3), magnitude(c["cliffs_delta"]),
                         f"{100 * data.evals[pre + a]['completed'].mean() / max(1, len(data.test_scenarios) if pre else n_scen):.1f}%",
                         f"{100 * data.evals[pre + b]['completed'].mean() / max(1, len(data.test_scenarios) if pre else n_scen):.1f}%"])
    out["stats"] = write_table(folder / "comparisons", ["suite", "comparison", "first (the finding's better)", "second",
                                                        "median S (first)", "95% CI", "median S (second)", "95% CI",
                                                        "median paired difference", "95% CI", "Wilcoxon p (paired)",
                                                        "Mann-Whitney p", "Cliff's delta", "effect",
                                                        "missions completed (first)", "missions completed (second)"], rows)
    head = ["where", "the paper's finding", "the paper", f"on {s['suite']} (training)", "holds"]
    if data.test:
        head += [f"on {s['test_suite']} (held out)", "holds"]
    verdict = []
    for fig, a, b, finding in COMPARISONS:
        row = [fig, finding, "holds (from a figure of single trials; no test)", verdicts["", fig]["text"],
               "yes" if verdicts["", fig]["holds"] else "no"]
        if data.test:
            row += [verdicts["test:", fig]["text"], "yes" if verdicts["test:", fig]["holds"] else "no"]
        verdict.append(row)
    blank = [""] * (2 if data.test else 0)
    for stat, key in (("median", "median"), ("mean", "mean"), ("standard deviation", "std")):
        verdict.append(["Table 3", f"{stat} of the GA runs' best scores (CR)", f"{PAPER_TABLE3[key]:,.2f}",
                        f"{t3[['standard deviation', 'median', 'mean'].index(stat)][1]:,.2f} ({what})", "-"] + blank)
    out["paper"] = write_table(folder / "paper_vs_run", head, verdict)
    causes = []
    for label in [lab for lab in data.evals]:
        f = data.evals[label]["failures"]
        suite = s["test_suite"] if label.startswith("test:") else s["suite"]
        causes.append([LABELS[label.removeprefix("test:")], suite, int(f.size), int((f >= 0).sum())]
                      + [int((f == k).sum()) for k in range(len(FAILURE_CAUSES))])
    out["failures"] = write_table(folder / "failures", ["weights and setting", "suite", "missions", "failed"] + list(FAILURE_CAUSES), causes)
    # where they failed: the scenarios in which at least 1% of some evaluation's missions failed
    where = []
    for pre, names in (("", data.scenarios), ("test:", data.test_scenarios)):
        labels = [lab for lab in data.evals if lab.startswith("test:") == bool(pre)]
        if not labels:
            continue
        per = np.array([(np.asarray(data.evals[lab]["failures"]) >= 0).mean(axis=0) for lab in labels])  # (labels, scenarios)
        for i in np.flatnonzero(per.max(axis=0) >= 0.01):
            where.append([names[i]] + [f"{100 * v:.1f}%" for v in per[:, i]])
        head_where = [lab.removeprefix("test:") for lab in labels]
    if where:
        out["failures_where"] = write_table(folder / "failures_by_scenario", ["scenario"] + [SHORT.get(h, h) for h in head_where], where)
    if data.test:
        gap = []
        for label in (lab for lab in data.evals if not lab.startswith("test:")):
            base = "intuitive-cr" if data.evals[label]["conflicts"] else "intuitive-nocr"
            row = [LABELS[label], round(float(np.median(data.evals[label]["S"])), 1), round(float(np.median(data.evals["test:" + label]["S"])), 1)]
            if label.startswith("intuitive"):
                row += ["-", "-", "-"]
            else:
                tr, te = (paired(data.evals[pre + label]["S"], data.evals[pre + base]["S"], seed=s["seed"]) for pre in ("", "test:"))
                row += [f"{tr['median_diff']:+,.0f} [{tr['low']:+,.0f}, {tr['high']:+,.0f}]",
                        f"{te['median_diff']:+,.0f} [{te['low']:+,.0f}, {te['high']:+,.0f}]",
                        f"{te['median_diff'] - tr['median_diff']:+,.0f}"]
            gap.append(row)
        out["gap"] = write_table(folder / "train_test_gap", ["weights and setting", f"median S on {s['suite']}", f"median S on {s['test_suite']}",
                                                             f"paired difference to the intuitive weights on {s['suite']} [95% CI]",
                                                             f"on {s['test_suite']}", "gap: advantage lost on the held-out suite (steps)"], gap)
    if data.study is not None:
        st = data.study
        out["study"] = write_table(folder / "trials_study", ["trials per weight set T", "reliability of a T-trial score",
                                                             "split-half Spearman (first T trials vs last half)", "chosen"],
                                   [[T, round(st["reliability"][T], 3), round(st["split_half"].get(T, float("nan")), 3),
                                     "yes" if T == st["chosen"] else ""] for T in st["reliability"]])
    if data.opt:
        arms = {"ga": data.ga["ga-cr"]} | data.opt
        rows = []
        for arm, aruns in arms.items():
            label = "ga-cr" if arm == "ga" else f"opt-{arm}"
            vb = np.array([r["best_score"] for r in aruns])
            row = [ARM_NAMES[arm], len(aruns), f"{_missions(aruns[0], n_scen):,}", round(float(np.median(vb)), 1), round(float(vb.min()), 1),
                   round(float(np.median(data.evals[label]["S"])), 1)]
            if data.test:
                row.append(round(float(np.median(data.evals["test:" + label]["S"])), 1))
                if arm == "ga":
                    row += ["-", "-"]
                else:
                    pr = paired(data.evals["test:" + label]["S"], data.evals["test:ga-cr"]["S"], seed=s["seed"])
                    row += [f"{pr['median_diff']:+,.0f} [{pr['low']:+,.0f}, {pr['high']:+,.0f}]", f"{pr['p']:.3g}"]
            rows.append(row)
        out["optimizers"] = write_table(folder / "optimizers", ["optimiser", "runs", "missions simulated per run",
                                                                "validated S of the winners (median of runs)", "best validated S",
                                                                f"the best winner: median S on {s['suite']}"]
                                        + ([f"on {s['test_suite']}", f"paired difference to the GA's on {s['test_suite']} [95% CI]",
                                            "Wilcoxon p"] if data.test else []), rows)
        if "nsga2" in data.opt:
            rows = []
            for k, r in enumerate(data.opt["nsga2"]):
                W, F, front = _front(r)
                order = np.argsort(F[front, 0], kind="stable")
                for w, f in zip(W[front][order], F[front][order]):
                    rows.append([k + 1, round(float(f[0]), 1), round(float(f[1]), 2)] + [round(float(v), 3) for v in w])
            out["pareto"] = write_table(folder / "pareto_front", ["run", "mean S (time), last generation's trials", "messages per mission"]
                                        + list(TERMS), rows)
    out["settings"] = write_table(folder / "settings", ["setting", "value"],
                                  [[k, json.dumps(v) if not isinstance(v, (int, float, str)) else v] for k, v in sorted(s.items())]
                                  + [["experiment id", data.key], ["versions", json.dumps(data.versions)],
                                     ["wall time (s), all sessions", round(data.wall_s, 1)], ["sessions (1: never resumed)", data.sessions]])
    return out


def _missions(run: dict[str, Any], n_scenarios: int) -> int:
    """Missions one optimiser run simulated: its training trials and its validations."""
    se = run["experiment_settings"]
    return int(run["generations"] * (se["population"] * se["trials"] + se.get("validation_trials", 0)) * n_scenarios)


def _front(run: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An NSGA-II run's survivors (weights, objectives) and the mask of their first front."""
    from rescuebots.optim.nsga2 import non_dominated_sort

    st = run["last_state"]
    W = np.array(st["parents"], dtype=np.float64).reshape(-1, 7)
    F = np.array(st["parent_F"], dtype=np.float64).reshape(W.shape[0], -1)
    return W, F, non_dominated_sort(F) == 0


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


def _history(run: dict[str, Any], validated: bool) -> list[float]:
    """Figure 2's curve of one run: the best validated score so far, or each generation's best."""
    if validated:
        return np.minimum.accumulate([v["score"] for v in run["validations"]]).tolist()
    return [g["best"] for g in run["history"]]


def _figures(data: ReportData, fig: Path) -> dict[str, Path]:
    from rescuebots.viz import figures

    fig.mkdir()
    s = data.settings
    cr = data.ga["ga-cr"]
    best_run = min(cr, key=lambda r: r["best_score"])
    what = "robust GA" if data.validated else "paper's GA"
    files = {"fig2": figures.score_by_generation(fig / "fig2", [_history(r, data.validated) for r in cr], best_index=cr.index(best_run),
                                                 validated=data.validated,
                                                 title=f"Figure 2: the {what}'s score by generation, with conflict resolution")}
    for name, (figname, better, other, _) in zip(("fig3", "fig4", "fig5"), COMPARISONS):
        files[name] = figures.paired_scores(fig / name, data.evals[other]["S"], data.evals[better]["S"], LABELS[other], LABELS[better],
                                            f"{figname}: {LABELS[better]} against {LABELS[other]}, trial by trial on {s['suite']}")
    for i, (figname, term) in enumerate(WEIGHT_FIGURES):
        panels = [("with conflict resolution", [as_mapping(r["best_weights"])[term] for r in cr], True),
                  ("without conflict resolution", [as_mapping(r["best_weights"])[term] for r in data.ga["ga-nocr"]],
                   term not in UNUSED_WITHOUT_CR)]
        files[f"fig{6 + i}"] = figures.weight_runs(fig / f"fig{6 + i}_{term}", panels, f"{figname}: the {term} weight of each GA run's winner")
    if data.opt:
        curves = {}
        for arm, aruns in ({"ga": cr} | data.opt).items():
            curves[ARM_NAMES[arm]] = [(np.arange(1, len(r["validations"]) + 1) * _missions(r, len(data.scenarios)) / max(1, r["generations"]),
                                       np.array(_history(r, True))) for r in aruns]
        files["optimizers"] = figures.validated_by_budget(fig / "optimizers", curves)
        if "nsga2" in data.opt:
            fronts = [(_front(r)[1], _front(r)[2]) for r in data.opt["nsga2"]]
            files["pareto"] = figures.pareto_front(fig / "pareto", fronts, ["mean suite score S (time), on the run's last training trials",
                                                                              "messages broadcast per mission"])
    return files


def _write_report(data: ReportData, tmp: Path) -> None:
    """Every file of the report, into the folder ``tmp``."""
    from rescuebots.experiment.reproduce import SMOKE_PRESETS
    from rescuebots.experiment.robust import RELIABILITY, STUDY_SETS, STUDY_TRIALS

    md = tables(data, tmp / "tables")
    files = _figures(data, tmp / "figures")
    s = data.settings
    text = [f"# Reproduction of the immunized multi-robot search and rescue experiment ({s['preset']} preset)", ""]
    if s["preset"] in SMOKE_PRESETS or s["suite"] == "smoke":
        text += [f"> **A smoke test, not a result.** The {s['preset']} preset runs on {len(data.scenarios)} small scenarios "
                 f"(`{s['suite']}`) with a few short GA runs, to show that every step works in minutes. "
                 "Its verdicts, statistics and weights mean nothing; run the full preset for results.", ""]
    ga_what = (f"the robust GA (parents re-scored each generation on {s['ga_trials'] or data.study['chosen']} fresh trials per weight set, "
               f"each generation's champion validated on {s['validation_trials']} trials, "
               + ("a fixed budget of generations" if not s.get("converge", 1) else "the paper's stopping rule") + ")"
               if data.validated else f"the paper's GA ({s['ga_trials']} trial per weight set per generation)")
    text += [f"Experiment `{data.key}`. Suite `{s['suite']}` ({len(data.scenarios)} scenarios, hash {s['suite_hash']}, kept in the store)"
             + (f"; held-out suite `{s['test_suite']}` ({len(data.test_scenarios)} scenarios, hash {s['test_suite_hash']}), "
                "which no optimiser ever scored on" if data.test else "") + "; "
             f"{s['ga_runs']} runs of {ga_what} per setting, population {s['population']}, at most {s['max_generations']} generations; "
             f"{s['final_trials']} trials per evaluation; seed {s['seed']}; {_wall(data)}; "
             f"versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
             "Lower scores are better everywhere: S is the sum over the suite's scenarios of each mission's steps, "
             "a failed mission counted at its penalty. Every comparison is paired: both sides are scored on the same trials.", "",
             "## What holds", "",
             "Each finding is stated as the paper states it, with the side it says is better first. It holds here when that "
             "side's paired difference is below zero and the Wilcoxon signed-rank test gives p < 0.05.", "", md["paper"], ""]
    if data.study is not None:
        st = data.study
        text += ["## How many trials per weight set (the trials study)", "",
                 f"{len(st['reliability'])} choices were measured before the GA ran: {STUDY_SETS} weight sets near the intuitive ones "
                 f"(each weight plus N(0, 0.3)) were scored on {STUDY_TRIALS} trials each, with conflict resolution and common random "
                 f"numbers. One trial's noise has a standard deviation of {np.sqrt(st['within']):,.0f} "
                 f"({100 * np.sqrt(st['within']) / st['mean']:.1f}% of the mean S; the median over the weight sets is "
                 f"{st['sd_median']:,.0f}): in {100 * st['failed_trials']:.1f}% of the trials a mission failed and its penalty "
                 "entered S. The spread of the weight sets' true scores (the variance of their means less what the trials add) is "
                 + (f"{np.sqrt(st['between']):,.0f} ({100 * np.sqrt(st['between']) / st['mean']:.1f}%)" if st["between"] > 0
                    else "not distinguishable from zero") +
                 ". The reliability of a T-trial score is between / (between + within / T): the share of the differences "
                 "between two weight sets' scores that comes from their weights. "
                 + (f"The GA uses the smallest T that reaches a reliability of {RELIABILITY}: T = {st['chosen']}."
                    if st["reached"] else f"None of the choices reaches a reliability of {RELIABILITY}; the GA uses the largest "
                    f"the budget allows, T = {st['chosen']}, and its selection among close weight sets stays noisy. "
                    "That is why each run's winner is chosen on the validation batch, and each reported weight set is "
                    "judged on the final evaluations."), "", md["study"], ""]
    text += ["## Table 2: the best weight set of the GA (conflict resolution)", "",
             ("The winner of the run with the best validated score." if data.validated else
              "The best training score of all runs (one lucky trial can decide it)."), "", md["table2"], "",
             "## Table 3: the best scores of the GA runs (conflict resolution)", "", md["table3"], "",
             "## Table 4: the four weight sets", "",
             "Without conflict resolution the cost is equation 3 alone, which has no priority and no obstacles terms: "
             "those two weights are never used there, and their values are arbitrary.", "", md["table4"], "",
             "## The comparisons, with the statistics the paper lacks", "",
             "Median suite score S with a 95% bootstrap interval; the median paired difference (first minus second, "
             "negative: the first is better) with its interval and the Wilcoxon signed-rank test; the Mann-Whitney U test "
             "and Cliff's delta on the two samples; the share of missions that finished within the step limit.", "", md["stats"], ""]
    if data.test:
        text += ["## Training and held-out suites: the gap", "",
                 f"Every reported weight set is scored on both suites. The suites differ in difficulty, so the raw scores are not "
                 f"compared; what is compared is how much better than the intuitive weights (of the same setting) a weight set is "
                 f"on each: the median paired difference in steps of S, trial by trial (negative: better than intuitive). The "
                 f"median is robust to the rare failed missions, whose penalty can move a median S by tens of thousands. A positive "
                 f"gap is advantage that `{s['suite']}` gave and `{s['test_suite']}` took back: overfitting.", "",
                 md["gap"], ""]
    if data.opt:
        text += ["## Other optimisers at the same budget", "",
                 f"With conflict resolution, each optimiser ran {s['optimizer_runs']} time(s) with the GA's population, trials and "
                 "generations, and the same validation batch; its winner is its champion with the best validated score. "
                 "NSGA-II minimises mission time (mean S) and messages per mission together; its winner here is the "
                 "champion of least time, and its front is below.", "", md["optimizers"], "",
                 "![Best validated S against missions simulated](figures/optimizers.png)", ""]
        if "pareto" in md:
            text += ["### NSGA-II: the Pareto front of time and messages", "",
                     "Each run's survivors after its last generation, scored on that generation's training trials (so two runs' "
                     "fronts lie on different trials); the first front is what no other survivor beats on both.", "", md["pareto"], "",
                     "![The NSGA-II front](figures/pareto.png)", ""]
    text += ["## Why missions failed", "",
             "A mission that did not finish within the step limit ended in a *deadlock* (every robot able to help "
             "was waiting at a part for helpers), was *lost in the search* (a part was never sensed by any robot), "
             f"or failed for another reason (parts found but not brought in time). Waiting robots give up after "
             f"{_patience(data)}.", "", md["failures"], ""]
    if "failures_where" in md:
        text += ["The scenarios in which at least 1% of some evaluation's missions failed, with the share that failed in each:", "",
                 md["failures_where"], ""]
    text += ["## Figures", ""]
    captions = {"fig2": "Figure 2: score by generation", "fig3": "Figure 3", "fig4": "Figure 4", "fig5": "Figure 5"}
    for name, path in files.items():
        if name in ("optimizers", "pareto"):
            continue
        cap = captions.get(name, path.stem.replace("_", " "))
        text += [f"![{cap}](figures/{path.name})", ""]
    text += ["## Settings", "", md["settings"]]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
