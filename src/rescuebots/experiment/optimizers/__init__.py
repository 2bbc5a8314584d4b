"""Optimisers compared over runs (``rescuebots optimizers``): every optimiser at one budget, many
independent runs each, every run's winner scored on fresh trials of the training suite and of
held-out scenarios beside the intuitive weights; the run is the unit, with a test between
optimisers and an equivalence test against the intuitive weights.

Its modules: :mod:`.spec` (the settings), :mod:`.runner` (the run into the store, resumable
generation by generation) and :mod:`.report` (built from the store alone); its kind is
registered in :mod:`rescuebots.runs.kinds`.
"""
