"""A batched multi-agent environment over the mission engine, for learned allocation.

    env = BatchedRescueEnv(load_suite("smoke").scenarios, num_envs=64)
    obs = env.reset(seed=0)
    while True:
        actions = my_policy(obs)                       # int64 (64, Rmax)
        obs, reward, terminated, truncated, info = env.step(actions)

Every environment plays one mission at a time on the compiled engine; one :meth:`~BatchedRescueEnv.step`
is one Python call for the whole batch, and the environments run on all cores (threads over
chunks, as the engine's batches do). Robots are padded to the largest team (``max_robots``) and
parts to the most parts (``max_parts``); ``obs["robot_mask"]`` marks the real, working robots.

**Episodes.** Environment ``e``'s ``k``-th mission is episode ``g = k * num_envs + e``: scenario
``g % len(scenarios)``, trial ``g``, under the seed given to :meth:`reset`. Its random streams are
the engine's (MODEL.md 16), so episode ``g`` with the same actions is the same mission as
``run_mission(scenarios[g % S], weights, seed=seed, trial=g)``, whatever ``num_envs`` or the
thread count; with ``allocator="immune"`` and every action ``KEEP`` it is that mission exactly.

**Regimes** (MODEL.md 17): ``regime`` (default ``"extended"``, each scenario's own settings) is
applied to the scenarios when the environment is built, as ``rescuebots run --regime`` applies it:
under ``"paper"`` a waiting robot waits for ever (``protocol.wait_patience`` None). The scenarios
above are then the regime's (``env.scenarios``; ``env.regime`` names it).

**Auto-reset** (Gymnasium's ``next-step`` mode): a mission that ends returns its last observation
with ``terminated``; the next :meth:`step` ignores that environment's actions, starts its next
mission and returns its first observation with reward 0. ``autoreset=False`` leaves an ended
environment ended until :meth:`reset` (its later steps return reward 0 and ``terminated`` again).

**Actions, allocation mode** (int64 (envs, Rmax)): ``KEEP`` (0) carries on, ``SEARCH`` (1) leaves
any task and searches, ``2 + j`` goes for part ``j``. A robot decides only at a decision point
(``obs["robot"][..., RF_DECIDE]``; see :mod:`rescuebots.env.kernel`): when it can go for a part it
knows of and, since it last decided, it has learned of a new part or become free. Its legal
actions are ``obs["action_mask"]``: part ``j`` when it knows of it, can move it, and it is neither
delivered nor already its task. A robot not at a decision point, or given an illegal action, keeps
what it does (illegal actions are counted in ``info["invalid"]``). One environment step runs the
engine until some robot is at a decision point, the mission ends, or ``max_skip`` steps.
An order is carried out in the engine's step 1b (:func:`rescuebots.engine.phases.allocation.obey`):
the robot goes where it believes the part is and broadcasts a claim; leaving a part it holds, it
lets go and announces it as free. The movement, pushing, help calls and patience stay the engine's.

``allocator`` says what the robots do between orders: ``"none"`` (the default) leaves every
choice to the actions (robots search until sent; they still call for helpers at a heavy part and
broadcast parts they cannot move); ``"immune"`` (or another policy of
:data:`rescuebots.engine.api.ALLOCATORS`) keeps that policy running, the actions overriding it.

**Actions, weights mode** (float (envs, 7), or (envs, Rmax, 7) with ``per_robot=True``): the seven
cost weights (clipped to [-1, 1], the GA's range) of the immune protocol for the next
``decision_interval`` engine steps; a constant action is the GA's setting.

**Observations** (a dict of arrays, fixed shapes): ``robot`` float32 (E, Rmax, NROB) (see
``ROBOT_FEATURES`` and then one column per capability), ``parts`` float32 (E, Rmax, Pmax, NPART)
(``PART_FEATURES``; what robot ``r`` knows of each part: where it last sensed it or a call said it
was, or where it is when in sight), ``part_mask`` bool (E, Rmax, Pmax) (known and not delivered),
``messages`` float32 (E, Rmax, L, NMSG) (``MESSAGE_FEATURES``: the last ``L`` messages it was
sent, newest first; positions relative to it; ``cost`` is a bid's cost, or a call's priority as
the caller knew it), ``action_mask`` bool (E, Rmax, 2 + Pmax),
``robot_mask`` bool (E, Rmax), ``target`` int64 (E, Rmax) (its task's part, -1: none). Lengths
are over the world's width and height (``dx``, ``dy``) or its diagonal (distances).

**Rewards**: minus one per engine step until the mission ends, for the team (every robot gets the
team's); at the step limit, minus the penalty's excess over the limit, so an episode's return is
minus the paper's score (MODEL.md 11). ``reward="shaped"`` adds ``delivery_bonus`` per part
delivered (by default the step limit over the number of parts: a dense signal; it changes the
returns' scale, not which missions are faster).
"""

