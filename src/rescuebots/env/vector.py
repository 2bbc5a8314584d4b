"""The Gymnasium face: :class:`RescueVectorEnv`, a ``VectorEnv`` whose agent is the whole team.

    from rescuebots.env.vector import RescueVectorEnv
    envs = RescueVectorEnv(load_suite("smoke").scenarios, num_envs=256)
    obs, info = envs.reset(seed=0)
    obs, reward, terminated, truncated, info = envs.step(envs.action_space.sample())

It is :class:`rescuebots.env.BatchedRescueEnv` with Gymnasium's spaces (see it for the actions,
the decision points, the rewards and the episodes). Auto-reset is Gymnasium's ``next-step`` mode
(``metadata["autoreset_mode"]``): the step after a mission ends starts the next one and ignores
that environment's actions.

Spaces (per environment; the batch spaces add the leading ``num_envs``): observations are a
``Dict`` of ``robot`` (Rmax, NROB), ``parts`` (Rmax, Pmax, NPART), ``messages`` (Rmax, L, NMSG)
(float32 Boxes), ``part_mask`` (Rmax, Pmax), ``action_mask`` (Rmax, A), ``robot_mask`` (Rmax)
(int8 Boxes of 0 and 1) and ``target`` (Rmax) (int64, -1: none); actions are
``MultiDiscrete([A] * Rmax)`` (allocation mode: one action per robot, padding robots ignored) or
``Box(-1, 1, (7,))`` (weights mode, the team's weights; ``(Rmax, 7)`` with ``per_robot``). Needs the
``rl`` extra (gymnasium).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from rescuebots.env.core import BatchedRescueEnv
from rescuebots.model.scenario import Scenario

_MASKS = ("part_mask", "action_mask", "robot_mask")


class RescueVectorEnv(VectorEnv):
    """``num_envs`` missions as a Gymnasium ``VectorEnv`` (see the module's docstring).

    Args:
        scenarios: The scenarios episodes cycle through.
        num_envs: Environments in the batch.
        **kwargs: :class:`~rescuebots.env.BatchedRescueEnv`'s options, ``regime`` among them
            (``"extended"``, the default, or ``"paper"``: the regime applied to every scenario,
            MODEL.md 17).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, scenarios: Sequence[Scenario], num_envs: int = 1, **kwargs: Any) -> None:
        self.core = BatchedRescueEnv(scenarios, num_envs=num_envs, autoreset=True, **kwargs)
        self.num_envs = self.core.num_envs
        self.render_mode = None
        shapes = {k: v[1:] for k, v in self.core.obs_shapes.items()}
        single: dict[str, spaces.Space] = {}
        for k, shp in shapes.items():
            if k in _MASKS:
                single[k] = spaces.Box(0, 1, shp, np.int8)
            elif k == "target":
                single[k] = spaces.Box(-1, self.core.max_parts - 1, shp, np.int64)
            else:
                single[k] = spaces.Box(-np.inf, np.inf, shp, np.float32)
        self.single_observation_space = spaces.Dict(single)
        if self.core.mode == "allocation":
            self.single_action_space = spaces.MultiDiscrete(np.full(self.core.max_robots, self.core.n_actions, dtype=np.int64))
        else:
            shp = (self.core.max_robots, 7) if self.core.per_robot else (7,)
            self.single_action_space = spaces.Box(-1.0, 1.0, shp, np.float64)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)

    def _out(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {k: (v.astype(np.int8) if k in _MASKS else v.copy()) for k, v in obs.items()}

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        """Start every environment's mission: with a seed, episodes 0 .. num_envs - 1 of that seed
        (or from ``options["episode"]``); without, the next episodes."""
        if isinstance(seed, list):
            if not seed:
                raise ValueError("seed must be a whole number, a list of them (the first is used) or None, got []")
            seed = seed[0]
        episode = None if not options or "episode" not in options else options["episode"]  # checked by the core
        obs = self.core.reset(seed=seed, episode=episode)
        if seed is not None:
            self._np_random, self._np_random_seed = np.random.default_rng(seed), seed
        return self._out(obs), {}

    def step(self, actions: Any):
        obs, rew, term, trunc, info = self.core.step(np.asarray(actions))
        return self._out(obs), rew.copy(), term.copy(), trunc, info

    def close_extras(self, **kwargs: Any) -> None:
        return None
