"""Weight optimisers behind one ``ask()``/``tell()`` interface, and their termination.

Data flow: an optimiser asks for weight sets to score (shape (n, 7)); a runner
(:mod:`rescuebots.runs.runners`, injected) scores them on a suite with the engine (locally or on a
Dask cluster); the optimiser is told the scores (lower is
better). :func:`rescuebots.optim.loop.optimize` drives this and checkpoints every generation.
"""

from rescuebots.optim.base import Optimizer, Termination
from rescuebots.optim.ga import PaperGA
from rescuebots.optim.random_search import RandomSearch

__all__ = ["Optimizer", "PaperGA", "RandomSearch", "Termination"]
