"""The report of a reproduction, built from the store alone (``rescuebots report``).

Writes into the output folder: ``report.md`` (readable on its own, figures embedded), ``tables/``
(each table as Markdown and CSV) and ``figures/`` (each figure as PNG and SVG). Everything is
written to a folder beside it first and renamed into place at the end
(:func:`rescuebots.fileio.write_folder`), so a failed report never leaves a half-written one, and
a folder holding anything this program did not write there is refused, untouched.

Everything comes from the store: the settings, the regimes, the scenarios (their full data), every
mission's result and the time of every session. Moving or deleting the suite's files changes
nothing in a rebuilt report. Every finding is stated per regime and per suite, with the scenario
as the unit of inference (:mod:`rescuebots.experiment.stats`): per-scenario paired effects, a
two-level bootstrap interval, the signed-rank test across scenarios beside the trial-level one,
a Holm correction over the report's whole family of tests, missions completed and the time of the
missions both sides complete beside S, and a leave-one-scenario-out check.

A reproduction stored before regimes were named (one regime, labels without one) is read as the
``extended`` regime, which is what it ran, and the report says so.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.experiment import stats
from rescuebots.experiment.findings import (
    FINDING_HEADER,
    Finding,
    finding_cells,
    holm_adjust,
    interval_text,
    signed_text,
    unfinished,
    write_table,
)
from rescuebots.formatting import percent
from rescuebots.model.cost import TERMS
from rescuebots.model.weights import NAMED, as_mapping, as_vector
from rescuebots.scenarios.regimes import LEGACY, get_regime
from rescuebots.runs.kinds import find_experiment
from rescuebots.store import Store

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
          "opt-nsga2": "NSGA-II weights (fastest of its front), conflict resolution",
          "intuitive-only-in-process": "intuitive weights, the in-process decision alone",
          "intuitive-only-in-bound": "intuitive weights, the in-bound decision alone",
          "intuitive-only-aiding": "intuitive weights, the aiding decision alone"}


SHORT = {"ga-cr": "GA (CR)", "ga-nocr": "GA (no CR)", "intuitive-cr": "intuitive (CR)", "intuitive-nocr": "intuitive (no CR)",
         "opt-cma": "CMA-ES (CR)", "opt-random": "random search (CR)", "opt-nsga2": "NSGA-II (CR)",
         "intuitive-only-in-process": "in-process only", "intuitive-only-in-bound": "in-bound only",
         "intuitive-only-aiding": "aiding only"}


#: Figures 6 to 11 of the paper, then ours for obstacles.
WEIGHT_FIGURES = (("Figure 6", "angle"), ("Figure 7", "distance"), ("Figure 8", "velocity"), ("Figure 9", "priority"),
                  ("Figure 10", "cost"), ("Figure 11", "effort"), ("Figure 12 (ours)", "obstacles"))


#: Terms the cost never uses without conflict resolution: equation 3 (the bid) has neither.
UNUSED_WITHOUT_CR = ("priority", "obstacles")


ARM_NAMES = {"ga": "GA (robust)", "cma": "CMA-ES", "random": "random search", "nsga2": "NSGA-II"}


#: The tag of the held-out suites pooled (their scenarios taken together).
POOLED = "pooled"


@dataclass
class ReportData:
    """What the report shows, read from the store."""

    key: str
    settings: dict[str, Any]
    regimes: list[str] = field(default_factory=list)
    legacy: bool = False  # stored before regimes were named
    tags: list[str] = field(default_factory=list)  # train, test-1, ...
    suites: dict[str, str] = field(default_factory=dict)  # tag -> suite name
    scenarios: dict[str, list[str]] = field(default_factory=dict)  # tag -> scenario names
    ga: dict[tuple[str, str], list[dict[str, Any]]] = field(default_factory=dict)  # (regime, label) -> runs
    opt: dict[tuple[str, str], list[dict[str, Any]]] = field(default_factory=dict)  # (regime, arm) -> runs
    study: dict[str, dict[str, Any]] = field(default_factory=dict)  # regime -> the trials study's figures
    over_runs: dict[str, dict[str, Any]] = field(default_factory=dict)  # regime -> a comparison of optimisers in the store on these suites
    evals: dict[str, dict[str, Any]] = field(default_factory=dict)  # REGIME/TAG/ARM -> weights, S, scores, steps, done, failures
    wall_s: float = 0.0
    sessions: int = 0
    patience: dict[str, list[int]] = field(default_factory=dict)  # regime -> the wait_patience values in effect (0: none)
    versions: dict[str, str] = field(default_factory=dict)

    @property
    def validated(self) -> bool:
        """Whether the GA runs chose their winners on a validation batch."""
        return bool(self.settings.get("validation_trials", 0))

    @property
    def held_out(self) -> list[str]:
        """The tags of the held-out suites."""
        return [t for t in self.tags if t != "train"]

    @property
    def optimizers(self) -> list[str]:
        """The other optimisers' arms, in order."""
        return list(dict.fromkeys(arm for _, arm in self.opt))

    def ev(self, regime: str, tag: str, arm: str) -> dict[str, Any]:
        """One evaluation; ``tag`` :data:`POOLED` joins the held-out suites' scenarios."""
        if tag != POOLED:
            return self.evals[f"{regime}/{tag}/{arm}"]
        parts = [self.evals[f"{regime}/{t}/{arm}"] for t in self.held_out]
        out = {k: np.concatenate([p[k] for p in parts], axis=1) for k in ("scores", "steps", "done", "failures")}
        return out | {"S": out["scores"].sum(axis=1), "weights": parts[0]["weights"], "conflicts": parts[0]["conflicts"]}

    def names(self, tag: str) -> list[str]:
        """The scenarios of a suite tag (or of the held-out suites pooled)."""
        return [n for t in self.held_out for n in self.scenarios[t]] if tag == POOLED else self.scenarios[tag]

    def suite_label(self, tag: str) -> str:
        """``paper50`` or ``test50 (held out)`` or ``the 5 held-out suites pooled``."""
        if tag == POOLED:
            return f"the {len(self.held_out)} held-out suites pooled"
        return self.suites[tag] + ("" if tag == "train" else " (held out)")

    @property
    def finding_tags(self) -> list[str]:
        """The suites each finding is stated on: training, each held-out one, and their pool."""
        return self.tags + ([POOLED] if len(self.held_out) > 1 else [])


