"""The comparison of allocation policies (MODEL.md 15; ``rescuebots compare``), stored chunk by chunk.

Every *arm* (a policy with its weights: the immune protocol with the intuitive weights and with its
best GA weights, the greedy policy, the auction, the oracle) runs the same suite under every
*condition* (a message-loss level and a communication range), on the same missions: one seed, and
trials 0 .. trials - 1 under every arm and condition (common random numbers: a scenario's luck
comes from its name, the seed and the trial, never from the loss or the range, MODEL.md 16).

Every chunk of ``chunk_trials`` trials of an arm under a condition is committed to the store
before the next begins, so a killed run resumes where it stopped and finishes with the same
numbers. The report is built from the store alone (:mod:`rescuebots.experiment.compare.report`).

A comparison runs in one regime (MODEL.md 17; the setting ``regime``, default ``extended``):
applied to every scenario first, the condition's loss and range after. The regime is part of the
settings, so a comparison in another regime is another experiment.


Its modules: :mod:`.spec` (the settings), :mod:`.runner` (the run into the store) and :mod:`.report`
(built from the store alone); its kind is registered in :mod:`rescuebots.runs.kinds`.
"""
