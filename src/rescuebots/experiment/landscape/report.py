"""The report of a landscape, built from the store alone (``rescuebots landscape``).

Writes ``report.md`` (figures embedded), ``tables/`` (Markdown and CSV) and ``figures/`` (PNG and
SVG), all at once (:func:`rescuebots.fileio.write_folder`): a failed report leaves no half-written
one, and a folder holding anything this program did not write is refused, untouched.

Every weight set of a stage runs the same missions as the intuitive weights (common random
numbers), so each is compared with them paired mission by mission, the scenario the unit of
inference (MODEL.md 18):

* **the map**: for each direction and each of the two samples of scenarios (the training suite,
  the pooled held-out suites), the mean paired difference in S with its two-level interval
  (:func:`rescuebots.experiment.stats.two_level_bootstrap`) and the signed-rank test across
  scenarios, Holm-corrected over the map's directions and the paper's other sets (one family per
  sample); the call is the reports' call (:func:`rescuebots.experiment.stats.call`). The
  Benjamini-Hochberg count is given beside it, to describe, not to call.
* **the confirmation**: the map's best directions on the training suite, scored on fresh trials,
  each a full paired finding (:func:`rescuebots.experiment.stats.paired_finding`), Holm-corrected
  over the confirmation (one family per sample): the map's choice is made on the map's trials, so
  its own scores of the chosen are biased downward, and only the fresh ones judge them.
* **the slice** and the terms: descriptions, no calls.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rescuebots.experiment import stats
from rescuebots.experiment.findings import (
    ALPHA,
    FINDING_HEADER,
    Finding,
    finding_cells,
    holm_adjust,
    interval_text,
    regime_sentence,
    signed_text,
    unfinished,
    wall_text,
    write_table,
)
from rescuebots.experiment.landscape import design
from rescuebots.experiment.landscape.runner import PARTS, n_sets, part_arrays
from rescuebots.experiment.landscape.spec import SMOKE_PRESETS
from rescuebots.formatting import percent
from rescuebots.runs.kinds import find_experiment
from rescuebots.store import Store

REFERENCE = design.REFERENCES[0]

#: The samples of scenarios, by the runner's suite name: what the report calls them.
SAMPLES = {"train": "training suite", "test": "held-out scenarios"}

#: A call in words of a weight set against the reference.
_AGAINST = {"a better": "better", "b better": "worse", "no difference": "no difference", "mixed": "mixed"}


@dataclass
class LandscapeData:
    """What the report shows, read from the store: each part's missions (sets, trials, scenarios)
    and chunks, the scenarios' names and the wall time."""

    key: str
    settings: dict[str, Any]
    parts: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    chunks: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    names: dict[str, list[str]] = field(default_factory=dict)
    wall_s: float = 0.0
    sessions: int = 0
    versions: dict[str, str] = field(default_factory=dict)

    def weights(self, part: str) -> np.ndarray:
        """The weight sets a part scored, float64 (sets, 7), as stored."""
        return np.array([w for c in self.chunks[part] for w in c["weights"]], dtype=np.float64)

    def evaluation(self, part: str, row: int) -> dict[str, np.ndarray]:
        """One set's evaluation: ``scores``, ``steps``, ``done``, each (trials, scenarios)."""
        m = self.parts[part]
        return {"scores": m["scores"][row], "steps": m["steps"][row], "done": m["done"][row].astype(bool)}


def load_landscape_data(store: Store, key: str | None = None) -> LandscapeData:
    """Read the landscape ``key`` (an id or its prefix; the only one when None) from ``store``.

    Raises:
        RescueError: when the store holds no such finished landscape, or several and no key.
    """
    key = find_experiment(store, "landscape", key)
    settings = store.experiments("landscape")[key]
    data = LandscapeData(key=key, settings=settings)
    data.names = {"train": [s.name for s in store.suite(settings["suite_hash"])],
                  "test": [s.name for s in store.suite(settings["test_hash"])]}
    for part, stage, _ in PARTS:
        arrays, chunks = part_arrays(store, key, part)
        if not chunks or sum(c["rows"][1] - c["rows"][0] for c in chunks) != n_sets(settings, stage):
            raise unfinished(store, key, "landscape", part)
        data.parts[part], data.chunks[part] = arrays, chunks
        data.versions = chunks[0]["versions"]
    data.wall_s, data.sessions = store.wall_time(key)
    return data