def _runs(store: Store, key: str, kind: str, regime: str, expect: int, what: str) -> list[dict[str, Any]]:
    runs = []
    for exp_key, exp in store.experiments(kind).items():
        if exp.get("parent") != key or exp.get("regime", LEGACY) != regime:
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


def _stored_label(data: ReportData, label: str) -> str:
    """The label an evaluation is stored under: as given, or, in a store from before regimes, the
    earlier ``ARM`` (training) and ``test:ARM`` (its one held-out suite)."""
    if not data.legacy:
        return label
    _, tag, arm = label.split("/")
    return arm if tag == "train" else f"test:{arm}"


def load_report_data(store: Store, key: str | None = None) -> ReportData:
    """Read the reproduction ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished reproduction, or several and no key.
    """
    from rescuebots.experiment.reproduce.robust import STUDY_LABEL, study_figures
    from rescuebots.experiment.reproduce.spec import (
        OPTIMIZER_ARMS,
        evaluation_plan,
        option,
        suite_name,
        suite_tags,
        trials_of,
    )

    key = find_experiment(store, "reproduce", key)
    settings = dict(store.experiments("reproduce")[key])
    legacy = "regime" not in settings
    if legacy:  # stored before regimes and several held-out suites: what it ran, in today's terms
        settings["regime"] = [LEGACY]
        settings["test_suites"] = [settings["test_suite"]] if settings.get("test_suite") else []
        settings["test_suite_hashes"] = [settings["test_suite_hash"]] if settings.get("test_suite") else []
    for r in settings["regime"]:
        get_regime(r, source=str(store.path), field="regime")  # a regime this version does not know is refused, not guessed
    data = ReportData(key=key, settings=settings, regimes=list(settings["regime"]), legacy=legacy, tags=suite_tags(settings))
    hashes = [settings["suite_hash"]] + list(settings["test_suite_hashes"])
    for tag, h in zip(data.tags, hashes):
        suite = store.suite(h)
        data.suites[tag] = suite_name(settings, tag)
        data.scenarios[tag] = [sc.name for sc in suite]
        if tag == "train":
            for regime in data.regimes:
                data.patience[regime] = sorted({sc.protocol.wait_patience or 0 for sc in get_regime(regime).apply_all(suite)})
    for regime in data.regimes:
        if settings["ga_trials"] == 0:
            data.study[regime] = study_figures(store, key, STUDY_LABEL if legacy else f"{regime}/trials-study", option(settings, "objective"))
        for label in ("ga-cr", "ga-nocr"):
            data.ga[regime, label] = _runs(store, key, f"reproduce-{label}", regime, settings["ga_runs"], f"{regime}: {label}")
            data.versions = data.ga[regime, label][0]["versions"]
        if option(settings, "optimizer_runs"):
            for arm in OPTIMIZER_ARMS:
                data.opt[regime, arm] = _runs(store, key, f"reproduce-opt-{arm}", regime, settings["optimizer_runs"],
                                              f"{regime}: optimiser {arm}")
    for label, _, _, tag, _ in evaluation_plan(settings):
        chunks = store.chunks(key, _stored_label(data, label))
        if sum(c["trials"] for c in chunks) != trials_of(settings, tag):
            raise unfinished(store, key, "reproduce", f"evaluation {label}")
        arrays = {k: np.array([row for c in chunks for row in c[k]]) for k in ("scores", "steps", "done", "failures")}
        arrays["done"] = arrays["done"].astype(bool)
        data.evals[label] = {"weights": chunks[0]["weights"], "conflicts": chunks[0]["conflicts"], "seed": chunks[0]["seed"],
                             "S": arrays["scores"].sum(axis=1)} | arrays
    data.wall_s, data.sessions = store.wall_time(key)
    data.over_runs = optimizers_over_runs(store, settings, data.regimes)
    return data


def optimizers_over_runs(store: Store, settings: dict[str, Any], regimes: list[str]) -> dict[str, dict[str, Any]]:
    """The finished comparisons of optimisers over runs (``rescuebots optimizers``) that ``store``
    holds on the reproduction's training suite and held-out suites, one per regime of ``regimes``
    (the first by key when there are several): regime -> ``key``, ``settings`` and per sample
    (``train``, ``test``) the rows of :func:`rescuebots.experiment.optimizers.report.optimizer_rows`."""
    from rescuebots.experiment.optimizers.report import SAMPLES, load_optimizers_data, optimizer_rows, run_outcomes
    from rescuebots.experiment.optimizers.runner import is_finished
    from rescuebots.experiment.reproduce.spec import option

    out: dict[str, dict[str, Any]] = {}
    tests = list(option(settings, "test_suites"))
    if not tests:
        return out
    for okey, os_ in sorted(store.experiments("optimizers").items()):
        regime = os_.get("regime")
        if (regime in regimes and regime not in out and os_.get("suite_hash") == settings["suite_hash"]
                and list(os_.get("test_suites", [])) == tests and is_finished(store, okey, os_)):
            od = load_optimizers_data(store, okey)
            rows = {suite: optimizer_rows(od, run_outcomes(od, suite), suite) for suite in SAMPLES}
            out[regime] = {"key": okey, "settings": os_, "rows": rows}
    return out


#: The optimisers' objectives as the report names them.
OBJECTIVE_NAMES = {"mean": "mean S", "q90": "90th percentile of S", "median": "median S", "trimmed": "trimmed mean S (a fifth off each end)"}


