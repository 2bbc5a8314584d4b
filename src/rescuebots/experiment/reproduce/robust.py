"""The robust edition of the paper's experiment: the parts the ``robust`` preset adds.

* :func:`trials_study`: how many trials per weight set per generation the robust GA uses, chosen by
  a small measured study (``ga_trials: 0`` in a preset).
* the other optimisers run at the GA's budget, with conflict resolution (:data:`rescuebots.experiment.reproduce.spec.OPTIMIZER_ARMS`).

The trials study (``study_design``):

* ``"ga-box"`` (the robust presets'): ``STUDY_SETS`` weight sets drawn uniformly in [-1, 1]^7, the
  distribution the GA itself starts from and searches, each scored on ``STUDY_TRIALS`` trials of
  the training suite, with conflict resolution and common random numbers (every set on the same
  trials). The trials are split into three batches of equal size: A picks the better half of the
  sets (by mean S), the competitors the GA must tell apart once it selects; B and C measure.
* ``"near-intuitive"`` (the earlier study, kept so that stores made with it still read): 24 sets
  near the intuitive weights (each weight plus N(0, 0.3), clipped), 16 trials.

What is measured, for every objective of :data:`rescuebots.optim.objectives.OBJECTIVES` (the mean
S and the robust ones) and each budget T of :data:`STUDY_CHOICES`:

* the **split-half reliability** of a T-trial score: the correlation across sets of the objective
  on T trials of batch B with the objective on T other trials of batch C (averaged over the
  batch's disjoint blocks of T). Two scores of the same sets on independent trials correlate by
  the share of their spread that is the sets', so this is the reliability of one T-trial score,
  for any objective, with nothing to clip. It is measured over all the sets and over the better
  half (chosen on batch A, so the choice does not bias B and C);
* for the mean, also the **variance components** of a two-way analysis of variance over sets and
  the common trials of B and C (:func:`rescuebots.experiment.stats.variance_components`): a
  trial's common luck, which shifts every set alike, is taken out, and the sets' variance is not
  clipped at zero (a negative estimate is reported as it is).

The robust GA takes the smallest T whose split-half reliability among the better half, for the
preset's objective, reaches :data:`RELIABILITY`, or the largest T measured when none does (the
budget's limit; the report says so).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.model.weights import NAMED, as_vector
from rescuebots.store import Store

#: The study's designs: name -> (weight sets, trials per set).
STUDY_DESIGNS: dict[str, tuple[int, int]] = {"ga-box": (32, 24), "near-intuitive": (24, 16)}


STUDY_SETS, STUDY_TRIALS = STUDY_DESIGNS["ga-box"]


STUDY_CHOICES = (1, 2, 4, 8)


#: The reliability a score must reach: half of what separates two scores is then the weights.
RELIABILITY = 0.5


STUDY_LABEL = "trials-study"


def study_weights(seed: int, design: str = "ga-box") -> np.ndarray:
    """The study's weight sets, float64 (sets, 7) of ``design`` (see the module docstring)."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, 7])))
    n = STUDY_DESIGNS[design][0]
    if design == "ga-box":
        return rng.uniform(-1.0, 1.0, (n, 7))
    return np.clip(as_vector(NAMED["intuitive"])[None, :] + rng.normal(0.0, 0.3, (n, 7)), -1.0, 1.0)


