"""rescuebots: immune-inspired multi-robot search and rescue.

Data flows one way: scenario (:mod:`rescuebots.model`, :mod:`rescuebots.scenarios`) -> engine
(:mod:`rescuebots.engine`) -> scores -> optimiser / experiment -> report. Plotting lives apart and
is never imported by the core.
"""

__version__ = "0.1.0"

from rescuebots.errors import RescueError  # noqa: E402

__all__ = ["RescueError", "__version__"]