def against_reference(data: LandscapeData, part: str) -> list[dict[str, Any]]:
    """Every set of a map-like part against the reference (row 0), paired: per set ``mean_S``,
    ``median_S``, ``completed``, ``mean_diff`` with ``low`` and ``high`` (two-level), ``p`` (signed
    rank across scenarios) and ``lean`` (its rank-biserial correlation), ``completion_diff``,
    ``time_ratio``; then ``p_holm``, ``p_bh`` and ``call`` (directed: ``mixed`` when the mean and
    most scenarios disagree) over the part's two families: the paper's other sets (rows 1 to
    ``len(REFERENCES) - 1``, hypotheses given beforehand) and the directions. The reference's row
    has no test."""
    ref = data.evaluation(part, 0)
    seed = data.settings["seed"]
    rows = []
    n = data.parts[part]["scores"].shape[0]
    for i in range(n):
        e = data.evaluation(part, i)
        S = e["scores"].sum(axis=1)
        row = {"mean_S": float(S.mean()), "median_S": float(np.median(S)), "completed": float(e["done"].mean())}
        if i == 0:
            row.update(mean_diff=0.0, low=0.0, high=0.0, p=float("nan"), lean=0.0, completion_diff=0.0, time_ratio=1.0)
        else:
            d = e["scores"] - ref["scores"]
            b = stats.two_level_bootstrap(d, seed=seed)
            ratio, _ = stats.time_ratio_estimate(e["steps"], ref["steps"], e["done"], ref["done"])
            sr = stats.signed_rank(stats.scenario_effects(d))
            row.update(mean_diff=b["mean"], low=b["mean_low"], high=b["mean_high"], p=sr["p"], lean=sr["rank_biserial"],
                       completion_diff=float(e["done"].mean() - ref["done"].mean()), time_ratio=ratio)
        rows.append(row)
    k = len(design.REFERENCES)
    p = np.array([r["p"] for r in rows])
    holm = np.concatenate([p[:1], stats.holm(p[1:k]), stats.holm(p[k:])])
    bh = np.concatenate([p[:1], stats.benjamini_hochberg(p[1:k]), stats.benjamini_hochberg(p[k:])])
    for r, ph, pb in zip(rows, holm, bh):
        r["p_holm"], r["p_bh"] = float(ph), float(pb)
        r["call"] = ("reference" if np.isnan(ph) else
                     _AGAINST[stats.call({"mean_diff_low": r["low"], "mean_diff_high": r["high"], "scenario_rank_biserial": r["lean"]}, ph,
                                         ALPHA, directed=True)])
    return rows


def confirmation(data: LandscapeData, suite: str) -> list[Finding]:
    """The confirmed sets against the reference on their fresh trials, one finding each, Holm-corrected together."""
    from rescuebots.scenarios.regimes import stored_regime

    part = f"confirm/{suite}"
    labels = confirm_labels(data)
    ref = data.evaluation(part, 0)
    out = [Finding("landscape", stored_regime(data.settings), SAMPLES[suite], labels[i], labels[i], REFERENCE,
                   f"{labels[i]} against {REFERENCE}",
                   stats.paired_finding(data.evaluation(part, i), ref, names=data.names[suite], seed=data.settings["seed"], alpha=ALPHA),
                   directed=True)
           for i in range(1, len(labels))]
    return holm_adjust(out)


def confirm_labels(data: LandscapeData) -> list[str]:
    """The confirmation's sets by name: the references, then ``direction N`` (its index in the map)."""
    chosen = data.chunks["confirm/train"][0]["chosen"]
    return list(design.REFERENCES) + [f"direction {i}" for i in chosen]


def term_table(D: np.ndarray, train: list[dict[str, Any]], test: list[dict[str, Any]], reference: np.ndarray,
               best: np.ndarray) -> list[list[Any]]:
    """Per term: the Spearman correlation over the map's directions between the term's cosine and
    the mean paired difference (training, held-out), the cosine's mean over the directions ``best``
    (the indices of the best tenth on the training suite) and the reference's cosine."""
    from scipy.stats import spearmanr

    from rescuebots.model.cost import TERMS
    from rescuebots.model.weights import direction

    k = len(design.REFERENCES)
    dtr = np.array([r["mean_diff"] for r in train[k:]])
    dte = np.array([r["mean_diff"] for r in test[k:]])
    ref = direction(reference)
    return [[t, round(float(spearmanr(D[:, j], dtr)[0]), 3), round(float(spearmanr(D[:, j], dte)[0]), 3),
             round(float(D[best, j].mean()), 3), round(float(ref[j]), 3)] for j, t in enumerate(TERMS)]


