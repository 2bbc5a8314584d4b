"""A determinism checker for the learning environment (our own; it does not rely on PettingZoo's seed test).

    from rescuebots.env.check import check_determinism
    check_determinism(lambda: BatchedRescueEnv(suite, num_envs=8), seed=0, steps=300)

Two environments from ``make_env`` are reset with one seed and given the same actions (drawn
from the same generator among the legal ones, or from a policy); every array of every step, the
observations, rewards, terminations and infos, must be equal: the whole trajectories, to their
ends, across auto-resets. It returns the trajectory's digest, so that runs in other processes,
thread counts or batch compositions can be compared too.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Sequence

import numpy as np

from rescuebots.engine.check import CheckResult
from rescuebots.env.core import BatchedRescueEnv, random_actions


def _digest_step(h: "hashlib._Hash", arrays: dict[str, np.ndarray]) -> None:
    for k in sorted(arrays):
        a = np.ascontiguousarray(arrays[k])
        h.update(k.encode())
        h.update(str(a.dtype).encode())
        h.update(a.tobytes())


def trajectory(env: BatchedRescueEnv, seed: int, steps: int,
               policy: Callable[[dict[str, np.ndarray], np.random.Generator], np.ndarray] | None = None) -> list[str]:
    """Each step's digest (hex) of ``steps`` steps of ``env`` from ``reset(seed)``, the first the reset's.

    Args:
        policy: ``policy(obs, rng) -> actions``; by default a legal action uniformly at random
            (allocation mode) or uniform weights in [-1, 1] (weights mode), from a generator
            seeded with ``seed``.
    """
    rng = np.random.default_rng(seed)
    obs = env.reset(seed=seed)
    h = hashlib.sha256()
    _digest_step(h, obs)
    out = [h.hexdigest()]
    for _ in range(steps):
        if policy is not None:
            act = policy(obs, rng)
        elif env.mode == "allocation":
            act = random_actions(obs, rng)
        else:
            shape = (env.num_envs, env.max_robots, 7) if env.per_robot else (env.num_envs, 7)
            act = rng.uniform(-1.0, 1.0, shape)
        obs, rew, term, trunc, info = env.step(act)
        h = hashlib.sha256()
        _digest_step(h, obs)
        _digest_step(h, {"reward": rew, "terminated": term, "truncated": trunc})
        _digest_step(h, info)
        out.append(h.hexdigest())
    return out


def check_determinism(make_env: Callable[[], BatchedRescueEnv], seed: int = 0, steps: int = 200,
                      policy: Callable[[dict[str, np.ndarray], np.random.Generator], np.ndarray] | None = None) -> str:
    """Raise AssertionError at the first step where two runs of one seed differ; else the trajectory's digest.

    Args:
        make_env: Builds a fresh environment (called twice).
        seed: The seed of both resets and of the actions' generator.
        steps: Batch steps compared (each one whole, every array).
        policy: As for :func:`trajectory`.
    """
    a = trajectory(make_env(), seed, steps, policy)
    b = trajectory(make_env(), seed, steps, policy)
    for k, (x, y) in enumerate(zip(a, b)):
        if x != y:
            raise AssertionError(f"not deterministic: the runs differ at step {k} of {steps} (seed {seed})")
    return hashlib.sha256("".join(a).encode()).hexdigest()


def env_checks(names: Sequence[str], weights: Sequence[float], seed: int = 0, steps: int = 200,
               regime: str = "extended") -> list[CheckResult]:
    """The environment's part of ``rescuebots check --env``, for each scenario (a name or a file) in ``regime``:

    - two runs of one seed with the same (random, legal) actions give the same whole trajectory;
    - one thread gives the trajectory of all threads;
    - the immune method's own choice given back as the actions, in a batch of three, gives each
      environment exactly ``run_mission``'s mission (the whole result: steps, deliveries, time per
      state, counters).
    """
    import json

    from rescuebots.engine.api import run_mission
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.scenarios.regimes import get_regime

    out: list[CheckResult] = []
    w = np.asarray(weights, dtype=np.float64)
    for name in names:
        s = get_regime(regime).apply(load_named_scenario(name))

        def add(check_name: str, got: str, expect: str, name: str = name) -> None:
            out.append(CheckResult(name, check_name, got == expect, got[:16] if got == expect else f"{got[:60]} != {expect[:16]}"))

        def run(threads: int | None, s=s) -> str:
            return hashlib.sha256("".join(trajectory(BatchedRescueEnv([s], num_envs=4, threads=threads), seed, steps)).encode()).hexdigest()

        ref = run(None)
        add("environment: repeat", run(None), ref)
        add("environment: one thread vs all", run(1), ref)
        env = BatchedRescueEnv([s], num_envs=3, allocator="immune", weights=w, autoreset=False)
        env.reset(seed=seed)
        while not env.step(env.expert_actions())[2].all():
            pass
        for e in range(3):
            got = hashlib.sha256(json.dumps(env.result(e).to_dict(), sort_keys=True).encode()).hexdigest()
            want = hashlib.sha256(json.dumps(run_mission(s, w, seed=seed, trial=e).to_dict(), sort_keys=True).encode()).hexdigest()
            add(f"environment: immune choice, trial {e}", got, want)
    return out
