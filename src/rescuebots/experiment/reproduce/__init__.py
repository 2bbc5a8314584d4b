"""The paper's experiment (section 4.2; MODEL.md section 13), stored step by step.

1. The GA with conflict resolution, ``ga_runs`` times (the paper: fifteen).
2. The best weight set of those runs, ``final_trials`` trials of the suite, with conflict resolution.
3. The GA without conflict resolution, ``ga_runs`` times.
4. Its best weight set, ``final_trials`` trials, without conflict resolution.
5. The intuitive weights (Table 1), ``final_trials`` trials, without conflict resolution.
6. The intuitive weights, ``final_trials`` trials, with conflict resolution.

The robust edition (preset ``robust``; issue "weights that hold on fresh missions") adds, through
optional settings whose defaults are the paper's (:data:`ROBUST_DEFAULTS`): the GA's trials per
generation chosen by a measured study (``ga_trials: 0``), parents re-evaluated, the winner of each
run chosen on a validation batch, a fixed budget of generations (``converge: 0``), the other
optimisers at the same budget (``optimizer_runs``), and every reported weight set scored also on a
held-out suite (``test_suite``) that no optimiser sees. See :mod:`rescuebots.experiment.reproduce.robust`.

Every generation of every GA run and every chunk of ``chunk_trials`` trials is committed to the
store before the next begins, so a killed run resumes where it stopped and finishes with the same
numbers. Steps 2, 4, 5 and 6 use one evaluation seed and trials 0 .. final_trials - 1, so the
pairs the paper compares are scored on the same missions. The report is built from the store
alone (:mod:`rescuebots.experiment.reproduce.report`).


Its modules: :mod:`.spec` (the settings), :mod:`.runner` (the run into the store), :mod:`.robust`
(the robust edition) and :mod:`.report` (built from the store alone); its kind is registered in
:mod:`rescuebots.runs.kinds`.
"""