def study_text(data: ReportData, regime: str, st: dict[str, Any]) -> str:
    """The paragraph of the trials study of ``regime``: its design, its noise, its choice."""
    from rescuebots.experiment.reproduce.robust import RELIABILITY

    used = data.ga[regime, "ga-cr"][0]["experiment_settings"]["trials"]
    vc, vcb = st["components"], st["components_better"]
    if st["design"] == "ga-box":
        design = (f"{st['sets']} weight sets drawn uniformly in [-1, 1]^7, the distribution the GA starts from and searches, were "
                  f"scored on {st['trials']} trials each, with conflict resolution and common random numbers. The trials make three "
                  f"batches of {st['batch']}: the first picks the better half of the sets by mean S (the competitors the GA must tell "
                  "apart once it selects), the other two measure.")
    else:
        design = (f"{st['sets']} weight sets near the intuitive ones (each weight plus N(0, 0.3)) were scored on {st['trials']} "
                  f"trials each (the earlier study's design), in three batches of {st['batch']}.")
    def sd(v: float) -> str:
        return f"{np.sqrt(v):,.0f}" if v >= 0 else f"negative ({v:,.0f} steps squared)"
    text = (f"{len(st['split_half']['mean'])} budgets were measured before the GA ran. {design} A score's **split-half "
            "reliability** is the correlation across sets between the objective on T trials of one measuring batch and on T "
            "other trials of the other: how much of the spread of T-trial scores is the sets'. It needs no variance estimate, so "
            "nothing is clipped, and it applies to the robust objectives too. For the mean S, a two-way analysis of variance "
            "over sets and the common trials also gives the variance components, unclipped (a trial's common luck, which "
            f"shifts every set alike, is taken out): over all sets the true mean S varies with a standard deviation of "
            f"{sd(vc['between'])} against {sd(vc['resid'])} for one trial's own noise; among the better half, {sd(vcb['between'])} "
            f"against {sd(vcb['resid'])}. In {100 * st['failed_trials']:.1f}% of the study's trials a mission failed and its "
            f"penalty entered S. ")
    rel = st["split_half_better"][st["objective"]]
    name = OBJECTIVE_NAMES[st["objective"]]
    n = len(st["better"])

    def r_ci(r: float) -> str:
        lo, hi = stats.fisher_interval(r, n)
        return f"{r:.2f} [{lo:.2f}, {hi:.2f}]"

    if st["reached"]:
        text += (f"The GA scores by the {name}; it takes the smallest T whose reliability among the better half reaches "
                 f"{RELIABILITY}: T = {st['chosen']} ({r_ci(rel[st['chosen']])}; intervals by Fisher's z over the {n} sets).")
    else:
        text += (f"The GA scores by the {name}; no budget measured reaches a reliability of {RELIABILITY} among the better half "
                 f"(at most {max(rel.values()):.2f}), so it takes the largest, T = {st['chosen']} ({r_ci(rel[st['chosen']])}; "
                 f"intervals by Fisher's z over the {n} sets).")
    best = max(st["split_half_better"], key=lambda o: st["split_half_better"][o][st["chosen"]])
    if best != st["objective"]:
        text += (f" At that budget the {OBJECTIVE_NAMES[best]} is the most reliable objective among the better half "
                 f"({r_ci(st['split_half_better'][best][st['chosen']])}): a setting `objective: {best}` would tune it instead; "
                 f"the preset keeps the {name}, which the final evaluations compare.")
    if not st["reached"]:
        text += (" Among close competitors the GA may then select on noise; the validation batch and the final evaluations, "
                 "on many more trials, do the judging.")
    if best != st["objective"]:
        text += (f" The {OBJECTIVE_NAMES[best]}'s lead is a lead, not a finding: one block of {st['batch']} trials, the best of "
                 f"{len(st['split_half_better'])} objectives measured.")
    text += (" By construction the median and the trimmed mean equal the mean at one or two trials (the median of two is "
             "their mean; a fifth of fewer than five trials leaves none out), so their rows there repeat the mean's. The better "
             "half of sets drawn from the whole box spreads wider than the GA's rivals in its last generations, so these "
             "reliabilities are an upper guide for those.")
    if used != st["chosen"]:
        text += f" (The GA runs of this store used T = {used}: the study's rule then was another.)"
    return text


def _pair(data: ReportData, regime: str, tag: str, first: str, second: str) -> dict[str, Any]:
    a, b = data.ev(regime, tag, first), data.ev(regime, tag, second)
    return stats.paired_finding({k: a[k] for k in ("scores", "steps", "done")}, {k: b[k] for k in ("scores", "steps", "done")},
                                names=data.names(tag), seed=data.settings["seed"])


def findings(data: ReportData) -> list[Finding]:
    """Every test of the report, Holm-corrected together: the paper's three findings in each regime
    on each suite (and the held-out suites pooled), then, with ``decisions: 1``, each conflict
    decision alone against none and all three against none (intuitive weights, training suite)."""
    from rescuebots.experiment.reproduce.spec import DECISION_ARMS, option

    out = []
    for regime in data.regimes:
        for tag in data.finding_tags:
            for fig, better, other, text in COMPARISONS:
                out.append(Finding("paper", regime, tag, fig, better, other, text, _pair(data, regime, tag, better, other)))
        if option(data.settings, "decisions"):
            for arm in ["intuitive-cr", *DECISION_ARMS]:
                what = "all three decisions" if arm == "intuitive-cr" else SHORT[arm]
                out.append(Finding("decision", regime, "train", arm, arm, "intuitive-nocr", f"{what} against none",
                                   _pair(data, regime, "train", arm, "intuitive-nocr")))
    return holm_adjust(out)


def _short_cell(f: Finding) -> str:
    """A finding in a cell of the 'what holds' table: the call and the mean paired difference."""
    r = f.result
    word = {"first better": "holds", "second better": "reversed", "no difference": "no"}[f.call]
    return f"{word}: {signed_text(r['mean_diff'])} {interval_text(r['mean_diff_low'], r['mean_diff_high'])}, p(Holm) {f.p_adjusted:.2g}"


