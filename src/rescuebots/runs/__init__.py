"""Experiments in the store, below the optimiser and the experiments: the registry of their kinds
and opening one by its settings (:mod:`.kinds`), and the runners that score missions locally or on
Dask (:mod:`.runners`)."""
