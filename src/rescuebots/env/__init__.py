"""Learned allocation: a batched multi-agent environment over the mission engine.

- :class:`BatchedRescueEnv` (:mod:`.core`): the native batched core, numpy arrays in and out,
  all in compiled code; importable with the package's own dependencies.
- :class:`~rescuebots.env.parallel.RescueParallelEnv`: a PettingZoo ``ParallelEnv`` (robots are
  agents), and :class:`~rescuebots.env.vector.RescueVectorEnv`: a Gymnasium ``VectorEnv`` (the
  team is one agent). Both need the ``rl`` extra (``pip install 'rescuebots[rl]'``) and are
  imported only when used.
- :func:`~rescuebots.env.check.check_determinism`: two runs, one seed, the same actions: the same
  whole trajectories.
"""

from __future__ import annotations

from rescuebots.env.core import FIRST_PART, KEEP, MODES, REWARDS, SEARCH, BatchedRescueEnv
from rescuebots.env.kernel import MESSAGE_FEATURES, PART_FEATURES, ROBOT_FEATURES

__all__ = ["FIRST_PART", "KEEP", "MESSAGE_FEATURES", "MODES", "PART_FEATURES", "REWARDS", "ROBOT_FEATURES", "SEARCH",
           "BatchedRescueEnv", "RescueParallelEnv", "RescueVectorEnv", "check_determinism"]


def __getattr__(name: str):
    if name == "RescueParallelEnv":
        from rescuebots.env.parallel import RescueParallelEnv

        return RescueParallelEnv
    if name == "RescueVectorEnv":
        from rescuebots.env.vector import RescueVectorEnv

        return RescueVectorEnv
    if name == "check_determinism":
        from rescuebots.env.check import check_determinism

        return check_determinism
    raise AttributeError(f"module 'rescuebots.env' has no attribute {name!r}")