def _finding_row(data: ReportData, f: Finding) -> list[Any]:
    return [f.regime, data.suite_label(f.tag), f.name, LABELS[f.first], LABELS[f.second]] + finding_cells(f)


def _penalised(e: dict[str, Any]) -> np.ndarray:
    """Whether some mission of each trial failed, (trials,)."""
    return ~np.asarray(e["done"], dtype=bool).all(axis=1)


def tables(data: ReportData, folder: Path, family: list[Finding]) -> dict[str, str]:
    """Write every table; returns their Markdown by name."""
    from rescuebots.engine.api import FAILURE_CAUSES

    folder.mkdir(parents=True, exist_ok=True)
    out: dict[str, str] = {}
    s = data.settings
    # the paper's findings, a row per finding and regime, a column per suite
    paper = [f for f in family if f.kind == "paper"]
    by = {(f.regime, f.tag, f.name): f for f in paper}
    rows = []
    for fig, _, _, finding in COMPARISONS:
        for regime in data.regimes:
            rows.append([fig, finding, regime, "holds (from a figure of single trials; no test)"]
                        + [_short_cell(by[regime, tag, fig]) for tag in data.finding_tags])
    out["paper"] = write_table(folder / "paper_vs_run", ["where", "the paper's finding", "regime", "the paper"]
                               + [f"on {data.suite_label(t)}" for t in data.finding_tags], rows)
    out["stats"] = write_table(folder / "comparisons", FINDING_HEADER, [_finding_row(data, f) for f in paper])
    decisions = [f for f in family if f.kind == "decision"]
    if decisions:
        rows = []
        for regime in data.regimes:
            full = next(f for f in decisions if f.regime == regime and f.first == "intuitive-cr")
            for f in (f for f in decisions if f.regime == regime):
                share = (f.result["mean_diff"] / full.result["mean_diff"]) if full.result["mean_diff"] else float("nan")
                rows.append(_finding_row(data, f)[:1] + [f.text] + _finding_row(data, f)[5:]
                            + ["-" if f is full else ("nan" if not np.isfinite(share) else f"{100 * share:.0f}%")])
        out["decisions"] = write_table(folder / "decisions", ["regime", "decisions on (against none)"] + FINDING_HEADER[5:]
                                       + ["share of all three's mean effect"], rows)
    # Tables 2 and 3 per regime, with the paper's beside
    t2, t3 = [], []
    for regime in data.regimes:
        runs = data.ga[regime, "ga-cr"]
        best_run = min(runs, key=lambda r: r["best_score"])
        t2 += [[regime, t, round(v, 4)] for t, v in as_mapping(best_run["best_weights"]).items()]
        bests = np.array([r["best_score"] for r in runs])
        e = data.ev(regime, "train", "ga-cr")
        pen = _penalised(e)
        t3.append([regime, round(float(np.std(bests, ddof=1)) if bests.size > 1 else 0.0, 1), round(float(np.median(bests)), 1),
                   round(float(np.mean(bests)), 1), len(bests), round(float(np.median(e["S"])), 1), round(float(np.mean(e["S"])), 1),
                   f"{100 * pen.mean():.1f}%", f"{100 * (e['S'] > 100_000).mean():.1f}%"])
    t3.append(["the paper", PAPER_TABLE3["std"], PAPER_TABLE3["median"], PAPER_TABLE3["mean"], 15, "-", "-", "-",
               "\"a good portion\" of intuitive-CR trials"])
    what = "validated" if data.validated else "best training"
    out["table2"] = write_table(folder / "table2", ["regime", "weight", "value"], t2)
    out["table3"] = write_table(folder / "table3", ["regime", f"std of the GA runs' {what} scores", "median", "mean", "runs",
                                                    f"final evaluation of Table 2's weights: median S ({s['final_trials']} trials)",
                                                    "mean S", "trials with a failed (penalised) mission", "trials with S above 100,000"], t3)
    intuitive = as_mapping(as_vector(NAMED["intuitive"]))
    t4 = []
    for regime in data.regimes:
        ga_cr = as_mapping(data.ev(regime, "train", "ga-cr")["weights"])
        ga_nocr = as_mapping(data.ev(regime, "train", "ga-nocr")["weights"])
        t4 += [[regime, t, intuitive[t], round(ga_cr[t], 4), intuitive[t],
                round(ga_nocr[t], 4) if t not in UNUSED_WITHOUT_CR else f"{ga_nocr[t]:.4f} (never used)"] for t in TERMS]
    out["table4"] = write_table(folder / "table4", ["regime", "weight", "CR: intuitive", "CR: GA", "no CR: intuitive", "no CR: GA"], t4)
    # the scale of S: what the penalties make of it
    scale = []
    for regime in data.regimes:
        for arm in ("ga-cr", "intuitive-cr", "ga-nocr", "intuitive-nocr"):
            e = data.ev(regime, "train", arm)
            failed = (~e["done"]).sum(axis=1)
            penalty_part = np.where(e["done"], 0, e["scores"]).sum(axis=1)
            steps_done = np.where(e["done"], e["scores"], 0).sum(axis=1)
            scale.append([regime, LABELS[arm], round(float(np.mean(e["S"])), 1), round(float(np.median(e["S"])), 1),
                          round(float(failed.mean()), 3), round(float(penalty_part.mean()), 1), round(float(steps_done.mean()), 1),
                          round(float(e["steps"][e["done"]].mean()) if e["done"].any() else float("nan"), 1),
                          f"{100 * _penalised(e).mean():.1f}%"])
    out["scale"] = write_table(folder / "scale_of_S", ["regime", "weights and setting", "mean S", "median S",
                                                       "failed missions per trial (mean)", "of mean S: penalties",
                                                       "of mean S: steps of completed missions", "steps of a completed mission (mean)",
                                                       "trials with a failed mission"], scale)
    # why and where missions failed
    causes = []
    for label, e in data.evals.items():
        regime, tag, arm = label.split("/")
        f = e["failures"]
        causes.append([regime, LABELS[arm], data.suites[tag], int(f.size), int((f >= 0).sum())]
                      + [int((f == k).sum()) for k in range(len(FAILURE_CAUSES))])
    out["failures"] = write_table(folder / "failures", ["regime", "weights and setting", "suite", "missions", "failed"] + list(FAILURE_CAUSES),
                                  causes)
    where = []
    for regime in data.regimes:
        labels = [lab for lab in data.evals if lab.startswith(f"{regime}/train/")]
        per = np.array([(data.evals[lab]["failures"] >= 0).mean(axis=0) for lab in labels])  # (labels, scenarios)
        for i in np.flatnonzero(per.max(axis=0) >= 0.01):
            where.append([regime, data.scenarios["train"][i]] + [f"{100 * per[k, i]:.1f}%" for k in range(len(labels))])
    if where:
        arms = [lab.split("/")[2] for lab in data.evals if lab.startswith(f"{data.regimes[0]}/train/")]
        out["failures_where"] = write_table(folder / "failures_by_scenario", ["regime", "scenario"] + [SHORT[a] for a in arms], where)
    # the train / held-out gap: the advantage over the intuitive weights on each
    if data.held_out:
        gap = []
        for regime in data.regimes:
            for arm in [a for a in ("ga-cr", "ga-nocr") + tuple(f"opt-{o}" for o in data.optimizers)]:
                base = "intuitive-nocr" if arm == "ga-nocr" else "intuitive-cr"
                cells = []
                for tag in ["train", POOLED if len(data.held_out) > 1 else data.held_out[0]]:
                    r = _pair(data, regime, tag, arm, base)
                    cells.append(f"{signed_text(r['mean_diff'])} {interval_text(r['mean_diff_low'], r['mean_diff_high'])}")
                gap.append([regime, LABELS[arm], *cells])
        held = data.suite_label(POOLED if len(data.held_out) > 1 else data.held_out[0])
        out["gap"] = write_table(folder / "train_test_gap", ["regime", "weights and setting",
                                                             f"mean paired difference to the intuitive weights on {data.suites['train']} [95% CI]",
                                                             f"on {held}"], gap)
    if data.study:
        from rescuebots.optim.objectives import OBJECTIVES

        rows = []
        for regime, st in data.study.items():
            used = data.ga[regime, "ga-cr"][0]["experiment_settings"]["trials"]
            for o in OBJECTIVES:
                for T in st["split_half"][o]:
                    vc = st["components_better"] if o == "mean" else None
                    lo, hi = stats.fisher_interval(st["split_half_better"][o][T], len(st["better"]))
                    rows.append([regime, OBJECTIVE_NAMES[o], T, round(st["split_half"][o][T], 3), round(st["split_half_better"][o][T], 3),
                                 f"[{lo:.2f}, {hi:.2f}]",
                                 round(vc[f"reliability_{T}"], 3) if vc else "-",
                                 "yes" if o == st["objective"] and T == used else ""])
        out["study"] = write_table(folder / "trials_study", ["regime", "objective", "trials per weight set T",
                                                             "split-half reliability of a T-trial score, all sets",
                                                             "the same, the better half",
                                                             "its 95% interval (Fisher's z over the better half's sets)",
                                                             "the better half: variance components (mean S only)", "the GA's"], rows)
    if data.over_runs:
        from rescuebots.experiment.optimizers.report import optimizer_table

        for regime, o in data.over_runs.items():
            for suite, rows_ in o["rows"].items():
                out[f"over_runs/{regime}/{suite}"] = optimizer_table(rows_, folder / f"over_runs_{regime}_{suite}",
                                                                     len(o["settings"]["optimizers"]))
    if data.opt:
        rows = []
        test_tag = POOLED if len(data.held_out) > 1 else (data.held_out[0] if data.held_out else None)
        for regime in data.regimes:
            for arm, aruns in ({"ga": data.ga[regime, "ga-cr"]} | {a: data.opt[regime, a] for a in data.optimizers}).items():
                label = "ga-cr" if arm == "ga" else f"opt-{arm}"
                vb = np.array([r["best_score"] for r in aruns])
                row = [regime, ARM_NAMES[arm], len(aruns), f"{_missions(aruns[0], len(data.scenarios['train'])):,}",
                       round(float(np.median(vb)), 1), round(float(vb.min()), 1), round(float(np.mean(data.ev(regime, "train", label)["S"])), 1)]
                if test_tag:
                    row.append(round(float(np.mean(data.ev(regime, test_tag, label)["S"])), 1))
                    if arm == "ga":
                        row += ["-", "-"]
                    else:
                        r = _pair(data, regime, test_tag, label, "ga-cr")
                        row += [f"{signed_text(r['mean_diff'])} {interval_text(r['mean_diff_low'], r['mean_diff_high'])}", f"{r['scenario_p']:.3g}"]
                rows.append(row)
        out["optimizers"] = write_table(folder / "optimizers", ["regime", "optimiser", "runs", "missions simulated per run",
                                                                "validated S of the winners (median of runs)", "best validated S",
                                                                f"the best winner: mean S on {data.suites['train']}"]
                                        + ([f"on {data.suite_label(test_tag)}", "mean paired difference to the GA's there [95% CI]",
                                            "signed-rank p across scenarios (uncorrected)"] if test_tag else []), rows)
        if "nsga2" in data.optimizers:
            rows = []
            for regime in data.regimes:
                for k, r in enumerate(data.opt[regime, "nsga2"]):
                    W, F, front = _front(r)
                    order = np.argsort(F[front, 0], kind="stable")
                    for w, f in zip(W[front][order], F[front][order]):
                        rows.append([regime, k + 1, round(float(f[0]), 1), round(float(f[1]), 2)] + [round(float(v), 3) for v in w])
            out["pareto"] = write_table(folder / "pareto_front", ["regime", "run", "mean S (time), last generation's trials",
                                                                  "messages per mission"] + list(TERMS), rows)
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
    from rescuebots.optim.nsga2 import non_dominated_sort, survivors

    W, F = survivors(run["last_state"])
    return W, F, non_dominated_sort(F) == 0


