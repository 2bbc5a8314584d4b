"""What an optimiser minimises, computed from the missions a runner scored.

Single objective (``objective`` in the settings), from the suite scores ``S`` (n, trials):

* ``"mean"``: the mean S over the trials (the paper's, with one trial);
* ``"q90"``: the 90th percentile of S over the trials (linear interpolation), for users who fear
  the bad missions more than they value the average one;
* ``"median"``: the median S over the trials, which a trial with a failed mission (its penalty
  tens of thousands of steps) moves no more than any other bad trial;
* ``"trimmed"``: the mean S after the lowest and highest fifth of the trials are left out
  (``scipy.stats.trim_mean`` with 0.2; with fewer than five trials nothing is left out).

The median and the trimmed mean are robust to the penalty's heavy tail; the trials study
(:mod:`rescuebots.experiment.reproduce.robust`) measures how reliable each is at each budget.

Several objectives (``objectives``, for NSGA-II), each from the missions of shape
(n, trials, scenarios):

* ``"time"``: the mean suite score S (mission steps, a failed mission counted at its penalty);
* ``"failures"``: the share of missions that did not finish;
* ``"messages"``: the mean messages broadcast per mission.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

OBJECTIVES = ("mean", "q90", "median", "trimmed")
#: The share of the trials the trimmed mean leaves out at each end.
TRIM = 0.2
MULTI_OBJECTIVES = ("time", "failures", "messages")


def fitness(S: np.ndarray, objective: str = "mean") -> np.ndarray:
    """The single objective of each weight set: float64 (n,) from suite scores (n, trials)."""
    S = np.asarray(S, dtype=np.float64)
    if objective == "mean":
        return S.mean(axis=1)
    if objective == "q90":
        return np.quantile(S, 0.9, axis=1)
    if objective == "median":
        return np.median(S, axis=1)
    if objective == "trimmed":
        from scipy.stats import trim_mean

        return np.asarray(trim_mean(S, TRIM, axis=1), dtype=np.float64)
    raise ValueError(f"objective is one of {', '.join(OBJECTIVES)}")


def objective_matrix(missions: Sequence[np.ndarray], names: Sequence[str]) -> np.ndarray:
    """The objectives ``names`` of each weight set, float64 (n, len(names)).

    Args:
        missions: A runner's ``missions_and_messages`` answer: scores, steps, completion,
            failure cause, messages and bytes, each (n, trials, scenarios).
        names: Objectives from :data:`MULTI_OBJECTIVES`.
    """
    scores, _, done, _, messages = missions[:5]
    cols = []
    for name in names:
        if name == "time":
            cols.append(np.asarray(scores, dtype=np.float64).sum(axis=2).mean(axis=1))
        elif name == "failures":
            cols.append(1.0 - np.asarray(done, dtype=np.float64).mean(axis=(1, 2)))
        elif name == "messages":
            cols.append(np.asarray(messages, dtype=np.float64).mean(axis=(1, 2)))
        else:
            raise ValueError(f"objectives are from {', '.join(MULTI_OBJECTIVES)}")
    return np.stack(cols, axis=1)
