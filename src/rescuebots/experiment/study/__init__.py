"""Studies (``rescuebots study``): the paper's open questions, as experiments anyone can rerun,
change and extend.

A study names a *base* (a suite, or generator settings; weights, allocation policy, conflict
switch; optionally a rebuilt team and settings for every scenario), the *factors* it varies with
their levels, the trials per cell and the measures. Every combination of levels is a *cell*
(the full factorial, in the order the factors are listed). Every cell runs the same missions:
one seed, trials 0 .. trials - 1, and a scenario's luck comes from its name, the seed and the
trial, never from a level (common random numbers, MODEL.md 16). Each chunk of trials of a cell is
committed to the store before the next begins, so a killed study resumes where it stopped and
finishes with the same numbers; the report is built from the store alone
(:mod:`rescuebots.experiment.study.report`).

Factors:

- ``SECTION.FIELD``, any field of a scenario's ``communication``, ``limits``, ``protocol`` or
  ``faults`` (e.g. ``communication.range``, ``protocol.wait_patience``, ``faults.count``): every
  level is checked against the field's own bounds, and every cell's scenarios are validated as
  strictly as a scenario file.
- ``team.size`` and ``team.composition``: the team rebuilt from robot types (:func:`build_team`).
- ``allocator``, ``weights``, ``conflicts``: how the robots decide. A weights level is a named
  set, a weight file, or a named set with terms changed, ``NAME:TERM=VALUE[,TERM=VALUE]``
  (``intuitive:distance=0`` is the intuitive weights without the distance term: an ablation).

A study file (YAML or JSON)::

    name: patience
    description: ...
    base: {suite: paper50, weights: intuitive, allocator: immune, conflicts: true}
    factors: {protocol.wait_patience: [50, 100, 200, null], conflicts: [true, false]}
    series: conflicts    # optional: the factor drawn as lines in every other factor's figure
    regime: paper        # optional (default extended): the regime every cell runs in (MODEL.md 17)
    trials: 10

The regime is applied to the base scenarios first; the study's ``base.scenario`` settings and its
levels after, so a study of patience in the paper regime still varies patience. It is part of the
settings: a study in another regime is another experiment.


Its modules: :mod:`.spec` (the settings and the study file), :mod:`.design` (cells and their
scenarios), :mod:`.runner` (the run into the store) and :mod:`.report` (built from the store alone);
its kind is registered in :mod:`rescuebots.runs.kinds`.
"""