def _patience(data: ReportData, regime: str) -> str:
    """The suite's waiting patience in a regime, in words."""
    words = ["never (the paper's protocol)" if p == 0 else f"{p} steps, or up to half as long again" for p in data.patience[regime]]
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


def _stopping(runs: list[dict[str, Any]], settings: dict[str, Any]) -> str:
    """How the GA runs ended, in words (Figure 2 and the text)."""
    from rescuebots.experiment.reproduce.spec import option

    fired = sum(r["reason"] == "converged" for r in runs)
    if not option(settings, "converge"):
        return f"the stopping rule was off: every run ran its {settings['max_generations']} generations"
    return (f"the paper's stopping rule (best score within 1% over 3 generations) fired in {fired} of {len(runs)} runs; "
            f"the others ran to the cap of {settings['max_generations']} generations")


def _figures(data: ReportData, fig: Path, family: list[Finding]) -> dict[str, Path]:
    from rescuebots.viz import figures

    fig.mkdir()
    files: dict[str, Path] = {}
    what = "robust GA" if data.validated else "paper's GA"
    by = {(f.regime, f.tag, f.name): f for f in family if f.kind == "paper"}
    for regime in data.regimes:
        cr = data.ga[regime, "ga-cr"]
        best_run = min(cr, key=lambda r: r["best_score"])
        files[f"{regime}_fig2"] = figures.score_by_generation(
            fig / f"{regime}_fig2", [_history(r, data.validated) for r in cr], best_index=cr.index(best_run), validated=data.validated,
            title=f"Figure 2 ({regime} regime): the {what}'s score by generation, with conflict resolution",
            stopping=_stopping(cr, data.settings))
        for k, (figname, better, other, _) in enumerate(COMPARISONS):
            a, b = data.ev(regime, "train", better), data.ev(regime, "train", other)
            f = by[regime, "train", figname]
            files[f"{regime}_fig{3 + k}"] = figures.paired_scores(
                fig / f"{regime}_fig{3 + k}", a["S"], b["S"], LABELS[better], LABELS[other],
                f"{figname} ({regime} regime, {data.suites['train']}): {SHORT[better]} against {SHORT[other]}, trial by trial",
                penalised_first=_penalised(a), penalised_second=_penalised(b), scenario_diff=np.asarray(f.result["scenario_effects"]),
                scenario_names=data.names("train"))
        for i, (figname, term) in enumerate(WEIGHT_FIGURES):
            panels = [("with conflict resolution", [as_mapping(r["best_weights"])[term] for r in cr], True),
                      ("without conflict resolution", [as_mapping(r["best_weights"])[term] for r in data.ga[regime, "ga-nocr"]],
                       term not in UNUSED_WITHOUT_CR)]
            files[f"{regime}_fig{6 + i}"] = figures.weight_runs(fig / f"{regime}_fig{6 + i}_{term}", panels,
                                                               f"{figname} ({regime} regime): the {term} weight of each GA run's winner")
        if data.opt:
            curves = {}
            for arm, aruns in ({"ga": cr} | {a: data.opt[regime, a] for a in data.optimizers}).items():
                curves[ARM_NAMES[arm]] = [(np.arange(1, len(r["validations"]) + 1) * _missions(r, len(data.scenarios["train"]))
                                           / max(1, r["generations"]), np.array(_history(r, True))) for r in aruns]
            files[f"{regime}_optimizers"] = figures.validated_by_budget(fig / f"{regime}_optimizers", curves)
            if "nsga2" in data.optimizers:
                fronts = [(_front(r)[1], _front(r)[2]) for r in data.opt[regime, "nsga2"]]
                files[f"{regime}_pareto"] = figures.pareto_front(fig / f"{regime}_pareto", fronts,
                                                                 ["mean suite score S (time), on the run's last training trials",
                                                                  "messages broadcast per mission"])
    return files