def build_landscape_report(store: Store, out: Path, key: str | None = None) -> Path:
    """Write the whole report of landscape ``key`` in ``store`` into ``out``; returns report.md.

    Args:
        store: The store (opened for reading is enough).
        out: The report folder: missing, empty, or an earlier report (replaced); anything else is
            refused, untouched.
        key: The experiment's id or a prefix of it; None when the store holds only one.
    """
    from rescuebots.fileio import write_folder

    data = load_landscape_data(store, key)
    write_folder(out, lambda tmp: _write(data, tmp), kind="report")
    return out / "report.md"


def _gain_text(family: list[Finding]) -> str:
    """The largest gain over the reference the confirmed directions' intervals allow, in steps and
    as a share of the reference's mean S."""
    f = min(family, key=lambda f: f.result["mean_diff_low"])
    low, ref = f.result["mean_diff_low"], f.result["mean_b"]
    return f"{-low:,.0f} steps ({100 * -low / ref:.1f}% of the intuitive weights' mean S, {f.first})" if low < 0 else "none"


def _split_text(family: list[Finding], sample: str) -> str:
    """Where the mean and the scenarios disagree among the confirmed directions: how many have a
    mean-difference interval wholly below 0, and how the scenarios lean (rank-biserial)."""
    below = [f for f in family if f.result["mean_diff_high"] < 0]
    if not below:
        return f"On the {sample} no chosen direction's interval lies wholly below 0."
    lean = sorted(f.result["scenario_rank_biserial"] for f in below)
    one = len(below) == 1
    span = f"{lean[0]:+.2f}" if one else f"{lean[0]:+.2f} to {lean[-1]:+.2f}"
    head = f"On the {sample} {len(below)} of the {len(family)} {'has' if one else 'have'} an interval wholly below 0"
    if lean[0] > 0:
        return (f"{head}, yet {'it is' if one else 'they are'} worse in most scenarios (rank-biserial {span}; positive: worse in "
                "most): the lower mean comes from a few scenarios, and the test across scenarios does not call it better.")
    if lean[-1] < 0:
        return (f"{head}, and {'it leans' if one else 'they lean'} better across scenarios too (rank-biserial {span}), but not "
                "enough for the test across scenarios after the Holm correction.")
    return f"{head}; across scenarios they lean either way (rank-biserial {span}), and the test across scenarios calls none better."


def _endpoints_text(family: list[Finding], sample: str) -> str:
    """How many confirmed directions complete more (fewer) missions than the reference (the
    two-level interval of the completion difference wholly above (below) 0: scenarios resampled,
    so deadlocks that cluster in a few scenarios are not counted as many independent missions), and
    how many are slower (faster) on the missions both complete (the time ratio's interval wholly
    above (below) 1), with the range of their completion."""
    more = sum(f.result["completion_diff_low"] > 0 for f in family)
    fewer = sum(f.result["completion_diff_high"] < 0 for f in family)
    slower = sum(f.result["time_ratio_low"] > 1 for f in family)
    faster = sum(f.result["time_ratio_high"] < 1 for f in family)
    done = [f.result["completion_a"] for f in family]
    ratio = [f.result["time_ratio"] for f in family]
    return (f"on the {sample}, {more} of the {len(family)} complete more missions than the intuitive weights and {fewer} fewer "
            f"(two-level 95% intervals of the difference; they complete {percent(min(done))} to {percent(max(done))} against "
            f"{percent(family[0].result['completion_b'])}), and on the missions both complete {slower} are slower and {faster} "
            f"faster (the time ratio's interval wholly above or below 1; ratios {min(ratio):.3f} to {max(ratio):.3f})")