from __future__ import annotations

import math
import operator
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from numbers import Real
from pathlib import Path

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.allocators import registry
from rescuebots.engine.api import (
    ConflictsLike,
    MissionResult,
    _seed,
    _weights,
    allocator_index,
    conflict_label,
    conflict_mask,
    mission_result,
)
from rescuebots.engine.pack import pack
from rescuebots.engine.records import (
    alloc_env_config,
    alloc_env_obs,
    alloc_env_out,
    alloc_env_scratch,
)
from rescuebots.engine.state import outputs
from rescuebots.env import kernel as EK
from rescuebots.errors import RescueError
from rescuebots.model.scenario import Scenario
from rescuebots.model.weights import as_mapping, load_weights
from rescuebots.scenarios.regimes import get_regime, regime_names

KEEP, SEARCH, FIRST_PART = EK.KEEP, EK.SEARCH_ACTION, EK.FIRST_PART
MODES = ("allocation", "weights")
REWARDS = ("paper", "shaped")
#: Largest episode number: episodes are the engine's trials, int64 (``run_mission``'s trial range).
MAX_EPISODE = 2**63 - 1
#: Bounds of the constructor's whole-number options: (least, most).
LIMITS: dict[str, tuple[int, int]] = {"num_envs": (1, 1_000_000), "decision_interval": (1, 10**9), "max_skip": (0, 10**9),
                                      "messages": (1, 1000), "threads": (1, 4096)}


def _whole(name: str, value: object, lo: int, hi: int) -> int:
    """``value`` as an int when it is a whole number (an int or a numpy integer, not a bool) in
    ``[lo, hi]``; else a one-line ValueError (a float such as 2.7 is refused, never truncated)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a whole number from {lo} to {hi:,}, got {value!r}")
    try:
        v = operator.index(value)
    except TypeError:
        raise ValueError(f"{name} must be a whole number from {lo} to {hi:,}, got {value!r}") from None
    if not lo <= v <= hi:
        raise ValueError(f"{name} must be a whole number from {lo} to {hi:,}, got {v}")
    return int(v)


def _conflicts(value: object) -> np.int64:
    """The conflict switch as the engine's bit mask (:func:`rescuebots.engine.api.conflict_mask`); else a one-line ValueError."""
    try:
        return np.int64(conflict_mask(value))
    except RescueError as e:
        raise ValueError(f"conflicts {e.detail}") from None