def _holds_sentence(data: ReportData, family: list[Finding]) -> list[str]:
    """What holds, in words: per regime, which of the paper's findings hold on which suites."""
    lines = []
    for regime in data.regimes:
        parts = []
        for fig, _, _, finding in COMPARISONS:
            fs = [f for f in family if f.kind == "paper" and f.regime == regime and f.name == fig]
            where = lambda c: [data.suite_label(f.tag) for f in fs if f.call == c]  # noqa: E731
            held, rev = where("first better"), where("second better")
            parts.append(f"*{finding}* ({fig}): " + (f"holds on {', '.join(held)}" if held else "holds on no suite")
                         + (f"; reversed on {', '.join(rev)}" if rev else ""))
        lines += [f"- **{regime} regime** ({get_regime(regime).summary}): " + "; ".join(parts) + ".", ""]
    return lines


def _over_runs_sentence(data: ReportData) -> list[str]:
    """Whether any optimiser beats the intuitive weights, with the run as the unit, per regime: from
    the comparisons of optimisers the store holds on these suites (or how to add one)."""
    from rescuebots.experiment.optimizers.report import SAMPLES, verdict

    if not data.held_out or not data.validated:
        return []
    lines = []
    for regime in data.regimes:
        o = data.over_runs.get(regime)
        if o is None:
            lines.append(f"- **Optimisers compared over runs, {regime} regime**: this store holds no comparison of optimisers on "
                         f"these suites; `rescuebots optimizers --preset optimizers --regime {regime} --store STORE --out DIR` "
                         "adds one, and this report, rebuilt from the store, states its answer here.")
            continue
        os_ = o["settings"]
        test = o["rows"]["test"]
        names = ", ".join(r["optimizer"] for r in test)
        count = {k: sum(r[k] for r in test) for k in ("better", "worse", "mixed")}
        lines.append(f"- **Optimisers compared over runs, {regime} regime** (the comparison `{o['key']}` in this store: {names}, "
                     f"{os_['runs']} runs each at a budget of its own, {os_['max_generations']} generations of "
                     f"{os_['population']} weight sets on {os_['trials']} trials, not this reproduction's GA's; every run's winner "
                     "scored on fresh trials beside the intuitive weights). With the run as the unit, by the mean S (a crossed "
                     "interval over runs and the shared reference's missions, Bonferroni over the optimisers; not the "
                     "scenario-level rule of the findings above): "
                     + " ".join(verdict(o["rows"][suite], os_["margin"], SAMPLES[suite]) for suite in ("test", "train"))
                     + f" With the scenario as the unit (the rule above, Holm over every run), {count['better']} of the "
                     f"{sum(r['runs'] for r in test)} winners are better than the intuitive weights on the held-out scenarios, "
                     f"{count['worse']} worse and {count['mixed']} mixed (a lower mean S with most scenarios worse, or the reverse).")
    return lines + [""]


