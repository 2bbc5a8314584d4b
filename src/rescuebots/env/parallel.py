"""The PettingZoo face: :class:`RescueParallelEnv`, a ``ParallelEnv`` whose agents are the robots.

    from rescuebots.env.parallel import RescueParallelEnv
    env = RescueParallelEnv(load_suite("smoke").scenarios)
    obs, infos = env.reset(seed=0)
    while env.agents:
        actions = {a: policy(obs[a]) for a in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)

It is one environment of :class:`rescuebots.env.BatchedRescueEnv` (see it for the actions, the
decision points and the rewards; every robot gets the team's reward). Agents are ``robot_0`` ..
``robot_{n-1}`` of the episode's team (``possible_agents`` spans the largest team of the
scenarios). A robot that fails is terminated and leaves ``agents``; PettingZoo does not let an
agent come back, so should it recover it goes on without orders (under ``allocator="none"`` it
searches). When the mission ends every agent is terminated (the step limit, with its penalty, is
part of the paper's task, not a truncation); ``reset()`` without a seed starts the next episode.

Allocation mode: each agent's observation is ``{"observation": float32 (D,), "action_mask": int8 (A,)}``
(the robot's features, then each part's, the part mask and its last messages, flattened in that
order: see :meth:`RescueParallelEnv.layout`) and its action a ``Discrete(A)``. Weights mode: the
observation is the float32 vector alone and the action a ``Box(-1, 1, (7,))``, each robot's own
weights. Needs the ``rl`` extra (gymnasium, pettingzoo).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from rescuebots.env.core import KEEP, BatchedRescueEnv
from rescuebots.env.kernel import RF_DECIDE
from rescuebots.model.scenario import Scenario


def flat_features(obs: dict[str, np.ndarray], e: int, r: int) -> np.ndarray:
    """Robot ``r`` of environment ``e``'s observation as one float32 vector (robot, parts, part mask, messages)."""
    return np.concatenate([obs["robot"][e, r], obs["parts"][e, r].ravel(), obs["part_mask"][e, r].astype(np.float32),
                           obs["messages"][e, r].ravel()]).astype(np.float32)


class RescueParallelEnv(ParallelEnv):
    """A PettingZoo ``ParallelEnv`` over one mission at a time (see the module's docstring).

    Args:
        scenarios: The scenarios episodes cycle through.
        **kwargs: :class:`~rescuebots.env.BatchedRescueEnv`'s options (``mode``, ``allocator``,
            ``weights``, ``conflicts``, ``decision_interval``, ``max_skip``, ``messages``,
            ``reward``, ``delivery_bonus``, ``regime``: ``"extended"``, the default, or
            ``"paper"``, the regime applied to every scenario, MODEL.md 17); the weights mode is
            per robot.
    """

    metadata = {"name": "rescuebots_v0", "render_modes": []}

    def __init__(self, scenarios: Sequence[Scenario], **kwargs: Any) -> None:
        if kwargs.get("mode", "allocation") == "weights":
            kwargs["per_robot"] = True
        self.core = BatchedRescueEnv(scenarios, num_envs=1, autoreset=False, threads=1, **kwargs)
        self.render_mode = None
        self.possible_agents = [f"robot_{i}" for i in range(self.core.max_robots)]
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        shapes = self.core.obs_shapes
        self._dim = (shapes["robot"][2] + shapes["parts"][2] * shapes["parts"][3] + shapes["part_mask"][2]
                     + shapes["messages"][2] * shapes["messages"][3])
        vec = spaces.Box(-np.inf, np.inf, (self._dim,), np.float32)
        if self.core.mode == "allocation":
            obs_space: spaces.Space = spaces.Dict({"observation": vec, "action_mask": spaces.Box(0, 1, (self.core.n_actions,), np.int8)})
            act_space: spaces.Space = spaces.Discrete(self.core.n_actions)
        else:
            obs_space, act_space = vec, spaces.Box(-1.0, 1.0, (7,), np.float64)
        self._obs_spaces = {a: obs_space for a in self.possible_agents}
        self._act_spaces = {a: act_space for a in self.possible_agents}
        for i, a in enumerate(self.possible_agents):
            self._obs_spaces[a].seed(i)
        self.agents: list[str] = []
        self._obs: dict[str, np.ndarray] | None = None

    def observation_space(self, agent: str) -> spaces.Space:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._act_spaces[agent]

    def layout(self) -> dict[str, tuple[int, int]]:
        """Where each block lies in an agent's observation vector: ``{name: (start, stop)}``."""
        s = self.core.obs_shapes
        sizes = {"robot": s["robot"][2], "parts": s["parts"][2] * s["parts"][3], "part_mask": s["part_mask"][2],
                 "messages": s["messages"][2] * s["messages"][3]}
        out, k = {}, 0
        for name, n in sizes.items():
            out[name] = (k, k + n)
            k += n
        return out

    def _agent_obs(self, r: int) -> Any:
        v = flat_features(self._obs, 0, r)
        if self.core.mode == "allocation":
            return {"observation": v, "action_mask": self._obs["action_mask"][0, r].astype(np.int8)}
        return v

    def _infos(self, names: list[str], info: dict[str, np.ndarray] | None) -> dict[str, dict[str, Any]]:
        out = {}
        for a in names:
            r = self._index[a]
            d = {"decide": bool(self._obs["robot"][0, r, RF_DECIDE] > 0.5), "target": int(self._obs["target"][0, r])}
            if info is not None:
                d.update({"t": int(info["t"][0]), "steps": int(info["steps"][0]), "episode": int(info["episode"][0])})
                if info["score"][0] >= 0:
                    d.update({"score": int(info["score"][0]), "completed": bool(info["completed"][0])})
            out[a] = d
        return out

    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start a mission: with a seed, episode 0 of that seed (or ``options["episode"]``); without, the next one."""
        episode = None if not options or "episode" not in options else options["episode"]  # checked by the core
        self._obs = self.core.reset(seed=seed, episode=episode)
        n = int(self.core.robots_per_env[0])
        self.agents = [a for a in self.possible_agents[:n] if self._obs["robot_mask"][0, self._index[a]]]
        return {a: self._agent_obs(self._index[a]) for a in self.agents}, self._infos(self.agents, None)

    def step(self, actions: dict[str, Any]):
        core = self.core
        if core.mode == "allocation":
            arr = np.full((1, core.max_robots), KEEP, dtype=np.int64)
            for a, act in actions.items():
                if a in self._index:
                    arr[0, self._index[a]] = int(act)
        else:
            arr = np.zeros((1, core.max_robots, 7))
            arr[0, :, :] = core.weights
            for a, act in actions.items():
                if a in self._index:
                    arr[0, self._index[a], :] = np.asarray(act, dtype=np.float64)
        self._obs, rew, term, _trunc, info = core.step(arr)
        live = list(self.agents)
        ended = bool(term[0])
        obs = {a: self._agent_obs(self._index[a]) for a in live}
        rewards = {a: float(rew[0]) for a in live}
        terminations = {a: ended or not bool(self._obs["robot_mask"][0, self._index[a]]) for a in live}
        truncations = {a: False for a in live}
        infos = self._infos(live, info)
        self.agents = [a for a in live if not terminations[a]]
        return obs, rewards, terminations, truncations, infos

    def render(self) -> None:
        return None

    def close(self) -> None:
        return None

    def state(self) -> np.ndarray:
        """The whole team's observation, one row per possible agent (float32 (max_robots, D))."""
        return np.stack([flat_features(self._obs, 0, r) for r in range(self.core.max_robots)])