def split_half(S: np.ndarray, objective: str, T: int) -> float:
    """The split-half reliability of a ``T``-trial score by ``objective`` (Pearson, across sets).

    Args:
        S: Suite scores, shape (sets, 2 b): batch B is the first ``b`` trials, batch C the rest.
        objective: One of :data:`rescuebots.optim.objectives.OBJECTIVES`.
        T: Trials per score, at most ``b``.

    Returns:
        The mean over the ``b // T`` disjoint blocks of the correlation between the sets'
        objective on a block of B and on the same block of C; nan when a block's scores do not
        vary.
    """
    from rescuebots.optim.objectives import fitness

    S = np.asarray(S, dtype=np.float64)
    b = S.shape[1] // 2
    rs = []
    for k in range(b // T):
        x = fitness(S[:, k * T : (k + 1) * T], objective)
        y = fitness(S[:, b + k * T : b + (k + 1) * T], objective)
        if x.std() == 0 or y.std() == 0:
            return float("nan")
        rs.append(float(np.corrcoef(x, y)[0, 1]))
    return float(np.mean(rs))


def reliability(S: np.ndarray, objective: str = "mean") -> dict[str, Any]:
    """The study's figures from suite scores ``S`` (sets, trials), the trials common to all sets.

    Returns:
        ``batch`` (trials per batch), ``better`` (indices of the better half, by mean S on batch
        A), ``split_half`` and ``split_half_better``: objective -> T -> reliability (T up to the
        batch), ``components`` and ``components_better``: the mean's variance components on
        batches B and C, ``within`` (the variance of one trial's S about its set's mean, common
        luck included), ``mean`` S, the preset's ``objective``, the ``chosen`` T and whether it
        ``reached`` :data:`RELIABILITY`.
    """
    from rescuebots.experiment.stats import variance_components
    from rescuebots.optim.objectives import OBJECTIVES

    S = np.asarray(S, dtype=np.float64)
    b = S.shape[1] // 3
    A, BC = S[:, :b], S[:, b : 3 * b]
    better = np.sort(np.argsort(A.mean(axis=1), kind="stable")[: (len(S) + 1) // 2])
    Ts = [T for T in STUDY_CHOICES if T <= b]
    sh = {o: {T: split_half(BC, o, T) for T in Ts} for o in OBJECTIVES}
    shb = {o: {T: split_half(BC[better], o, T) for T in Ts} for o in OBJECTIVES}
    rel = shb[objective]
    chosen = next((T for T in Ts if rel[T] >= RELIABILITY), Ts[-1])
    return {"batch": b, "better": better.tolist(), "split_half": sh, "split_half_better": shb,
            "components": variance_components(BC), "components_better": variance_components(BC[better]),
            "within": float(S.var(axis=1, ddof=1).mean()), "mean": float(S.mean()), "objective": objective,
            "chosen": chosen, "reached": bool(rel[chosen] >= RELIABILITY)}


def trials_study(store: Store, key: str, runner: Any, seed: int, label: str = STUDY_LABEL, design: str = "ga-box",
                 objective: str = "mean") -> dict[str, Any]:
    """Run (or read back) the trials study of experiment ``key``, stored under ``label`` (one per
    regime); returns :func:`study_figures`."""
    W = study_weights(seed, design)
    trials = STUDY_DESIGNS[design][1]
    done = store.chunks(key, label, arrays=False)
    for i in range(len(done), len(W)):
        t0 = time.perf_counter()
        sc, steps, ok, fail = runner.missions(W[i : i + 1], trials=trials, seed=seed, trial_offset=0)
        store.add_chunk(key, label, i, run={"weights": [float(v) for v in W[i]], "conflicts": True, "design": design}, seed=seed,
                        trial_offset=0, missions={"scores": sc[0], "steps": steps[0], "done": ok[0], "failures": fail[0]},
                        wall_s=time.perf_counter() - t0)
    return study_figures(store, key, label, objective)


def study_figures(store: Store, key: str, label: str = STUDY_LABEL, objective: str = "mean") -> dict[str, Any]:
    """The trials study's figures (:func:`reliability`), from the store, with ``design`` (what the
    chunks say they are; the earlier study's carry none), ``sets``, ``trials``,
    ``failed_trials`` (the share of the study's trials in which some mission failed, each adding
    its penalty to S) and ``sd_median`` (the median over sets of S's standard deviation over
    trials)."""
    chunks = store.chunks(key, label)
    S = np.array([c["scores"] for c in chunks], dtype=np.int64).sum(axis=2)  # (sets, trials): each trial's suite score
    out = reliability(S, objective)
    done = np.array([c["done"] for c in chunks], dtype=bool)  # (sets, trials, scenarios)
    out["design"] = str(chunks[0].get("design", "near-intuitive"))
    out["sets"], out["trials"] = S.shape
    out["failed_trials"] = float((~done.all(axis=2)).mean())
    out["sd_median"] = float(np.median(S.astype(np.float64).std(axis=1, ddof=1)))
    return out
