"""The weights' landscape (``rescuebots landscape``): is there anything in the seven weights to
optimise? The suite score over directions of the weights (only a direction matters), mapped,
confirmed on fresh trials and on held-out scenarios, and sliced round the best region.

Its modules: :mod:`.spec` (the settings), :mod:`.design` (the directions, the choice of the
confirmed ones, the slice's grid), :mod:`.runner` (the run into the store, resumable a chunk of
directions at a time) and :mod:`.report` (built from the store alone); its kind is registered in
:mod:`rescuebots.runs.kinds`.
"""