def _apart_text(rows: list[dict[str, Any]], ref: dict[str, Any], sample: str) -> str:
    """A map's directions' completion and time on missions both complete, against the reference's."""
    done = np.array([r["completed"] for r in rows])
    ratio = np.array([r["time_ratio"] for r in rows])
    return (f"on the {sample}, the median direction completes {percent(float(np.median(done)))} of its missions (the intuitive "
            f"weights {percent(ref['completed'])}; {int((done < ref['completed']).sum()):,} directions fewer, "
            f"{int((done > ref['completed']).sum()):,} more), and on the missions both complete it takes "
            f"{float(np.nanmedian(ratio)):.3f} times the intuitive weights' steps (median over directions; "
            f"{int((ratio < 1).sum()):,} of {len(rows):,} directions faster; point estimates against the intuitive weights' one "
            "evaluation)")


def _chart_text(marks: list[tuple[str, float, float]]) -> str:
    """Where the named sets lie on the slice's chart (the chart reaches 1 each way)."""
    parts = [f"{name} at ({x:+.2f}, {y:+.2f}){'' if max(abs(x), abs(y)) <= 1 else ', off the chart'}" for name, x, y in marks[1:]]
    return ("On the chart: " + "; ".join(parts) + ".") if parts else "The paper's sets lie 90 degrees or more from the centre, off the chart."


def _count(rows: list[dict[str, Any]], call: str) -> int:
    return sum(r["call"] == call for r in rows)


def _share_text(rows: list[dict[str, Any]], sample: str) -> str:
    n = len(rows)
    better, worse, mixed = _count(rows, "better"), _count(rows, "worse"), _count(rows, "mixed")
    bh = sum(r["p_bh"] < ALPHA and r["mean_diff"] < 0 and r["lean"] < 0 for r in rows)
    return (f"on the {sample}, **{better:,} of {n:,} directions ({percent(better / n)}) are better than the intuitive weights**, "
            f"{worse:,} ({percent(worse / n)}) worse and {mixed:,} mixed (a lower mean S from a few scenarios while most are worse, or "
            f"the reverse; paired, Holm-corrected over the {n:,} directions); {bh:,} have a lower mean S and lean better across "
            f"scenarios with a Benjamini-Hochberg adjusted p below {ALPHA:g} (a false-discovery rate, given to describe, not to call)")


def _reference_text(data: LandscapeData, suite: str) -> str:
    """How many missions the reference failed on the map's trials of a sample and on the
    confirmation's fresh ones: its luck on the map's trials is common to every direction's comparison."""
    m = data.parts[f"map/{suite}"]["done"][0]
    c = data.parts[f"confirm/{suite}"]["done"][0]
    return (f"on the {SAMPLES[suite]} {int((m == 0).sum())} of their {m.size:,} map missions against {int((c == 0).sum())} "
            f"of {c.size:,} fresh ones")


