"""What an optimiser minimises, computed from the missions a runner scored.

Single objective (``objective`` in the settings), from the suite scores ``S`` (n, trials):

* ``"mean"``: the mean S over the trials (the paper's, with one trial);
* ``"q90"``: the 90th percentile of S over the trials (linear interpolation), for users who fear
  the bad missions more than they value the average one.

Several objectives (``objectives``, for NSGA-II), each from the missions of shape
(n, trials, scenarios):

* ``"time"``: the mean suite score S (mission steps, a failed mission counted at its penalty);
* ``"failures"``: the share of missions that did not finish;
* ``"messages"``: the mean messages broadcast per mission.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

OBJECTIVES = ("mean", "q90")
MULTI_OBJECTIVES = ("time", "failures", "messages")


def fitness(S: np.ndarray, objective: str = "mean") -> np.ndarray:
    """The single objective of each weight set: float64 (n,) from suite scores (n, trials)."""
    S = np.asarray(S, dtype=np.float64)
    if objective == "mean":
        return S.mean(axis=1)
    if objective == "q90":
        return np.quantile(S, 0.9, axis=1)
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
