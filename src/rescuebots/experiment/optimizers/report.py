"""The report of a comparison of optimisers over runs, built from the store alone (``rescuebots optimizers``).

Writes ``report.md`` (figures embedded), ``tables/`` (Markdown and CSV) and ``figures/`` (PNG and
SVG), all at once (:func:`rescuebots.fileio.write_folder`).

**The unit is the run.** Each run's winner is scored on the same fresh trials as the intuitive
weights, on the training suite and on the pooled held-out suites; a run's outcome on a sample is
its winner's mean paired difference in S against the intuitive weights, as a share of the
intuitive weights' mean S there. Per optimiser, over its runs: the signed-rank test of the
outcomes against 0 (Holm-corrected over the optimisers), and the two one-sided tests of
equivalence within the margin (:func:`rescuebots.experiment.stats.tost`); between optimisers,
Kruskal-Wallis and Mann-Whitney tests over runs (:func:`rescuebots.experiment.stats.between_groups`).
Beside them, each run's winner against the intuitive weights with the scenario as the unit (the
reports' paired call, Holm-corrected over every run).

**NSGA-II's fronts** (:func:`front_summary`): each run's last front, scored again with the
intuitive weights on fresh trials common to every run, each point with its two-level interval;
whether the front's two ends still trade time for messages beyond the noise (a paired difference
in each objective), how many of its points the fresh trials leave dominated, and the hypervolume
(pymoo's) of the front as the run saw it and as the fresh trials score it, with its interval over
runs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.experiment import stats
from rescuebots.experiment.findings import ALPHA, interval_text, regime_sentence, unfinished, wall_text, write_table
from rescuebots.experiment.optimizers.runner import (
    FRONT_ARRAYS,
    MISSION_ARRAYS,
    REFERENCE,
    SUITES,
    final_part,
    front_labels,
    front_part,
    labels,
    last_front,
    optimizer_key,
)
from rescuebots.experiment.optimizers.spec import SMOKE_PRESETS, optimizer_settings
from rescuebots.formatting import percent
from rescuebots.runs.kinds import find_experiment
from rescuebots.store import Store

#: What the report calls each sample of scenarios.
SAMPLES = {"test": "held-out scenarios", "train": "training suite"}

_AGAINST = {"a better": "better", "b better": "worse", "no difference": "no difference", "mixed": "mixed"}


@dataclass
class OptimizersData:
    """What the report shows, read from the store: every final evaluation (label -> suite -> arrays
    (trials, scenarios)), each optimiser's runs, the scenarios' names and the wall time."""

    key: str
    settings: dict[str, Any]
    finals: dict[str, dict[str, dict[str, np.ndarray]]] = field(default_factory=dict)
    runs: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    names: dict[str, list[str]] = field(default_factory=dict)
    penalty: dict[str, float] = field(default_factory=dict)  # the scenarios' mean penalty, per sample
    fronts: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)  # label -> weights, arrays (points, trials, scenarios)
    wall_s: float = 0.0
    sessions: int = 0
    versions: dict[str, str] = field(default_factory=dict)


def load_optimizers_data(store: Store, key: str | None = None) -> OptimizersData:
    """Read the comparison ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished comparison, or several and no key.
    """
    key = find_experiment(store, "optimizers", key)
    s = store.experiments("optimizers")[key]
    data = OptimizersData(key=key, settings=s)
    for suite, h in (("train", s["suite_hash"]), ("test", s["test_hash"])):
        scenarios = store.suite(h)
        data.names[suite] = [x.name for x in scenarios]
        data.penalty[suite] = float(np.mean([x.limits.penalty for x in scenarios]))
    chunks = {c["part"]: c for c in store.chunks(key)}
    for label in labels(s):
        for suite in SUITES:
            c = chunks.get(final_part(label, suite))
            if c is None:
                raise unfinished(store, key, "optimizers", f"the final evaluation of {label} on the {SAMPLES[suite]}")
            data.finals.setdefault(label, {})[suite] = {k: np.asarray(c[k], dtype=np.int64) for k in MISSION_ARRAYS}
            data.versions = c["versions"]
    for opt in s["optimizers"]:
        data.runs[opt] = sorted(store.runs(optimizer_key(s, key, opt)), key=lambda r: r["idx"])
    for label in front_labels(s):
        cs = sorted(store.chunks(key, front_part(label)), key=lambda c: c["chunk"])
        if not cs or len(cs) != cs[0]["points"]:
            raise unfinished(store, key, "optimizers", f"the fresh scoring of NSGA-II's front {label}")
        front = {"W": np.array([c["weights"] for c in cs], dtype=np.float64)}
        front |= {k: np.array([c[k] for c in cs], dtype=np.int64) for k in FRONT_ARRAYS}
        if label != REFERENCE:
            front["train_F"] = last_front(store.last_generation(data.runs["nsga2"][int(label)]["id"])["state"])[1]
        data.fronts[label] = front
    data.wall_s, data.sessions = store.wall_time(key)  # its sessions cover the optimisers' runs too
    return data


def run_outcomes(data: OptimizersData, suite: str) -> list[dict[str, Any]]:
    """Each run's winner against the intuitive weights on ``suite``, paired: ``label``,
    ``optimizer``, ``run``, ``mean_S``, ``mean_diff`` with ``low`` and ``high`` (two-level), ``share``
    (``mean_diff`` over the intuitive weights' mean S), ``p`` (signed rank across scenarios),
    ``completed`` and ``completion_diff`` (less the intuitive weights'), ``time_ratio``; then
    ``p_holm`` and ``call`` over every run."""
    ref = data.finals[REFERENCE][suite]
    ref_S = float(ref["scores"].sum(axis=1).mean())
    out = []
    for label in labels(data.settings)[1:]:
        e = data.finals[label][suite]
        d = e["scores"] - ref["scores"]
        b = stats.two_level_bootstrap(d, seed=data.settings["seed"])
        sr = stats.signed_rank(stats.scenario_effects(d))
        ratio, _ = stats.time_ratio_estimate(e["steps"], ref["steps"], e["done"].astype(bool), ref["done"].astype(bool))
        opt, run = label.split("/")
        out.append({"label": label, "optimizer": opt, "run": int(run), "mean_S": float(e["scores"].sum(axis=1).mean()),
                    "mean_diff": b["mean"], "low": b["mean_low"], "high": b["mean_high"], "share": b["mean"] / ref_S,
                    "p": sr["p"], "lean": sr["rank_biserial"], "completed": float(e["done"].mean()),
                    "completion_diff": float(e["done"].mean() - ref["done"].mean()), "time_ratio": ratio})
    for r, p in zip(out, stats.holm([r["p"] for r in out])):
        r["p_holm"] = float(p)
        r["call"] = _AGAINST[stats.call({"mean_diff_low": r["low"], "mean_diff_high": r["high"], "scenario_rank_biserial": r["lean"]}, p,
                                        ALPHA, directed=True)]
    return out


def optimizer_rows(data: OptimizersData, outcomes: list[dict[str, Any]], suite: str) -> list[dict[str, Any]]:
    """Per optimiser on ``suite``: its runs' outcomes (shares) ``median``, ``least`` and ``most``;
    the **crossed** intervals (:func:`rescuebots.experiment.stats.crossed_bootstrap`: runs and the
    missions they share with the reference, resampled together) of the mean outcome, ``S`` (steps),
    ``share`` (over the reference's mean S, resampled in the same replicates), and the ``call``: better, worse or no difference, at the level Bonferroni-corrected
    over the optimisers) and of the geometric-mean ``time`` ratio on missions both complete (with
    its ``time_call``: faster, slower or no difference); the equivalence of the mean outcome within
    the margin (``equivalent``: the crossed interval at twice the level's alpha inside it, and
    ``smallest_margin``, the margin it would hold at); the signed-rank test over runs alone (``p``,
    ``p_holm`` over the optimisers; it leaves out the reference's luck); the median
    ``completion_diff``; and the runs called ``better`` and ``worse`` with the scenario as the unit."""
    s = data.settings
    ref = data.finals[REFERENCE][suite]
    n_opt = len(s["optimizers"])
    level, eq_level = 1 - ALPHA / n_opt, 1 - 2 * ALPHA / n_opt
    rows = []
    for k, opt in enumerate(s["optimizers"]):
        mine = [o for o in outcomes if o["optimizer"] == opt]
        x = np.array([o["share"] for o in mine])
        fin = [data.finals[o["label"]][suite] for o in mine]
        D = np.stack([f["scores"] - ref["scores"] for f in fin])
        lr, both = zip(*(stats.log_ratio(f["steps"], ref["steps"], f["done"].astype(bool), ref["done"].astype(bool)) for f in fin))
        seed = s["seed"] + 7 * k + (0 if suite == "train" else 3)
        est, lo, hi = stats.crossed_bootstrap(D, level=level, seed=seed)
        share = stats.crossed_bootstrap(D, level=level, seed=seed, scale=ref["scores"])  # the same replicates, over the reference's
        _, elo, ehi = stats.crossed_bootstrap(D, level=eq_level, seed=seed, scale=ref["scores"])
        t_est, t_lo, t_hi = stats.crossed_bootstrap(np.stack(lr), level=level, seed=seed + 1, weight=np.stack(both))
        called = "better" if hi < 0 else "worse" if lo > 0 else "no difference"
        calls = [o["call"] for o in mine]
        rows.append({
            "optimizer": opt, "runs": int(x.size), "median": float(np.median(x)), "least": float(x.min()), "most": float(x.max()),
            "S": (est, lo, hi), "share": share, "call": called,
            "equivalent": called == "no difference" and -s["margin"] < elo and ehi < s["margin"],
            "smallest_margin": max(abs(elo), abs(ehi)),
            "time": tuple(float(np.exp(v)) for v in (t_est, t_lo, t_hi)),
            "time_call": "faster" if t_hi < 0 else "slower" if t_lo > 0 else "no difference",
            "p": stats.signed_rank(x)["p"],
            "completion_diff": float(np.median([o["completion_diff"] for o in mine])),
            "better": calls.count("better"), "worse": calls.count("worse"), "mixed": calls.count("mixed"), "shares": x,
            "time_ratios": np.array([o["time_ratio"] for o in mine]),
        })
    for r, p in zip(rows, stats.holm([r["p"] for r in rows])):
        r["p_holm"] = float(p)
    return rows


def front_summary(data: OptimizersData) -> dict[str, Any]:
    """NSGA-II's fronts on their fresh trials (the training suite's), from :attr:`OptimizersData.fronts`.

    Returns:
        ``points``: per run and point, the weights, the objectives it was chosen on (``train_S``,
        ``train_messages``: mean S and messages per mission on its last generation's trials), and
        on the fresh trials ``S`` and ``messages``, each ``(estimate, low, high)`` (two-level 95%),
        ``dominated`` (by another point of its front, on the fresh means), ``dominated_beyond_noise``
        (no worse in either mean, better beyond the noise in one: a paired interval below zero) and
        ``beats_reference`` (it so dominates the intuitive weights); ``runs``: per run,
        ``points``, ``of`` (its points, as in ``points``), ``span_train`` (the S between the front's
        ends, as chosen), ``ends_S`` and
        ``ends_messages`` (the paired difference, slow end minus fast end, with its two-level
        interval), ``trade`` (whether the slow end is slower and sends fewer messages, both beyond
        the noise: False is a front within noise), ``hv_train`` and ``hv`` (hypervolumes); the
        ``reference`` point of the intuitive weights; ``hv_train``, ``hv`` and ``hv_loss``
        (train minus fresh, paired by run): mean over runs with a 95% bootstrap interval; the
        normalisation (``ideal``, ``nadir``: the least and most of each objective over every
        point, as chosen and as scored again, and the intuitive weights'), the reference point
        of the hypervolume (1.1 in both normalised objectives).
    """
    from pymoo.indicators.hv import HV

    from rescuebots.optim.nsga2 import dominates

    s = data.settings
    seed = s["seed"]

    def scored(f: dict[str, np.ndarray], i: int) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        b = stats.two_level_bootstrap(f["scores"][i], seed=seed)
        return (b["mean"], b["mean_low"], b["mean_high"]), stats.two_level_mean(f["messages"][i], seed=seed)

    def dominates_beyond_noise(a: dict[str, np.ndarray], i: int, b: dict[str, np.ndarray], j: int) -> bool:
        """Whether point ``i`` of ``a`` dominates point ``j`` of ``b`` on the fresh trials: no worse in
        either mean, and better beyond the noise in one (the paired difference's two-level interval
        below zero)."""
        dS, dm = a["scores"][i] - b["scores"][j], (a["messages"][i] - b["messages"][j]).astype(np.float64)
        if dS.sum(axis=1).mean() > 0 or dm.mean() > 0:
            return False
        return bool(stats.two_level_bootstrap(dS, seed=seed)["mean_high"] < 0 or stats.two_level_mean(dm, seed=seed)[2] < 0)

    ref = data.fronts[REFERENCE]
    ref_S, ref_m = scored(ref, 0)
    points, runs = [], []
    for k in range(s["runs"]):
        f = data.fronts[str(k)]
        pts = []
        for i in range(len(f["W"])):
            S, m = scored(f, i)
            pts.append({"run": k, "point": i, "weights": f["W"][i], "train_S": float(f["train_F"][i, 0]),
                        "train_messages": float(f["train_F"][i, 1]), "S": S, "messages": m})
        fresh = np.array([[p["S"][0], p["messages"][0]] for p in pts])
        for i, p in enumerate(pts):
            p["dominated"] = any(dominates(fresh[j], fresh[i]) for j in range(len(pts)) if j != i)
            p["dominated_beyond_noise"] = any(dominates_beyond_noise(f, j, f, i) for j in range(len(pts)) if j != i)
            p["beats_reference"] = dominates_beyond_noise(f, i, ref, 0)
        row: dict[str, Any] = {"run": k, "points": len(pts), "span_train": float(f["train_F"][-1, 0] - f["train_F"][0, 0]),
                               "fresh": fresh, "train": f["train_F"][:, :2], "of": pts}
        if len(pts) > 1:
            b = stats.two_level_bootstrap(f["scores"][-1] - f["scores"][0], seed=seed)
            row["ends_S"] = (b["mean"], b["mean_low"], b["mean_high"])
            row["ends_messages"] = stats.two_level_mean((f["messages"][-1] - f["messages"][0]).astype(np.float64), seed=seed)
            row["trade"] = bool(row["ends_S"][1] > 0 and row["ends_messages"][2] < 0)
        else:
            row["ends_S"] = row["ends_messages"] = (float("nan"),) * 3
            row["trade"] = False
        points += pts
        runs.append(row)
    every = np.concatenate([np.concatenate([r["fresh"], r["train"]]) for r in runs] + [np.array([[ref_S[0], ref_m[0]]])])
    ideal, nadir = every.min(axis=0), every.max(axis=0)
    span = np.where(nadir > ideal, nadir - ideal, 1.0)
    hv = HV(ref_point=np.array([1.1, 1.1]))
    for r in runs:
        r["hv_train"] = float(hv((r["train"] - ideal) / span))
        r["hv"] = float(hv((r["fresh"] - ideal) / span))
    h_train, h = np.array([r["hv_train"] for r in runs]), np.array([r["hv"] for r in runs])
    return {"points": points, "runs": runs, "reference": {"S": ref_S, "messages": ref_m}, "ideal": ideal, "nadir": nadir,
            "hv_train": stats.bootstrap_mean(h_train, seed=seed), "hv": stats.bootstrap_mean(h, seed=seed + 1),
            "hv_loss": stats.bootstrap_mean(h_train - h, seed=seed + 2)}


def optimizer_table(rows: list[dict[str, Any]], stem: Path, n_optimizers: int) -> str:
    """Write :func:`optimizer_rows` as a table (Markdown and CSV at ``stem``); returns the Markdown."""
    level = 1 - ALPHA / n_optimizers
    return write_table(stem, [
        "optimiser", "runs", f"mean outcome [{100 * level:g}% crossed interval]", "call", "equivalent within the margin",
        "equivalent from a margin of", f"time ratio on missions both complete [{100 * level:g}% crossed interval]", "time call",
        "median outcome over runs", "least", "most", "signed-rank p over runs alone (Holm)", "completion minus intuitive's (median)",
        "runs better / worse / mixed (scenario-level)"],
        [[r["optimizer"], r["runs"], f"{_pct(r['share'][0])} [{_pct(r['share'][1])}, {_pct(r['share'][2])}]", r["call"],
          "yes" if r["equivalent"] else "no", "(a difference)" if r["call"] != "no difference" else f"±{100 * r['smallest_margin']:.2f}%",
          f"{r['time'][0]:.4f} [{r['time'][1]:.4f}, {r['time'][2]:.4f}]", r["time_call"], _pct(r["median"]), _pct(r["least"]),
          _pct(r["most"]), f"{r['p_holm']:.3g}", _pct(r["completion_diff"]), f"{r['better']} / {r['worse']} / {r['mixed']}"]
         for r in rows])


def build_optimizers_report(store: Store, out: Path, key: str | None = None) -> Path:
    """Write the whole report of comparison ``key`` in ``store`` into ``out``; returns report.md.

    Args:
        store: The store (opened for reading is enough).
        out: The report folder: missing, empty, or an earlier report (replaced); anything else is
            refused, untouched.
        key: The experiment's id or a prefix of it; None when the store holds only one.
    """
    from rescuebots.fileio import write_folder

    data = load_optimizers_data(store, key)
    write_folder(out, lambda tmp: _write(data, tmp), kind="report")
    return out / "report.md"


def _pct(v: float) -> str:
    return "nan" if not np.isfinite(v) else f"{100 * v:+.2f}%"


def _reference_text(ref: dict[str, np.ndarray], penalty: float, sample: str) -> str:
    """How many missions the reference failed in its final evaluation on a sample, and what one
    failure more (its scenario's penalty over the trials) is worth there as a share of its mean S."""
    failed = int((ref["done"] == 0).sum())
    worth = penalty / ref["scores"].shape[0] / float(ref["scores"].sum(axis=1).mean())
    return (f"on the {sample} the intuitive weights failed {failed} of their {ref['done'].size:,} missions, and one failure "
            f"more or less would move every outcome by about {100 * worth:.1f}% of their mean S")


def _names(xs: list[str]) -> str:
    return ", ".join(xs[:-1]) + " and " + xs[-1] if len(xs) > 1 else xs[0]


def verdict(rows: list[dict[str, Any]], margin: float, sample: str) -> str:
    """The sample's answer in one sentence: who beats the intuitive weights, who does worse, who is
    shown equivalent to them (crossed intervals, Bonferroni-corrected over the optimisers)."""
    beats = [r["optimizer"] for r in rows if r["call"] == "better"]
    loses = [r["optimizer"] for r in rows if r["call"] == "worse"]
    head = (f"**{_names(beats)} beat{'s' if len(beats) == 1 else ''} the intuitive weights**" if beats else
            "**no optimiser is shown to beat the intuitive weights**")
    text = f"On the {sample}, {head} in mean S"
    if loses:
        text += f"; {_names(loses)} {'does' if len(loses) == 1 else 'do'} worse"
    open_ = [r for r in rows if r["call"] == "no difference"]
    if open_:
        shown = [r["optimizer"] for r in open_ if r["equivalent"]]
        text += (f"; {'of the others, ' if beats or loses else ''}{_names(shown) if shown else 'none'} "
                 f"{'is' if len(shown) <= 1 else 'are'} shown equivalent to them within ±{100 * margin:g}% of their mean S")
    faster = [r["optimizer"] for r in rows if r["time_call"] == "faster"]
    slower = [r["optimizer"] for r in rows if r["time_call"] == "slower"]
    said = [f"{_names(x)} {'is' if len(x) == 1 else 'are'} {word}" for x, word in ((faster, "faster"), (slower, "slower")) if x]
    return text + ". On the missions both complete, " + (" and ".join(said) if said else "none is faster or slower") + "."


def _ci(v: tuple[float, float, float], digits: int = 0) -> str:
    return f"{v[0]:,.{digits}f} [{v[1]:,.{digits}f}, {v[2]:,.{digits}f}]"


def _fronts_section(data: OptimizersData, tmp: Path) -> list[str]:
    """The fronts' tables, figure and section of the report."""
    from rescuebots.model.cost import TERMS
    from rescuebots.viz import optimizers_figures

    s = data.settings
    fs = front_summary(data)
    yes = {True: "yes", False: "no"}
    write_table(tmp / "tables" / "front-points", ["run", "point", *TERMS, "mean S, as chosen (its last generation's trials)",
                                                  "messages per mission, as chosen", "mean S, fresh trials [95% CI]",
                                                  "messages per mission, fresh trials [95% CI]",
                                                  "dominated on the fresh means", "dominated beyond the noise",
                                                  "dominates the intuitive weights beyond the noise"],
                [[p["run"], p["point"], *(round(float(v), 4) for v in p["weights"]), round(p["train_S"], 1),
                  round(p["train_messages"], 2), _ci(p["S"]), _ci(p["messages"], 2), yes[p["dominated"]],
                  yes[p["dominated_beyond_noise"]], yes[p["beats_reference"]]] for p in fs["points"]])
    md = write_table(tmp / "tables" / "fronts", ["run", "points", "S from end to end, as chosen",
                                                 "the same on the fresh trials: slow end (as chosen) minus fast end [95% CI]",
                                                 "messages per mission, slow end minus fast end [95% CI]",
                                                 "a trade-off beyond the noise", "points dominated on the fresh means",
                                                 "beyond the noise", "hypervolume as chosen", "on the fresh trials"],
                     [[r["run"], r["points"], f"{r['span_train']:,.0f}",
                       _ci(r["ends_S"]) if r["points"] > 1 else "-", _ci(r["ends_messages"], 2) if r["points"] > 1 else "-",
                       yes[r["trade"]] if r["points"] > 1 else "-",
                       sum(p["dominated"] for p in r["of"]), sum(p["dominated_beyond_noise"] for p in r["of"]),
                       f"{r['hv_train']:.3f}", f"{r['hv']:.3f}"] for r in fs["runs"]])
    f = optimizers_figures.fronts(tmp / "figures" / "fronts", [(r["train"], r["fresh"], np.array([p["S"] for p in r["of"]]),
                                                                np.array([p["messages"] for p in r["of"]])) for r in fs["runs"]],
                                  (fs["reference"]["S"], fs["reference"]["messages"]),
                                  np.array([[r["hv_train"], r["hv"]] for r in fs["runs"]]))
    n = len(fs["runs"])
    testable = [r for r in fs["runs"] if r["points"] > 1]
    trades = sum(r["trade"] for r in testable)
    dominated = sum(p["dominated"] for p in fs["points"])
    noisy = sum(p["dominated_beyond_noise"] for p in fs["points"])
    beats = sum(p["beats_reference"] for p in fs["points"])
    ref = fs["reference"]
    text = ["## NSGA-II's fronts, scored again", "",
            f"Each NSGA-II run ends with a front of mean S against messages per mission, as its last generation's "
            f"{s['trials']} trial{'s' if s['trials'] != 1 else ''} scored it. Every point of every run's last front was scored again "
            f"with its own weights, beside the intuitive weights, on {s['front_trials']} fresh trials of the training suite, common "
            f"to all (a seed no run used), each with its two-level 95% interval. The intuitive weights on these trials (another "
            f"draw than the final evaluation's): mean S {_ci(ref['S'])}, {_ci(ref['messages'], 2)} messages per mission.", "",
            f"- **A trade-off beyond the noise**: of the {len(testable)} fronts with two or more points ({n - len(testable)} of the "
            f"{n} {'is' if n - len(testable) == 1 else 'are'} a single point), {trades} {'shows' if trades == 1 else 'show'} one on the fresh trials: the front's slow end "
            "(as chosen) both slower and sparer in messages than its fast end, each paired difference's interval excluding zero "
            "(each front tested alone, uncorrected; with intervals this wide the test has little power, so a front without "
            "one is not shown to be flat either).",
            f"- **Points dominated on the fresh trials**: {dominated} of the {len(fs['points'])} points are dominated by another "
            f"point of their own front on the fresh means; {noisy} beyond the noise (no worse in either mean and better in one, "
            "its paired interval below zero).",
            f"- **Against the intuitive weights**: {beats} of the {len(fs['points'])} points dominate them beyond the noise on "
            "the same fresh trials.",
            f"- **Hypervolume** (pymoo's; both objectives normalised from the least to the most of every point, as chosen and "
            "scored again, and the intuitive weights'; reference point 1.1 in each; so its values compare these fronts with one "
            "another, not with fronts elsewhere), mean over the runs with a 95% bootstrap interval over them: "
            f"{_ci(fs['hv_train'], 3)} as the runs chose their fronts, {_ci(fs['hv'], 3)} on the fresh trials; the loss, paired "
            f"by run, {_ci(fs['hv_loss'], 3)}"
            + (". A front picked on a few trials is picked partly for their luck, and scored again it loses what the luck gave "
               "it: a loss is expected, and its size is how much of the front was luck." if fs["hv_loss"][1] > 0 else "."),
            "", f"![NSGA-II's fronts, as chosen and scored again](figures/{f.name})", "", md, "",
            "`tables/front-points.csv`: every point of every front, its weights, its objectives as chosen and on the fresh "
            "trials with their intervals, and whether it is dominated.", ""]
    return text


def _write(data: OptimizersData, tmp: Path) -> None:
    from rescuebots.model.cost import TERMS
    from rescuebots.viz import optimizers_figures

    s = data.settings
    outcomes = {suite: run_outcomes(data, suite) for suite in SAMPLES}
    rows = {suite: optimizer_rows(data, outcomes[suite], suite) for suite in SAMPLES}
    between = {suite: stats.between_groups([r["shares"] for r in rows[suite]]) if len(rows[suite]) > 1 else None for suite in SAMPLES}
    (tmp / "tables").mkdir(parents=True)
    fig = tmp / "figures"
    fig.mkdir()
    validated = {(opt, r["idx"]): r["best_score"] for opt, rs in data.runs.items() for r in rs}
    weights = {(opt, r["idx"]): r["best_weights"] for opt, rs in data.runs.items() for r in rs}
    header = ["optimiser", "run", *TERMS, "validated score (training)"]
    for suite in SAMPLES:
        header += [f"{suite}: mean S", f"{suite}: mean S minus intuitive's", f"{suite}: 95% CI (two-level)",
                   f"{suite}: as a share of intuitive's", f"{suite}: Holm p (across scenarios)", f"{suite}: completed",
                   f"{suite}: time ratio on missions both complete", f"{suite}: call"]
    body = []
    for i, o in enumerate(outcomes["test"]):
        key = (o["optimizer"], o["run"])
        line: list[Any] = [o["optimizer"], o["run"], *(round(float(v), 4) for v in weights[key]), round(float(validated[key]), 1)]
        for suite in SAMPLES:
            r = outcomes[suite][i]
            line += [round(r["mean_S"], 1), round(r["mean_diff"], 1), interval_text(r["low"], r["high"]), _pct(r["share"]),
                     f"{r['p_holm']:.3g}", percent(r["completed"]), f"{r['time_ratio']:.4f}", r["call"]]
        body.append(line)
    write_table(tmp / "tables" / "runs", header, body)
    md_opt = {suite: optimizer_table(rows[suite], tmp / "tables" / f"optimizers-{suite}", len(s["optimizers"])) for suite in SAMPLES}
    md_pairs = ""
    if between["test"] is not None:
        opts = s["optimizers"]
        md_pairs = write_table(tmp / "tables" / "pairs", ["sample", "first", "second", "Mann-Whitney p", "Holm p (over the pairs)",
                                                          "rank-biserial (positive: first worse)"],
                               [[SAMPLES[suite], opts[i], opts[j], f"{p:.3g}", f"{a:.3g}", f"{rb:+.2f}"]
                                for suite in SAMPLES for i, j, p, a, rb in between[suite]["pairs"]])
    panels = []
    for suite in SAMPLES:
        panels.append((f"{SAMPLES[suite]}: mean S", {r["optimizer"]: 100 * r["shares"] for r in rows[suite]},
                       "winner's mean S minus intuitive's (% of intuitive's)", 100 * s["margin"]))
    for suite in SAMPLES:
        panels.append((f"{SAMPLES[suite]}: time on missions both complete",
                       {opt: 100 * (np.array([o["time_ratio"] for o in outcomes[suite] if o["optimizer"] == opt]) - 1)
                        for opt in s["optimizers"]}, "winner's steps over intuitive's, less 1 (%)", None))
    f1 = optimizers_figures.run_outcomes(fig / "runs", panels)
    ref = {suite: data.finals[REFERENCE][suite] for suite in SAMPLES}
    gs_nsga = ["mean S" if o == "time" else o for o in optimizer_settings(s, "nsga2")["objectives"]]
    budget = s["population"] * s["max_generations"]
    wall = wall_text(data.wall_s, data.sessions)
    level = 1 - ALPHA / len(s["optimizers"])
    text = [f"# Optimisers compared over runs ({s['preset']} preset)", "", regime_sentence(s), ""]
    if s["preset"] in SMOKE_PRESETS:
        text += [f"> **A smoke test, not a result.** The {s['preset']} preset runs {s['runs']} runs of a few generations on "
                 f"{s['n_scenarios']} small scenarios (`{s['suite']}`), to show that every stage runs in seconds. Its tests and "
                 "shares mean nothing; run the optimizers preset for results.", ""]
    text += [
        f"Experiment `{data.key}`. Training suite `{s['suite']}` ({s['n_scenarios']} scenarios, hash {s['suite_hash']}); held-out "
        f"scenarios: {', '.join(f'`{t}`' for t in s['test_suites'])} pooled ({s['n_test_scenarios']} scenarios, hash "
        f"{s['test_hash']}), which no optimiser ever scored on. Seed {s['seed']}; conflict resolution on; {wall} (the "
        f"optimisers' runs and the final evaluations); versions {', '.join(f'{k} {v}' for k, v in data.versions.items())}.", "",
        f"**The budget, equal for every optimiser**: {s['runs']} independent runs each; in each run {s['max_generations']} "
        f"generations of {s['population']} weight sets ({budget:,} weight sets scored), each scored on {s['trials']} trial"
        f"{'s' if s['trials'] != 1 else ''} of the training suite (the same trials for the whole generation, fresh ones for the "
        f"next), parents scored again each generation, no early stop; each generation's champion scored on one validation batch "
        f"of {s['validation_trials']} trials (the same for every generation, run and optimiser), and the run's winner the "
        f"champion with the best validated score. NSGA-II minimises {' and '.join(gs_nsga)} together; its champions, like "
        "everyone's, are chosen by mean S.", "",
        f"**The final evaluation**: every run's winner and the intuitive weights on the same fresh trials (a seed no run used): "
        f"{s['final_trials']} of the training suite and {s['test_trials']} of each held-out scenario. A run's **outcome** on a "
        "sample is its winner's mean paired difference in S from the intuitive weights, as a share of their mean S there "
        f"({ref['train']['scores'].sum(axis=1).mean():,.0f} on the training suite, {ref['test']['scores'].sum(axis=1).mean():,.0f} "
        "on the held-out scenarios): below 0, the winner is better.", "",
        "**The unit is the run, and the reference is shared.** An optimiser is a random procedure, so a claim about it must "
        "hold over its runs, not for one lucky winner; and every run is compared with one evaluation of the intuitive weights, "
        "whose luck moves every outcome alike: "
        + "; ".join(_reference_text(ref[suite], data.penalty[suite], SAMPLES[suite]) for suite in SAMPLES) + ". So each "
        "optimiser's mean outcome gets a **crossed interval**: every bootstrap replicate draws its runs with replacement and, "
        "common to them and to the reference, the scenarios and the trials within them; the interval is at "
        f"{100 * level:g}% (Bonferroni over the {len(s['optimizers'])} optimisers). An optimiser is *better* (or *worse*) than "
        "the intuitive weights when it lies wholly below (above) zero (the intervals of the shares divide by the intuitive "
        "weights' mean S drawn in the same replicate, so that their luck counts in the denominator too and no share falls below "
        "-100%), and *shown equivalent* to them when it has no difference "
        f"and its crossed interval at {100 * (1 - 2 * ALPHA / len(s['optimizers'])):g}% lies within ±{100 * s['margin']:g}% of "
        "their mean S (two one-sided tests); the margin at which each would be equivalent is given too. The same crossed "
        "interval of the geometric-mean time ratio on the missions both complete (no penalty in it: the steadier endpoint) says "
        "*faster* or *slower*. Beside them: the signed-rank test over runs alone (it leaves out the reference's luck), each run's "
        "winner against the intuitive weights with the scenario as the unit (the paired call of every report, Holm-corrected "
        "over every run; *mixed* when the mean is lower but most scenarios are worse, or the reverse), and Kruskal-Wallis and "
        "Mann-Whitney tests between the optimisers over runs (no difference there is no evidence of sameness: ten runs "
        "each tell apart only large differences).", "",
        "## What the runs show", "",
    ]
    for suite in SAMPLES:
        text.append(f"- {verdict(rows[suite], s['margin'], SAMPLES[suite])}")
        for r in rows[suite]:
            eq = ("" if r["call"] != "no difference" else
                  f"; {'shown equivalent' if r['equivalent'] else 'not shown equivalent'}, as it would be from a margin of "
                  f"±{100 * r['smallest_margin']:.1f}%")
            text.append(f"  - {r['optimizer']}: mean outcome {_pct(r['share'][0])} [{_pct(r['share'][1])}, {_pct(r['share'][2])}] "
                        f"({r['call']}{eq}); its runs from {_pct(r['least'])} to {_pct(r['most'])} (median {_pct(r['median'])}); "
                        f"time ratio on missions both complete {r['time'][0]:.3f} [{r['time'][1]:.3f}, {r['time'][2]:.3f}] "
                        f"({r['time_call']}); with the scenario as the unit {r['better']} of its winners better, {r['worse']} "
                        f"worse, {r['mixed']} mixed.")
        b = between[suite]
        if b is not None:
            big = max(b["pairs"], key=lambda q: abs(q[4]))
            low = [f"{s['optimizers'][i]} and {s['optimizers'][j]} (Holm p {a:.3g})" for i, j, _, a, _ in b["pairs"] if a < ALPHA]
            text.append(f"  - Between optimisers, over runs: Kruskal-Wallis p {b['kruskal_p']:.3g}; "
                        + (f"pairs that differ: {'; '.join(low)}" if low else
                           "no pair differs after Holm's correction (Mann-Whitney)" if b["kruskal_p"] < ALPHA else
                           "no difference detected (Mann-Whitney, Holm over the pairs)")
                        + f"; the largest effect, {s['optimizers'][big[0]]} against {s['optimizers'][big[1]]}, a rank-biserial "
                        f"correlation of {big[4]:+.2f} (Holm p {big[3]:.3g}).")
    text += ["", f"![Each run's outcome, by optimiser](figures/{f1.name})", ""]
    for suite in SAMPLES:
        text += [f"## Per optimiser, on the {SAMPLES[suite]}", "", md_opt[suite], ""]
    if md_pairs:
        text += ["## Between optimisers", "", md_pairs, ""]
    if data.fronts:
        text += _fronts_section(data, tmp)
    text += ["## Every run", "",
             "`tables/runs.csv`: each run's winner (its weights, its validated score) and, per sample, its mean S, its paired "
             "difference from the intuitive weights with the two-level 95% interval and as a share, the Holm-adjusted "
             "signed-rank p across scenarios, completion, the time ratio on missions both complete and the call (with the "
             "scenario as the unit; *mixed*: a lower mean but most scenarios worse, or the reverse). Every "
             "generation of every run is in the store (`rescuebots runs list --store ...`).", ""]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