def _write(data: LandscapeData, tmp: Path) -> None:
    from scipy.stats import spearmanr

    from rescuebots.model.cost import TERMS
    from rescuebots.model.weights import cosine, direction
    from rescuebots.viz import landscape_figures

    s = data.settings
    k = len(design.REFERENCES)
    refs = design.reference_weights()
    W = data.weights("map/train")
    D = W[k:]
    rows = {suite: against_reference(data, f"map/{suite}") for suite in SAMPLES}
    dirs = {suite: rows[suite][k:] for suite in SAMPLES}
    conf = {suite: confirmation(data, suite) for suite in SAMPLES}
    chosen = data.chunks["confirm/train"][0]["chosen"]
    (tmp / "tables").mkdir(parents=True)
    fig = tmp / "figures"
    fig.mkdir()

    # the map, every set
    header = ["set", *TERMS, "cosine with intuitive"]
    for suite in SAMPLES:
        header += [f"{suite}: mean S", f"{suite}: median S", f"{suite}: completed", f"{suite}: mean S minus intuitive's",
                   f"{suite}: 95% CI (two-level)", f"{suite}: signed-rank p", f"{suite}: Holm p", f"{suite}: BH p",
                   f"{suite}: time ratio on missions both complete", f"{suite}: call"]
    names = list(design.REFERENCES) + [f"direction {i}" for i in range(len(D))]
    body = []
    for i, name in enumerate(names):
        line: list[Any] = [name, *(round(float(v), 4) for v in W[i]), round(float(cosine(W[i], refs[0])), 4)]
        for suite in SAMPLES:
            r = rows[suite][i]
            line += [round(r["mean_S"], 1), round(r["median_S"], 1), round(r["completed"], 4), round(r["mean_diff"], 1),
                     interval_text(r["low"], r["high"]), f"{r['p']:.3g}", f"{r['p_holm']:.3g}", f"{r['p_bh']:.3g}",
                     f"{r['time_ratio']:.4f}", r["call"]]
        body.append(line)
    write_table(tmp / "tables" / "map", header, body)
    md_refs = write_table(tmp / "tables" / "references", ["set", "sample", "mean S", "completed", "mean S minus intuitive's",
                                                          "95% CI (two-level)", "Holm p", "call"],
                          [[names[i], SAMPLES[suite], f"{rows[suite][i]['mean_S']:,.0f}", percent(rows[suite][i]["completed"]),
                            signed_text(rows[suite][i]["mean_diff"]), interval_text(rows[suite][i]["low"], rows[suite][i]["high"]),
                            f"{rows[suite][i]['p_holm']:.3g}", rows[suite][i]["call"]] for i in range(1, k) for suite in SAMPLES])

    # noise and spread
    S_train = data.parts["map/train"]["scores"][k:].sum(axis=2)  # (directions, trials)
    vc = stats.variance_components(S_train) if S_train.shape[1] >= 2 else None
    half = {suite: float(np.median([(r["high"] - r["low"]) / 2 for r in dirs[suite]])) for suite in SAMPLES}
    spread = {suite: np.array([r["mean_diff"] for r in dirs[suite]]) for suite in SAMPLES}
    rho = float(spearmanr(spread["train"], spread["test"])[0])
    top = design.best_directions(np.array([r["mean_S"] for r in dirs["train"]]), max(2, len(D) // 10))
    rho_top = float(spearmanr(spread["train"][top], spread["test"][top])[0])
    vc_top = stats.variance_components(S_train[top]) if S_train.shape[1] >= 2 else None
    angles = np.degrees(np.arccos(np.clip(D @ D.T, -1, 1)))
    np.fill_diagonal(angles, np.inf)
    spacing = {"median": float(np.median(angles.min(axis=1))),
               "intuitive": float(np.degrees(np.arccos(np.clip((D @ direction(refs[0])).max(), -1, 1))))}
    rank = {suite: int((spread[suite] < 0).sum()) for suite in SAMPLES}

    # terms
    md_terms = write_table(tmp / "tables" / "terms", ["term", "Spearman: cosine and difference (training)",
                                                      "Spearman: cosine and difference (held-out)", "mean cosine, best tenth (training)",
                                                      "intuitive's cosine"], term_table(D, rows["train"], rows["test"], refs[0], top))

    # the confirmation
    cf_rows = []
    for suite in SAMPLES:
        cf_rows += [[f.tag, f.first, f.second, *finding_cells(f)] for f in conf[suite]]
    md_confirm = write_table(tmp / "tables" / "confirmation", ["sample", "first", "second"] + FINDING_HEADER[5:], cf_rows)
    best_conf = {suite: min(conf[suite][k - 1:], key=lambda f: f.result["mean_diff"]) for suite in SAMPLES}
    n_conf = len(chosen)
    conf_better = {suite: [f for f in conf[suite][k - 1:] if f.call == "first better"] for suite in SAMPLES}
    conf_worse = {suite: [f for f in conf[suite][k - 1:] if f.call == "second better"] for suite in SAMPLES}

    # the slice
    sl = data.chunks["slice/train"][0]
    centre, e1, e2 = int(sl["centre"]), np.array(sl["e1"]), np.array(sl["e2"])
    b = D[centre]
    _, xy = design.slice_grid(b, e1, e2, s["slice"])
    sp = data.parts["slice/train"]
    sw = sp["scores"].sum(axis=2).mean(axis=1)  # (points,)
    T_s = s["slice_trials"]
    ref_s = {a: data.parts["map/train"][a][0][:T_s] for a in ("scores", "steps", "done")}  # the slice's trials are the map's first
    slice_diff = sw - ref_s["scores"].sum(axis=1).mean()
    slice_failed = (sp["done"] == 0).sum(axis=(1, 2)) - int((ref_s["done"] == 0).sum())
    slice_ratio = np.array([stats.time_ratio_estimate(sp["steps"][i], ref_s["steps"], sp["done"][i].astype(bool),
                                                      ref_s["done"].astype(bool))[0] for i in range(len(sw))])
    write_table(tmp / "tables" / "slice", ["x", "y", *TERMS, "mean S", "mean S minus intuitive's (same trials)", "completed",
                                           "missions failed minus intuitive's", "time ratio on missions both complete"],
                [[round(float(xy[i, 0]), 3), round(float(xy[i, 1]), 3), *(round(float(v), 4) for v in data.weights("slice/train")[i]),
                  round(float(sw[i]), 1), round(float(slice_diff[i]), 1), round(float(sp["done"][i].mean()), 4), int(slice_failed[i]),
                  round(float(slice_ratio[i]), 4)] for i in range(len(sw))])
    marks = [("centre", 0.0, 0.0)]
    for name, w in zip(design.REFERENCES, refs):
        c = design.chart(w, b, e1, e2)
        if c is not None:  # None: 90 degrees or more from the centre
            marks.append((name, *c))

    # figures
    calls_train = [r["call"] for r in dirs["train"]]
    f1 = landscape_figures.cosines(fig / "cosines", D, spread["train"], calls_train, TERMS, direction(refs[0]), REFERENCE)
    tmarks = [(names[i], rows["train"][i]["mean_diff"], rows["test"][i]["mean_diff"]) for i in range(1, k)]
    f2 = landscape_figures.transfer(fig / "transfer", spread["train"], spread["test"], [r["call"] for r in dirs["test"]], tmarks, REFERENCE)
    f3 = landscape_figures.slice_map(fig / "slice", xy, [
        ("mean S minus the intuitive weights'", slice_diff, 0.0, "steps (blue: better)"),
        ("missions failed minus the intuitive weights'", slice_failed, 0.0, f"of {T_s * s['n_scenarios']} missions (blue: fewer)"),
        ("time on missions both complete", slice_ratio, 1.0, "ratio to the intuitive weights' (blue: faster)")], s["slice"], marks)

    # the text
    n = len(D)
    wall = wall_text(data.wall_s, data.sessions)
    bc_tr, bc_te = best_conf["train"], best_conf["test"]
    text = [f"# The weights' landscape ({s['preset']} preset)", "", regime_sentence(s), ""]
    if s["preset"] in SMOKE_PRESETS:
        text += [f"> **A smoke test, not a result.** The {s['preset']} preset scores {n} directions on {s['n_scenarios']} small scenarios "
                 f"(`{s['suite']}`) with {s['trials']} trial{'s' if s['trials'] != 1 else ''}, to show that every stage runs in seconds. Its "
                 "shares, calls and figures mean nothing; run the landscape preset for results.", ""]
    text += [
        f"Experiment `{data.key}`. Training suite `{s['suite']}` ({s['n_scenarios']} scenarios, hash {s['suite_hash']}); held-out scenarios: "
        f"{', '.join(f'`{t}`' for t in s['test_suites'])} pooled ({s['n_test_scenarios']} scenarios, hash {s['test_hash']}); both kept in "
        f"the store. Seed {s['seed']}; conflict resolution on; {wall}; versions {', '.join(f'{a} {v}' for a, v in data.versions.items())}.", "",
        "**Why directions.** The cost of equation 1 is linear in the seven weights and a robot only compares costs, so scaling "
        "all seven by one positive number changes no decision (a test of the engine shows every mission bit-identical): a weight "
        "set is a direction, a point of the unit sphere in seven dimensions (six degrees of freedom). Within one decision some "
        "terms are constant (the bidders for one part share its effort; a robot choosing between parts has one speed and one "
        "operating cost), so a term can matter little whatever its weight.", "",
        "**The design.** Three stages, every weight set on the same missions as the intuitive weights (the same scenarios, seed "
        "and trial numbers: common random numbers), each compared with them mission by mission with the scenario as the unit of "
        "inference.", "",
        f"1. *The map*: {n:,} directions spread evenly over the sphere (a scrambled Sobol sequence taken through the normal "
        f"quantile and normalised), beside the paper's three weight sets, each scored on the training suite ({s['trials']} trials, "
        f"0 to {s['trials'] - 1}) and on the held-out scenarios ({s['test_trials']} trial{'s' if s['test_trials'] != 1 else ''} "
        "each). A direction is *better* (or *worse*) than the intuitive weights when the two-level 95% interval of its mean paired "
        "difference in S lies wholly below (above) zero and the signed-rank test across scenarios, leaning the same way, gives "
        f"p < 0.05 after a Holm correction over the map's {n} directions on that sample (the paper's two other sets, named "
        "beforehand, are a family of their own); *mixed* when the mean and most scenarios disagree.",
        f"2. *The confirmation*: the {n_conf} best directions of the map by their mean S on the training suite (the held-out "
        "scenarios choose nothing), with the paper's sets, scored again on fresh trials (training trials "
        f"{s['trials']} to {s['trials'] + s['confirm_trials'] - 1}, held-out trials {s['test_trials']} to "
        f"{s['test_trials'] + s['confirm_test_trials'] - 1}). The map's own scores of the directions it picks are biased low "
        "(each is the best of many noisy scores); the fresh ones are not. Holm-corrected over the confirmation, per sample.",
        f"3. *The slice*: a {s['slice']} x {s['slice']} grid of directions in the plane tangent to the sphere at the best of the "
        "chosen directions on the fresh training trials, one axis toward the intuitive weights and the other along the spread of "
        f"the map's best tenth, reaching 45 degrees from the centre; scored on the training suite ({s['slice_trials']} trials, the "
        "map's first, the trials that chose the centre: its own point is biased low). A description: no calls.", "",
        "## What the landscape shows", "",
        f"- **The map**: {_share_text(dirs['train'], 'training suite')}; {_share_text(dirs['test'], 'held-out scenarios')}. "
        f"By point estimate alone, {rank['train']:,} of {n:,} directions ({percent(rank['train'] / n)}) have a lower mean S than the "
        f"intuitive weights on the training suite and {rank['test']:,} ({percent(rank['test'] / n)}) on the held-out scenarios. "
        "Every direction is compared with one evaluation of the intuitive weights, whose luck is common to all the map's "
        f"comparisons: they failed {_reference_text(data, 'train')}, and {_reference_text(data, 'test')}; so the counts move "
        "together. The map's spacing: the median direction's nearest neighbour lies "
        f"{spacing['median']:.0f} degrees away, and the nearest to the intuitive weights {spacing['intuitive']:.0f} degrees.",
        f"- **Transfer**: over the map's directions, the Spearman correlation between a direction's difference from the intuitive "
        f"weights on the training suite and on the held-out scenarios is {rho:.2f}, and {rho_top:.2f} among the best tenth on "
        "the training suite: "
        + ("the landscape's broad shape holds elsewhere" if rho >= 0.5 else "the landscape's broad shape holds elsewhere only in part")
        + (", and so does the order of its best directions." if rho_top >= 0.5 else
           ", but the order of its best directions does not (their differences are within the noise)."),
        f"- **The confirmation**, on fresh trials: on the training suite {len(conf_better['train'])} of the {n_conf} chosen "
        f"directions are better than the intuitive weights and {len(conf_worse['train'])} worse; on the held-out scenarios "
        f"{len(conf_better['test'])} better and {len(conf_worse['test'])} worse. The lowest mean paired difference on the training "
        f"suite is {bc_tr.first}'s, {signed_text(bc_tr.result['mean_diff'])} steps "
        f"{interval_text(bc_tr.result['mean_diff_low'], bc_tr.result['mean_diff_high'])} ({bc_tr.call}); on the held-out "
        f"scenarios, {bc_te.first}'s, {signed_text(bc_te.result['mean_diff'])} "
        f"{interval_text(bc_te.result['mean_diff_low'], bc_te.result['mean_diff_high'])} ({bc_te.call}). The most any chosen "
        f"direction's 95% interval allows it to gain: {_gain_text(conf['train'][k - 1:])} on the training suite, "
        f"{_gain_text(conf['test'][k - 1:])} on the held-out scenarios (each interval alone, not jointly). "
        + _split_text(conf["train"][k - 1:], "training suite") + " " + _split_text(conf["test"][k - 1:], "held-out scenarios"),
        f"- **Completion and time on fresh trials** (the confirmation's secondary endpoints, beside the call, not part of "
        f"it): {_endpoints_text(conf['train'][k - 1:], 'training suite')}; "
        f"{_endpoints_text(conf['test'][k - 1:], 'held-out scenarios')}.",
        f"- **Completion and time, apart** (the map): {_apart_text(dirs['train'], rows['train'][0], 'training suite')}; "
        f"{_apart_text(dirs['test'], rows['test'][0], 'held-out scenarios')}.",
        f"- **Noise**: the median half-width of a direction's 95% interval is {half['train']:,.0f} steps on the training suite "
        f"and {half['test']:,.0f} on the held-out scenarios, against a spread of the directions' differences (10th to 90th "
        f"percentile) of {np.percentile(spread['train'], 10):+,.0f} to {np.percentile(spread['train'], 90):+,.0f} and "
        f"{np.percentile(spread['test'], 10):+,.0f} to {np.percentile(spread['test'], 90):+,.0f}.",
    ]
    if vc is not None:
        text += [
            f"- **How much of a score is the weights'** (training suite, the map's directions; a two-way analysis of variance of "
            "S over directions and the common trials, not clipped at zero): the directions' true mean S vary with a standard "
            f"deviation of {np.sign(vc['between']) * np.sqrt(abs(vc['between'])):,.0f} steps"
            + (" (a negative variance estimate: the directions differ less than the trials can show)" if vc["between"] < 0 else "")
            + f"; what one trial adds to a direction's score beyond the trial's common luck, {np.sqrt(vc['resid']):,.0f}. "
            "The share of the difference between two directions' scores on T common trials that is the weights' (the rest is "
            f"noise; negative with a negative variance) is {vc['reliability_1']:.2f} at T = 1, {vc['reliability_8']:.2f} at "
            f"T = 8 and {vc['reliability_32']:.2f} at T = 32. That is the whole sphere's, set by its poor directions; among the "
            "best tenth on the training suite (a selection, so a rough guide) the directions vary by "
            f"{np.sign(vc_top['between']) * np.sqrt(abs(vc_top['between'])):,.0f} steps against {np.sqrt(vc_top['resid']):,.0f} "
            f"for a trial, {vc_top['reliability_8']:.2f} at T = 8: near the top, telling directions apart takes many more trials."]
    text += ["",
             "## The paper's weight sets on the map", "",
             "Against the intuitive weights, on the map's trials (their own Holm family of two); the confirmation scores them "
             "again on fresh trials (below):", "", md_refs, "",
             "## The terms", "",
             "Per term, over the map's directions: how a direction's difference from the intuitive weights goes with its cosine "
             "with the term's axis (Spearman; negative: more of the term is better), where the best tenth of the directions lie "
             "on the axis, and the intuitive weights' cosine. The per-term ablation (each weight of the intuitive set put to zero) "
             "is the study `ablation`.", "", md_terms, "",
             f"![Each direction against {REFERENCE}, by term](figures/{f1.name})", "",
             "## The confirmation", "",
             "Each chosen direction (first) against the intuitive weights (second) on fresh trials, with every column of the "
             "comparison reports (medians and means of S, the paired differences with their two-level intervals, the signed-rank "
             "tests, completion with McNemar's test, the time ratio on missions both complete, and the scenarios the call "
             "hinges on).", "", md_confirm, "",
             "## Transfer to the held-out scenarios", "",
             f"![Training against held-out](figures/{f2.name})", "",
             "## The slice", "",
             f"Centre: direction {centre} ({', '.join(f'{t} {v:+.2f}' for t, v in zip(TERMS, b))}; cosine with the intuitive "
             f"weights {float(cosine(b, refs[0])):.2f}). Each point's mean S minus the intuitive weights' on the same "
             f"{s['slice_trials']} trials, split into its two parts: the missions it fails beyond the intuitive weights' (each adds the "
             "penalty to S) and its time on the missions both complete (the geometric mean of the ratio of steps). "
             + _chart_text(marks) + " Every point is in `tables/slice.csv`.", "",
             f"![The slice](figures/{f3.name})", "",
             "## Tables", "",
             "`tables/map.csv`: every set of the map with its weights, cosine with the intuitive weights and, per sample, mean and "
             "median S, completion, the paired difference with its interval, the p values (raw, Holm, Benjamini-Hochberg), the "
             "time ratio on missions both complete and the call. `tables/confirmation.csv`, `tables/terms.csv`, "
             "`tables/references.csv`, `tables/slice.csv`: as shown above.", ""]
    (tmp / "report.md").write_text("\n".join(text) + "\n")