def _flag(name: str, value: object) -> bool:
    """``value`` when it is True or False (a numpy bool too); else a one-line ValueError."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


class BatchedRescueEnv:
    """``num_envs`` missions stepped together in compiled code (see the module's docstring).

    Every argument is checked here (and :meth:`reset`'s there), with a one-line ValueError: whole
    numbers must be whole (2.7 is refused, not truncated) and within :data:`LIMITS`, switches
    must be True or False, ``delivery_bonus`` a finite number >= 0, the weights finite and within
    [-1000, 1000] (:data:`~rescuebots.model.weights.MAX_WEIGHT`).

    Args:
        scenarios: The scenarios episodes cycle through (at least one).
        num_envs: Environments in the batch.
        mode: ``"allocation"`` or ``"weights"``.
        allocator: What robots do between orders (allocation mode): ``"none"`` or a policy of
            ``ALLOCATORS``; the weights mode needs ``"immune"`` (the only policy that reads weights).
        weights: The seven weights the immune protocol starts from (a name or an array (7,)).
        conflicts: The conflict switch (MODEL.md 9): True, False, or the names of the decisions on
            (``CONFLICT_DECISIONS``); intersected with each scenario's ``protocol.conflicts``.
        per_robot: Weights mode: one weight vector per robot instead of one for the team.
        decision_interval: Weights mode: engine steps per environment step.
        max_skip: Allocation mode: at most this many engine steps per environment step (0: none).
        messages: How many of its last messages each robot observes (``L``).
        reward: ``"paper"`` or ``"shaped"``; ``delivery_bonus`` its bonus per part delivered.
        autoreset: Start an ended environment's next mission on the next step (``next-step`` mode).
        threads: Threads that step the batch (default: numba's thread count).
        regime: The regime the scenarios run in (MODEL.md 17; a name of
            :func:`rescuebots.scenarios.regimes.regime_names`): ``"extended"`` (the default, each
            scenario's own settings) or ``"paper"`` (the paper's protocol: a waiting robot waits
            for ever), applied to every scenario here, over what its file says.
    """

    def __init__(self, scenarios: Sequence[Scenario], num_envs: int = 1, *, mode: str = "allocation", allocator: str | None = None,
                 weights: object = "intuitive", conflicts: ConflictsLike = True, per_robot: bool = False, decision_interval: int = 25,
                 max_skip: int = 0, messages: int = 4, reward: str = "paper", delivery_bonus: float | None = None,
                 autoreset: bool = True, threads: int | None = None, regime: str = "extended") -> None:
        try:
            if isinstance(scenarios, (str, bytes, Scenario)):
                raise TypeError
            scenarios = list(scenarios)
        except TypeError:
            raise ValueError("scenarios must be a list of Scenario objects (e.g. load_suite(...).scenarios), "
                             f"got {type(scenarios).__name__}") from None
        if not scenarios:
            raise ValueError("BatchedRescueEnv needs at least one scenario")
        for i, s in enumerate(scenarios):
            if not isinstance(s, Scenario):
                raise ValueError(f"scenarios[{i}] must be a Scenario (load it with load_scenario or load_suite), got {type(s).__name__}")
        num_envs = _whole("num_envs", num_envs, *LIMITS["num_envs"])
        if not isinstance(mode, str) or mode not in MODES:
            raise ValueError(f"unknown mode {mode!r}: choose one of {', '.join(MODES)}")
        if not isinstance(reward, str) or reward not in REWARDS:
            raise ValueError(f"unknown reward {reward!r}: choose one of {', '.join(REWARDS)}")
        if allocator is not None and not isinstance(allocator, str):
            raise ValueError(f"allocator must be a policy's name or None, got {allocator!r}")
        allocator = allocator or ("none" if mode == "allocation" else "immune")
        if mode == "weights" and allocator != "immune":
            raise ValueError(f"the weights mode drives the immune protocol (the only policy that reads weights), not {allocator!r}")
        if allocator != "none":
            allocator_index(allocator)  # a clear error for an unknown name
        decision_interval = _whole("decision_interval", decision_interval, *LIMITS["decision_interval"])
        max_skip = _whole("max_skip", max_skip, *LIMITS["max_skip"])
        messages = _whole("messages", messages, *LIMITS["messages"])
        if threads is not None:
            threads = _whole("threads", threads, *LIMITS["threads"])
        if not isinstance(regime, str) or regime not in regime_names():
            raise ValueError(f"unknown regime {regime!r}: choose one of {', '.join(regime_names())}")
        scenarios = list(get_regime(regime).apply_all(scenarios))
        if delivery_bonus is not None:
            if isinstance(delivery_bonus, (bool, np.bool_)) or not isinstance(delivery_bonus, Real) \
                    or not math.isfinite(float(delivery_bonus)) or float(delivery_bonus) < 0:
                raise ValueError("delivery_bonus must be a finite number >= 0 (or None: the step limit over the parts), "
                                 f"got {delivery_bonus!r}")
        self.scenarios = scenarios
        self.regime = regime
        self.num_envs = num_envs
        self.mode = mode
        self.allocator = allocator
        self._alloc = registry.number(allocator) if allocator == "none" else allocator_index(allocator)
        self._step = EK.step_range_for(registry.group_key())  # found once, not at every step
        w = _weights(load_weights(weights) if isinstance(weights, (str, Path)) else weights)  # (shape, finiteness, bounds)
        if w.shape[0] != 1:
            raise ValueError(f"weights must be one set of 7 numbers, got {w.shape[0]} sets")
        self.weights = w[0]
        self._conf = _conflicts(conflicts)  # the engine's bit mask (always an int64: one compiled signature)
        self.conflicts = conflict_label(self._conf)
        self.per_robot = _flag("per_robot", per_robot)
        self.decision_interval = decision_interval
        self.max_skip = max_skip
        self.reward_mode = reward
        self.packed = pack(scenarios)
        self.max_robots = max(len(s.robots) for s in scenarios)
        self.max_parts = max(len(s.parts) for s in scenarios)
        self.capabilities = list(self.packed.capabilities)
        limit = max(s.limits.step_limit for s in scenarios)
        self.delivery_bonus = 0.0 if reward == "paper" else float(limit / self.max_parts if delivery_bonus is None else delivery_bonus)
        self.autoreset = _flag("autoreset", autoreset)
        self.n_actions = FIRST_PART + self.max_parts
        self.threads = threads
        E, R, P, L = self.num_envs, self.max_robots, self.max_parts, int(messages)
        self.obs_shapes = {
            "robot": (E, R, EK.NROB_BASE + len(self.capabilities)), "parts": (E, R, P, EK.NPART), "part_mask": (E, R, P),
            "messages": (E, R, L, EK.NMSG), "action_mask": (E, R, self.n_actions), "robot_mask": (E, R), "target": (E, R),
        }
        self._obs = {k: np.zeros(v, dtype=np.float32) for k, v in self.obs_shapes.items()}
        for k in ("part_mask", "action_mask", "robot_mask"):
            self._obs[k] = np.zeros(self.obs_shapes[k], dtype=np.bool_)
        self._obs["target"] = np.zeros(self.obs_shapes["target"], dtype=np.int64)
        self._decide = np.zeros((E, R), dtype=np.bool_)
        self._nknown = np.zeros((E, R), dtype=np.int64)
        self._newk = np.zeros((E, R), dtype=np.bool_)
        self._freed = np.zeros((E, R), dtype=np.bool_)
        self._was = np.zeros((E, R), dtype=np.int64)
        self._msgs = np.zeros((E, R, L, EK.NMSG), dtype=np.float32)
        self._reward = np.zeros(E)
        self._done = np.zeros(E, dtype=np.bool_)
        self._completed = np.zeros(E, dtype=np.bool_)
        self._t = np.zeros(E, dtype=np.int64)
        self._ran = np.zeros(E, dtype=np.int64)
        self._invalid = np.zeros(E, dtype=np.int64)
        self._fresh = np.zeros(E, dtype=np.bool_)
        # the batch's buffers as the records the compiled step takes (they hold these arrays, which are never rebound)
        o = self._obs
        self._scratch = alloc_env_scratch(self._fresh, self._decide, self._nknown, self._newk, self._freed, self._was, self._msgs)
        self._obs_rec = alloc_env_obs(o["robot"], o["parts"], o["part_mask"], o["messages"], o["action_mask"], o["robot_mask"],
                                      o["target"])
        self._out = alloc_env_out(self._reward, self._done, self._completed, self._t, self._ran, self._invalid)
        self._episode = np.arange(E, dtype=np.int64)
        need = max(int(K.work_size(self.packed.sf, self.packed.si, s)) for s in range(len(scenarios)))
        self._work = np.zeros((E, need), dtype=np.int32)
        self._missions = None
        self._chunks: list[tuple[int, int]] | None = None
        self._pool: ThreadPoolExecutor | None = None
        self._penalty = np.array([s.limits.penalty for s in scenarios], dtype=np.int64)
        self._seed = 0

    # -- episodes -------------------------------------------------------------------------------

    def _scen(self, episodes: np.ndarray) -> np.ndarray:
        return (episodes % len(self.scenarios)).astype(np.int64)

    def reset(self, seed: int | None = None, episode: int | None = None, episodes: Sequence[int] | np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Start a mission in every environment: episodes ``episode`` .. ``episode + num_envs - 1``.

        With a seed, the episodes start at 0 (or ``episode``) under that seed; without one, under
        the last seed given (0 at first), at ``episode`` or else after the last episode begun: new
        missions, as Gymnasium's ``reset()`` without a seed goes on to new episodes. ``episodes``
        (int (num_envs,)) gives each environment its episode instead (several may play the same
        one: common random numbers for comparing policies); auto-reset then adds ``num_envs``.

        ``seed`` is a whole number in [0, 2**64), episodes whole numbers in [0, 2**63) (the engine's
        trials; a float such as 1.5 is refused, never truncated). Episode numbers never wrap: a
        start, or an auto-reset, that would pass 2**63 - 1 is refused with a ValueError (a run from
        episode 0 reaches it after 9.2e18 episodes).

        Returns:
            The observations (a dict of arrays; see the module's docstring). They are the
            environment's own buffers, overwritten by the next step: copy what you keep.
        """
        E = self.num_envs
        if seed is not None:
            seed = _whole("seed", seed, 0, 2**64 - 1)
        if episodes is not None:
            if episode is not None:
                raise ValueError("give episode or episodes, not both")
            eps = np.asarray(episodes)
            if eps.shape != (E,) or not np.issubdtype(eps.dtype, np.integer) or (eps < 0).any() \
                    or (eps.size and int(eps.max()) > MAX_EPISODE):
                raise ValueError(f"episodes must be {E} integers from 0 to 2**63 - 1 (one per environment), got {eps.dtype} {eps.shape}")
            episode_arr = eps.astype(np.int64)
        else:
            if episode is not None:
                base = _whole("episode", episode, 0, MAX_EPISODE - (E - 1))
            elif seed is not None or self._missions is None:
                base = 0
            else:
                base = int(self._episode.max()) + 1
                if base > MAX_EPISODE - (E - 1):
                    raise ValueError("the next episodes would pass 2**63 - 1 (the engine's largest trial); reset(episode=...) lower")
            episode_arr = base + np.arange(E, dtype=np.int64)
        if seed is not None:
            self._seed = int(_seed(seed))
        self._episode = episode_arr
        p = self.packed
        self._missions = EK.new_missions(self._scen(self._episode), self._episode, self.weights, np.uint64(self._seed), self._conf,
                                         self._alloc, registry.policies()[self._alloc].flags, K.suite_record(p), K.NCOUNT, self._work)
        self._fresh[:] = True
        self._run(np.zeros((self.num_envs, self.max_robots), dtype=np.int64), None)
        return self._obs

    def _run(self, alloc: np.ndarray, wts: np.ndarray | None) -> None:
        if wts is None:
            wts = np.zeros((self.num_envs, 1, 7))
        E = self.num_envs
        # the settings as a record made per call (a user may change them between steps)
        cfg = alloc_env_config(0 if self.mode == "allocation" else 1, bool(self.per_robot), int(self.decision_interval),
                               int(self.max_skip), float(self.delivery_bonus))
        args = (self._missions, cfg, alloc, wts, self._scratch, self._obs_rec, self._out)
        if self._chunks is None:
            import numba

            threads = min(self.threads or numba.get_num_threads(), E)
            size = max(1, -(-E // (4 * threads))) if threads > 1 else E
            self._chunks = [(lo, min(E, lo + size)) for lo in range(0, E, size)]
            if threads > 1 and len(self._chunks) > 1:
                self._pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="rescuebots-env")
        step = self._step
        if self._pool is None:
            for lo, hi in self._chunks:
                step(lo, hi, *args)
            return
        for f in [self._pool.submit(step, lo, hi, *args) for lo, hi in self._chunks]:
            f.result()

    def close(self) -> None:
        """Stop the batch's threads (a later step starts them again)."""
        if self._pool is not None:
            self._pool.shutdown()
        self._pool = None
        self._chunks = None

    def __del__(self) -> None:
        pool = getattr(self, "_pool", None)
        if pool is not None:
            pool.shutdown(wait=False)

    def step(self, actions: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """One step of every environment.

        Args:
            actions: allocation mode: int (num_envs, max_robots); weights mode: float (num_envs, 7),
                or (num_envs, max_robots, 7) with ``per_robot``.

        Returns:
            ``(obs, reward, terminated, truncated, info)``: reward float64 (E,), terminated bool (E,)
            (the mission ended: every part delivered, or the step limit with its penalty, part of
            the paper's task, so never a truncation), truncated bool (E,) (always False), and info
            with int64 (E,) arrays ``t`` (the mission's step), ``steps`` (engine steps this call),
            ``invalid`` (illegal actions ignored), ``episode`` (the episode played), ``scenario``
            (its index), and for ended missions ``completed`` (bool) and ``score`` (the paper's).
        """
        if self._missions is None:
            raise RuntimeError("call reset() before step()")
        E, R = self.num_envs, self.max_robots
        if self.mode == "allocation":
            a = np.asarray(actions)
            if a.shape != (E, R) or not np.issubdtype(a.dtype, np.integer):
                raise ValueError(f"allocation actions must be integers shaped (num_envs, max_robots) = {(E, R)}, got {a.dtype} {a.shape}")
            alloc, wts = np.ascontiguousarray(a, dtype=np.int64), None
        else:
            w = np.asarray(actions, dtype=np.float64)
            want = (E, R, 7) if self.per_robot else (E, 7)
            if w.shape != want or not np.all(np.isfinite(w)):
                raise ValueError(f"weights actions must be finite floats shaped {want}, got {w.shape}")
            alloc = np.zeros((E, R), dtype=np.int64)
            wts = np.ascontiguousarray(w if self.per_robot else w[:, None, :])
        if self.autoreset and self._done.any():  # the missions that ended last step start their next
            ended = self._done.copy()
            if int(self._episode[ended].max()) > MAX_EPISODE - E:  # (never in a run begun below 2**62: 4.6e18 episodes)
                raise ValueError("an ended environment's next episode would pass 2**63 - 1 (the engine's largest trial); "
                                 "reset(episode=...) lower")
            self._episode[ended] += E
            p = self.packed
            EK.renew(self._missions, ended, self._scen(self._episode), self._episode, self.weights, np.uint64(self._seed),
                     self._conf, self._alloc, registry.policies()[self._alloc].flags, K.suite_record(p), K.NCOUNT, self._work)
            self._fresh[ended] = True
        self._run(alloc, wts)  # (an ended environment not renewed runs nothing: reward 0, terminated again)
        info = self._info()
        return self._obs, self._reward, self._done, np.zeros(E, dtype=np.bool_), info

    def _info(self) -> dict[str, np.ndarray]:
        scen = self._scen(self._episode)
        pen = self._penalty[scen]
        score = np.where(self._completed, self._t, pen)
        return {"t": self._t.copy(), "steps": self._ran.copy(), "invalid": self._invalid.copy(), "episode": self._episode.copy(),
                "scenario": scen, "completed": self._completed.copy(), "score": np.where(self._done, score, -1)}

    # -- inspection -----------------------------------------------------------------------------

    def mission(self, e: int):
        """Environment ``e``'s mission state (:class:`rescuebots.engine.state.Mission`; its arrays are live)."""
        return self._missions[e]

    def result(self, e: int) -> MissionResult:
        """Environment ``e``'s mission so far as a :class:`~rescuebots.engine.api.MissionResult` (as ``run_mission`` gives it)."""
        g = int(self._episode[e])
        s = self.scenarios[g % len(self.scenarios)]
        t, ndone, deliv, st_time, count, *_ = outputs(self._missions[e])
        return mission_result(s, int(t), int(ndone) == len(s.parts), deliv, st_time, count, None, seed=self._seed, trial=g,
                              conflicts=self.conflicts, weights=as_mapping(self.weights), allocator=self.allocator)

    def expert_actions(self) -> np.ndarray:
        """What each robot does now, as an action (int64 (E, Rmax)): its task's part, or ``SEARCH``.

        Under ``allocator="immune"`` it is the immune method's own choice: given back as the
        actions, it changes nothing (the mission is the immune policy's, exactly)."""
        tgt = self._obs["target"]
        return np.where(tgt >= 0, FIRST_PART + tgt, SEARCH).astype(np.int64)

    @property
    def robots_per_env(self) -> np.ndarray:
        """Each environment's team size now (int64 (E,))."""
        return np.array([len(self.scenarios[g % len(self.scenarios)].robots) for g in self._episode], dtype=np.int64)



def random_actions(obs: dict[str, np.ndarray], rng: np.random.Generator) -> np.ndarray:
    """A legal allocation action for every robot, uniformly among its ``action_mask`` (int64 (E, Rmax))."""
    mask = obs["action_mask"]
    u = rng.random(mask.shape)
    return np.argmax(np.where(mask, u, -1.0), axis=-1).astype(np.int64)