def _scale_text(data: ReportData) -> list[str]:
    """The scale of S explained from the failure counts, per regime (no tuning toward the paper)."""
    lines = []
    for regime in data.regimes:
        e = data.ev(regime, "train", "intuitive-cr")
        failed = (~e["done"]).sum(axis=1)
        pen = np.where(e["done"], 0, e["scores"]).sum(axis=1)
        lines.append(f"In the {regime} regime, with intuitive weights and conflict resolution, a trial of {data.suites['train']} "
                     f"has {failed.mean():.2f} failed missions on average ({percent(_penalised(e).mean())} of trials have at least one; "
                     f"{percent((e['S'] > 100_000).mean())} score above 100,000); their penalties make "
                     f"{pen.mean():,.0f} of the mean S of {e['S'].mean():,.0f}, and a completed mission takes "
                     f"{e['steps'][e['done']].mean():,.0f} steps on average." if e["done"].any() else
                     f"In the {regime} regime no mission completed.")
    return [" ".join(lines), ""]


def _write_report(data: ReportData, tmp: Path) -> None:
    """Every file of the report, into the folder ``tmp``."""
    from rescuebots.experiment.reproduce.spec import SMOKE_PRESETS, trials_of

    family = findings(data)
    md = tables(data, tmp / "tables", family)
    files = _figures(data, tmp / "figures", family)
    s = data.settings
    regimes = "; ".join(get_regime(r).describe() for r in data.regimes)
    text = [f"# Reproduction of the immunized multi-robot search and rescue experiment ({s['preset']} preset)", "",
            f"**Regime{'s' if len(data.regimes) > 1 else ''}:** {regimes}"
            + (" (recorded before regimes were named: each scenario ran with its own settings)." if data.legacy else "."), ""]
    if s["preset"] in SMOKE_PRESETS or s["suite"] == "smoke":
        text += [f"> **A smoke test, not a result.** The {s['preset']} preset runs on {len(data.scenarios['train'])} small scenarios "
                 f"(`{s['suite']}`) with a few short GA runs, to show that every step works in minutes. "
                 "Its verdicts, statistics and weights mean nothing; run the full preset for results.", ""]
    if data.validated:
        per_regime = ", ".join(f"{r} {data.ga[r, 'ga-cr'][0]['experiment_settings']['trials']}" for r in data.regimes)
        trials_text = (f"each weight set scored on the trials study's T trials per generation: {per_regime}" if s["ga_trials"] == 0
                       else f"{s['ga_trials']} trials per weight set per generation")
        ga_what = (f"the robust GA ({trials_text}; parents re-scored each generation on fresh trials, each generation's champion "
                   f"validated on {s['validation_trials']} trials, "
                   + ("a fixed budget of generations" if not s.get("converge", 1) else "the paper's stopping rule") + ")")
    else:
        ga_what = f"the paper's GA ({s['ga_trials']} trial per weight set per generation)"
    held = ", ".join(f"`{data.suites[t]}`" for t in data.held_out)
    text += [f"Experiment `{data.key}`. Training suite `{s['suite']}` ({len(data.scenarios['train'])} scenarios, hash {s['suite_hash']})"
             + (f"; held-out suites {held} ({', '.join(str(len(data.scenarios[t])) for t in data.held_out)} scenarios), which no "
                "optimiser ever scored on" if data.held_out else "") + "; all kept in the store. "
             f"In each regime, {s['ga_runs']} runs of {ga_what} per setting, population {s['population']}, at most "
             f"{s['max_generations']} generations; {s['final_trials']} trials per evaluation on the training suite"
             + (f", {trials_of(s, data.held_out[0])} on each held-out suite" if data.held_out else "")
             + f"; seed {s['seed']}; {_wall(data)}; versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
             "Lower scores are better everywhere: S is the sum over the suite's scenarios of each mission's steps, "
             "a failed mission counted at its penalty. Every comparison is paired: both sides are scored on the same missions "
             "(common random numbers), trial by trial.", "",
             "## What holds", ""]
    text += _holds_sentence(data, family)
    text += _over_runs_sentence(data)
    n_tests = len(family)
    text += ["Each finding is stated as the paper states it, with the side it says is better first, in each regime and on each "
             "suite. **The unit of inference is the scenario**: a suite is a sample of scenarios, and a finding should hold on "
             "scenarios of the kind, not only on these. A finding *holds* when the mean paired difference in S (first minus second) "
             "has a 95% interval from a two-level bootstrap (scenarios, then trials within them) below zero, and the signed-rank test "
             "across scenarios (of the per-scenario mean differences) gives p < 0.05 after a Holm correction over the report's "
             f"{n_tests} tests; *reversed* when both say the second side is better; *no* otherwise. Each cell: the call, the mean "
             "paired difference in S with its interval, the Holm-adjusted p."
             + (f" On the held-out suites pooled, S sums over all their {len(data.names(POOLED))} scenarios, so its differences are "
                "on that larger scale." if POOLED in data.finding_tags else ""), "", md["paper"], "",
             "## The scale of S, and Table 3 beside the paper's", ""]
    text += _scale_text(data)
    text += ["The paper's Table 3 gives the median, mean and standard deviation of its fifteen GA runs' best scores; ours per "
             "regime, with the final evaluation of Table 2's weights and the share of its trials that carry a penalty (a failed "
             "mission scores 50,000 against a few hundred steps for a completed one, so a trial's S is set by its failures). "
             "Nothing here is tuned toward the paper's numbers.", "", md["table3"], "",
             "How S is made, per regime and setting (training suite): the mean S splits into the penalties of failed missions "
             "and the steps of completed ones.", "", md["scale"], ""]
    if "decisions" in md:
        text += ["## Conflict resolution taken apart", "",
                 "Conflict resolution is three decisions a busy robot makes (MODEL.md 9): *in-process* (it hears a call for "
                 "another part), *in-bound* (it senses another part on its way) and *aiding* (it pushes with difficulty and calls "
                 "for aid). With the intuitive weights fixed, each decision alone is scored against none, and all three against "
                 "none, on the training suite; the last column is the share of all three's mean effect that the decision alone "
                 "gives (shares need not add up: the decisions interact).", "", md["decisions"], ""]
    text += ["## The comparisons in full", "",
             "Per regime and suite: medians and means of S; the median of the trials' paired differences and the mean paired "
             "difference, each with its two-level 95% interval; in how many scenarios each side is better on average; the "
             "signed-rank test across scenarios (the test that decides, Holm-adjusted beside it) and, for comparison, across "
             "trials (which treats the trials of fifty fixed scenarios as the sample, and so overstates what is known); missions "
             "completed on each side with McNemar's test (paired by mission; exact when fewer than 25 missions differ); the "
             "ratio of steps on the missions both sides complete (geometric mean, two-level interval); and the scenarios "
             "without which the call would flip (leave-one-scenario-out).", "", md["stats"], ""]
    text += ["## Table 2: the best weight set of the GA (conflict resolution), per regime", "",
             ("In each regime, the winner of the run with the best validated score." if data.validated else
              "In each regime, the best training score of all runs (one lucky trial can decide it)."), "", md["table2"], "",
             "## Table 4: the four weight sets, per regime", "",
             "Without conflict resolution the cost is equation 3 alone, which has no priority and no obstacles "
             "terms: those two weights are never used there, and their values are arbitrary.", "", md["table4"], ""]
    if "gap" in md:
        text += ["## Training and held-out suites: the gap", "",
                 "Every reported weight set is scored on every suite. The suites differ in difficulty, so raw scores are not "
                 "compared; what is compared is how much better than the intuitive weights (of the same setting) a weight set is "
                 "on each: the mean paired difference in S with its two-level interval (negative: better than intuitive). An "
                 "advantage on the training suite that the held-out suites do not show is overfitting.", "", md["gap"], ""]
    if data.study:
        for regime, st in data.study.items():
            text += [f"## How many trials per weight set ({regime} regime: the trials study)", "", study_text(data, regime, st), ""]
        text += [md["study"], ""]
    if data.over_runs:
        from rescuebots.experiment.optimizers.report import SAMPLES

        text += ["## Optimisers compared over runs", "",
                 "From the comparisons of optimisers this store holds on the same training and held-out suites (`rescuebots "
                 "optimizers`; each has a report of its own, `rescuebots report --store STORE --experiment KEY`). Per optimiser "
                 "and sample: the mean over runs of the winner's paired difference in S from the intuitive weights, as a share of "
                 "theirs, with its crossed interval (Bonferroni over the optimisers), the call, and the equivalence within the "
                 "comparison's margin (two one-sided tests).", ""]
        for regime, o in data.over_runs.items():
            for suite in ("test", "train"):
                text += [f"**{regime} regime, {SAMPLES[suite]}** (comparison `{o['key']}`, margin ±{100 * o['settings']['margin']:g}%):",
                         "", md[f"over_runs/{regime}/{suite}"], ""]
    if data.opt:
        text += ["## Other optimisers at the same budget", "",
                 f"With conflict resolution, each optimiser ran {s['optimizer_runs']} time(s) with the GA's population, trials and "
                 "generations, and the same validation batch; its winner is its champion with the best validated score. With so "
                 "few runs per optimiser this compares single weight sets, not optimisers.", "", md["optimizers"], ""]
        text += [f"![Best validated S against missions simulated ({r} regime)](figures/{r}_optimizers.png)" for r in data.regimes] + [""]
        if "pareto" in md:
            text += ["### NSGA-II: the Pareto front of time and messages", "", md["pareto"], ""]
            text += [f"![The NSGA-II front ({r} regime)](figures/{r}_pareto.png)" for r in data.regimes] + [""]
    text += ["## Why missions failed", "",
             "A mission that did not finish within the step limit failed for the cause the engine names (a *deadlock*: every robot "
             "able to help was waiting at a part for helpers; *lost in the search*: a part was never sensed; and the others). "
             + " ".join(f"In the {r} regime waiting robots give up after {_patience(data, r)}." for r in data.regimes), "",
             md["failures"], ""]
    if "failures_where" in md:
        text += ["The training scenarios in which at least 1% of some evaluation's missions failed, with the share that failed in each:",
                 "", md["failures_where"], ""]
    text += ["## Figures", "",
             "Figure 2 per regime: each GA run's score by generation, and whether the paper's stopping rule fired. Figures 3 to 5: "
             "the paper's pairs with the finding's better side first: left, the distribution of the paired differences over the "
             "trials without a failed mission, the penalised trials counted apart; right, the mean paired difference in each "
             "scenario. Figures 6 to 12: each weight of each GA run's winner.", ""]
    for name, path in files.items():
        if name.endswith(("optimizers", "pareto")):
            continue
        text += [f"![{path.stem.replace('_', ' ')}](figures/{path.name})", ""]
    text += ["## Settings", "", md["settings"]]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
