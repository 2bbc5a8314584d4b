"""The robust edition of the paper's experiment: the parts the ``robust`` preset adds.

* :func:`trials_study`: how many trials per weight set per generation the robust GA uses, chosen by
  a small measured study (``ga_trials: 0`` in a preset).
* the other optimisers run at the GA's budget, with conflict resolution (:data:`rescuebots.experiment.reproduce.spec.OPTIMIZER_ARMS`).
* :func:`run_optimizer_comparison`: those runs, stored, resumable.

The trials study. ``STUDY_SETS`` weight sets near the intuitive ones (each weight plus N(0, 0.3),
clipped to [-1, 1]: the kind of close competitors the GA must tell apart once it has found good
weights) are each scored on ``STUDY_TRIALS`` trials of the training suite, with conflict
resolution and common random numbers. From these, the trial-to-trial variance of a weight set's
score (``within``) and the variance of the weight sets' true scores (``between``, the variance of
their means less what the trials add to it) give the *reliability* of a score from T trials:
``between / (between + within / T)``, the share of the differences between T-trial scores that
come from the weights rather than from the trials. The robust GA takes the smallest T of
:data:`STUDY_CHOICES` whose reliability reaches :data:`RELIABILITY`, or the largest of them when
none does (the budget's limit; the report says so).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from rescuebots.model.weights import NAMED, as_vector
from rescuebots.store import Store

STUDY_SETS = 24


STUDY_TRIALS = 16


STUDY_CHOICES = (1, 2, 4, 8)


#: The reliability a score must reach: half of what separates two scores is then the weights.
RELIABILITY = 0.5


STUDY_LABEL = "trials-study"


def study_weights(seed: int) -> np.ndarray:
    """The study's weight sets, float64 (STUDY_SETS, 7): the intuitive weights, perturbed."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, 7])))
    return np.clip(as_vector(NAMED["intuitive"])[None, :] + rng.normal(0.0, 0.3, (STUDY_SETS, 7)), -1.0, 1.0)


def reliability(S: np.ndarray) -> dict[str, Any]:
    """The study's figures from suite scores ``S`` (sets, trials).

    Returns:
        ``within`` and ``between`` (variances), ``mean`` S, ``reliability`` per T of
        :data:`STUDY_CHOICES`, the split-half Spearman correlation per T (the first T trials
        against the second half), and the ``chosen`` T.
    """
    from scipy.stats import spearmanr

    S = np.asarray(S, dtype=np.float64)
    n = S.shape[1]
    within = float(S.var(axis=1, ddof=1).mean())
    between = max(0.0, float(S.mean(axis=1).var(ddof=1)) - within / n)
    rel = {T: between / (between + within / T) if between + within > 0 else 1.0 for T in STUDY_CHOICES}
    held = S[:, n // 2 :].mean(axis=1)
    split = {T: float(spearmanr(S[:, :T].mean(axis=1), held)[0]) for T in STUDY_CHOICES if T <= n // 2}
    chosen = next((T for T in STUDY_CHOICES if rel[T] >= RELIABILITY), STUDY_CHOICES[-1])
    return {"within": within, "between": between, "mean": float(S.mean()), "reliability": rel, "split_half": split,
            "chosen": chosen, "reached": rel[chosen] >= RELIABILITY}


def trials_study(store: Store, key: str, runner: Any, seed: int, label: str = STUDY_LABEL) -> dict[str, Any]:
    """Run (or read back) the trials study of experiment ``key``, stored under ``label`` (one per
    regime); returns :func:`reliability`'s figures."""
    W = study_weights(seed)
    done = store.chunks(key, label, arrays=False)
    for i in range(len(done), STUDY_SETS):
        t0 = time.perf_counter()
        sc, steps, ok, fail = runner.missions(W[i : i + 1], trials=STUDY_TRIALS, seed=seed, trial_offset=0)
        store.add_chunk(key, label, i, run={"weights": [float(v) for v in W[i]], "conflicts": True}, seed=seed, trial_offset=0,
                        missions={"scores": sc[0], "steps": steps[0], "done": ok[0], "failures": fail[0]}, wall_s=time.perf_counter() - t0)
    return study_figures(store, key, label)


def study_figures(store: Store, key: str, label: str = STUDY_LABEL) -> dict[str, Any]:
    """The trials study's figures, from the store, with ``failed_trials``: the share of the
    study's trials in which some mission failed (each adds its penalty to S)."""
    chunks = store.chunks(key, label)
    S = np.array([c["scores"] for c in chunks], dtype=np.int64).sum(axis=2)  # (sets, trials): each trial's suite score
    out = reliability(S)
    done = np.array([c["done"] for c in chunks], dtype=bool)  # (sets, trials, scenarios)
    out["failed_trials"] = float((~done.all(axis=2)).mean())
    out["sd_median"] = float(np.median(S.astype(np.float64).std(axis=1, ddof=1)))
    return out


