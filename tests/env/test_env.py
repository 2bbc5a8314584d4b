"""The learning environment (rescuebots.env): the batched core, its two faces, determinism, and
the policies that must reproduce the engine's own missions."""

from __future__ import annotations

import subprocess
import sys
import warnings

import numpy as np
import pytest

from rescuebots.engine.api import run_mission
from rescuebots.env import FIRST_PART, KEEP, SEARCH, BatchedRescueEnv
from rescuebots.env.check import check_determinism, trajectory
from rescuebots.env.core import random_actions
from rescuebots.env.kernel import PF_DIST, RF_DECIDE
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite

SMOKE = load_suite("smoke").scenarios
FOUR = [s for s in SMOKE if len(s.robots) == 4]
W = load_weights("intuitive")


def nearest_part(obs: dict[str, np.ndarray], rng: np.random.Generator | None = None) -> np.ndarray:
    """A deterministic policy of the observation alone: each deciding robot goes for the nearest legal part."""
    mask = obs["action_mask"][:, :, FIRST_PART:]
    dist = np.where(mask, obs["parts"][..., PF_DIST], np.inf)
    best = np.argmin(dist, axis=-1)
    return np.where(np.isfinite(dist.min(axis=-1)), FIRST_PART + best, KEEP).astype(np.int64)


def play(env: BatchedRescueEnv, policy, seed: int, episodes: int, max_steps: int = 100_000) -> dict[int, tuple[int, bool, float]]:
    """Run until ``episodes`` episodes ended: {episode: (score, completed, return)}."""
    obs = env.reset(seed=seed)
    ret = np.zeros(env.num_envs)
    out: dict[int, tuple[int, bool, float]] = {}
    for _ in range(max_steps):
        obs, rew, term, trunc, info = env.step(policy(obs))
        assert not trunc.any()
        ret += rew
        for e in np.flatnonzero(term):
            out.setdefault(int(info["episode"][e]), (int(info["score"][e]), bool(info["completed"][e]), float(ret[e])))
            ret[e] = 0.0
        if len(out) >= episodes:
            return out
    raise AssertionError(f"only {len(out)} episodes ended in {max_steps} steps")


def test_the_immune_choice_reproduces_the_immune_mission_exactly():
    env = BatchedRescueEnv(SMOKE, num_envs=3, allocator="immune", weights=W)
    got = play(env, lambda obs: env.expert_actions(), seed=5, episodes=6)
    for g, (score, done, ret) in got.items():
        ref = run_mission(SMOKE[g % len(SMOKE)], W, seed=5, trial=g)
        assert (score, done) == (ref.score, ref.completed), g
        assert ret == -ref.score  # the return is minus the paper's score


def test_the_result_of_an_environment_is_run_missions_result():
    env = BatchedRescueEnv(SMOKE[:1], num_envs=2, allocator="immune", weights=W, autoreset=False)
    env.reset(seed=8)
    while True:
        _, _, term, _, _ = env.step(np.zeros((2, env.max_robots), dtype=np.int64))
        if term.all():
            break
    for e in range(2):
        a, b = env.result(e), run_mission(SMOKE[0], W, seed=8, trial=e)
        assert (a.steps, a.delivered, a.state_steps, a.counters) == (b.steps, b.delivered, b.state_steps, b.counters)


def test_the_regime_is_applied_to_the_scenarios_and_its_missions_are_run_missions_under_it():
    from rescuebots.scenarios.regimes import get_regime
    from tests.helpers import two_heavy_parts

    sc = two_heavy_parts(100, step_limit=1500)  # with patience the robots give up waiting; in the paper regime, a deadlock
    assert BatchedRescueEnv([sc]).regime == "extended" and BatchedRescueEnv([sc]).scenarios == [sc]
    env = BatchedRescueEnv([sc], num_envs=2, allocator="immune", weights=W, conflicts=False, autoreset=False, regime="paper")
    assert env.regime == "paper" and env.scenarios[0].protocol.wait_patience is None
    env.reset(seed=4)
    while True:
        _, _, term, _, _ = env.step(np.zeros((2, env.max_robots), dtype=np.int64))
        if term.all():
            break
    for e in range(2):
        a, b = env.result(e), run_mission(get_regime("paper").apply(sc), W, conflicts=False, seed=4, trial=e)
        assert a.failure == b.failure == "deadlock" and (a.steps, a.counters) == (b.steps, b.counters)


def test_constant_weights_actions_are_the_ga_setting():
    w = load_weights("paper-ga")
    for per_robot in (False, True):
        env = BatchedRescueEnv(SMOKE, num_envs=4, mode="weights", weights=W, per_robot=per_robot, decision_interval=17)
        shape = (4, env.max_robots, 7) if per_robot else (4, 7)
        act = np.broadcast_to(w, shape).copy()
        got = play(env, lambda obs: act, seed=2, episodes=4)
        for g, (score, done, _) in got.items():
            ref = run_mission(SMOKE[g % len(SMOKE)], w, seed=2, trial=g)
            assert (score, done) == (ref.score, ref.completed), (per_robot, g)


def test_weights_change_the_mission():
    env = BatchedRescueEnv(SMOKE, num_envs=4, mode="weights", weights=W, decision_interval=5)
    a = play(env, lambda obs: np.tile(W, (4, 1)), seed=2, episodes=4)
    rng = np.random.default_rng(0)
    b = play(env, lambda obs: rng.uniform(-1, 1, (4, 7)), seed=2, episodes=4)
    assert a != b


def test_a_policy_of_its_own_delivers_with_no_allocator_and_actions_are_masked():
    env = BatchedRescueEnv(SMOKE, num_envs=4)  # allocator "none": the actions decide everything
    assert env.allocator == "none"
    obs = env.reset(seed=1)
    seen_decision = False
    for _ in range(300):
        decide = obs["robot"][..., RF_DECIDE] > 0.5
        am = obs["action_mask"]
        assert am[..., KEEP].all()
        # a robot not at a decision point may only keep; one at it may search or go for some part
        assert not am[~decide][:, SEARCH:].any()
        assert am[decide][:, SEARCH].all() and am[decide][:, FIRST_PART:].any(axis=-1).all()
        # a legal part is known and not delivered
        assert not (am[..., FIRST_PART:] & ~obs["part_mask"]).any()
        seen_decision |= bool(decide.any())
        obs, rew, term, trunc, info = env.step(nearest_part(obs))
        assert (info["invalid"] == 0).all()
    assert seen_decision
    got = play(env, nearest_part, seed=1, episodes=8)
    assert sum(done for _, done, _ in got.values()) >= 6  # the nearest-part rule finishes most smoke missions
    idle = play(BatchedRescueEnv(SMOKE, num_envs=4), lambda obs: np.zeros((4, 4), dtype=np.int64), seed=1, episodes=4)
    assert not any(done for _, done, _ in idle.values())  # nobody sent: nothing delivered


def test_illegal_actions_are_ignored_and_counted():
    env = BatchedRescueEnv(SMOKE, num_envs=2)
    obs = env.reset(seed=3)
    for _ in range(200):
        decide = obs["robot"][..., RF_DECIDE] > 0.5
        if decide.any():
            break
        obs, *_ = env.step(np.zeros((2, env.max_robots), dtype=np.int64))
    assert decide.any()
    bad = np.where(obs["action_mask"][..., FIRST_PART:], -1, np.arange(env.max_parts)).max(axis=-1)
    act = np.where(decide & (bad >= 0), FIRST_PART + bad, KEEP).astype(np.int64)
    _, _, _, _, info = env.step(act)
    assert info["invalid"].sum() == int((decide & (bad >= 0)).sum()) > 0


def test_shaped_rewards_add_the_bonus_per_delivery():
    plain = play(BatchedRescueEnv(SMOKE, num_envs=4, allocator="immune", weights=W), lambda o: np.zeros((4, 4), np.int64), 4, 4)
    env = BatchedRescueEnv(SMOKE, num_envs=4, allocator="immune", weights=W, reward="shaped", delivery_bonus=10.0)
    shaped = play(env, lambda o: np.zeros((4, 4), np.int64), 4, 4)
    for g, (score, done, ret) in plain.items():
        s2, d2, r2 = shaped[g]
        assert (s2, d2) == (score, done)
        assert r2 == ret + 10.0 * len(SMOKE[g % 4].parts) if done else r2 >= ret


def test_determinism_whole_trajectories_and_independence_of_batch_and_threads():
    for kw in ({}, {"allocator": "immune"}, {"mode": "weights", "per_robot": True}):
        d1 = check_determinism(lambda kw=kw: BatchedRescueEnv(SMOKE, num_envs=5, **kw), seed=11, steps=250)
        d2 = check_determinism(lambda kw=kw: BatchedRescueEnv(SMOKE, num_envs=5, threads=1, **kw), seed=11, steps=250)
        assert d1 == d2, kw
    # a different seed is a different trajectory (the check can fail)
    a = trajectory(BatchedRescueEnv(SMOKE, num_envs=5), 11, 50)
    b = trajectory(BatchedRescueEnv(SMOKE, num_envs=5), 12, 50)
    assert a != b
    # an episode's outcome under a policy of its own observations does not depend on the batch
    x = play(BatchedRescueEnv(SMOKE, num_envs=3, threads=1), nearest_part, seed=6, episodes=9)
    y = play(BatchedRescueEnv(SMOKE, num_envs=7), nearest_part, seed=6, episodes=14)
    for g in set(x) & set(y):
        assert x[g] == y[g], g
    assert len(set(x) & set(y)) >= 7


def test_reset_without_a_seed_goes_on_to_new_episodes_and_with_one_starts_again():
    env = BatchedRescueEnv(SMOKE, num_envs=2)
    env.reset(seed=4)
    assert env._info()["episode"].tolist() == [0, 1]
    env.reset()
    assert env._info()["episode"].tolist() == [2, 3]
    env.reset(seed=4)
    assert env._info()["episode"].tolist() == [0, 1]


def test_an_ended_environment_without_autoreset_stays_ended():
    env = BatchedRescueEnv(SMOKE[:1], num_envs=1, allocator="immune", weights=W, autoreset=False)
    env.reset(seed=0)
    while not env.step(np.zeros((1, 3), np.int64))[2][0]:
        pass
    _, rew, term, _, info = env.step(np.zeros((1, 3), np.int64))
    assert term[0] and rew[0] == 0.0 and info["steps"][0] == 0


@pytest.mark.parametrize("bad, msg", [
    ({"mode": "fly"}, "unknown mode"),
    ({"reward": "dense"}, "unknown reward"),
    ({"mode": "weights", "allocator": "greedy"}, "weights mode"),
    ({"allocator": "psychic"}, "unknown allocator"),
    ({"num_envs": 0}, "num_envs"),
    ({"regime": "papr"}, "unknown regime 'papr': choose one of paper, extended"),
])
def test_bad_options_are_refused_in_one_line(bad, msg):
    with pytest.raises(ValueError, match=msg):
        BatchedRescueEnv(SMOKE, **bad)


def test_bad_actions_are_refused_in_one_line():
    env = BatchedRescueEnv(SMOKE, num_envs=2)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros((2, 4), np.int64))
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shaped \(num_envs, max_robots\)"):
        env.step(np.zeros((3, 4), np.int64))
    with pytest.raises(ValueError, match="integers"):
        env.step(np.zeros((2, 4)))
    wenv = BatchedRescueEnv(SMOKE, num_envs=2, mode="weights")
    wenv.reset(seed=0)
    with pytest.raises(ValueError, match="finite"):
        wenv.step(np.full((2, 7), np.nan))


@pytest.mark.parametrize("bad, msg", [
    ({"num_envs": 2.7}, "num_envs must be a whole number from 1"),
    ({"num_envs": True}, "num_envs must be a whole number"),
    ({"num_envs": 10**7}, "num_envs must be a whole number from 1 to 1,000,000"),
    ({"decision_interval": 1.5}, "decision_interval must be a whole number"),
    ({"max_skip": -1}, "max_skip must be a whole number from 0"),
    ({"messages": 0}, "messages must be a whole number from 1"),
    ({"threads": 0}, "threads must be a whole number from 1"),
    ({"reward": "shaped", "delivery_bonus": float("nan")}, "delivery_bonus must be a finite number >= 0"),
    ({"reward": "shaped", "delivery_bonus": float("inf")}, "delivery_bonus must be a finite number"),
    ({"reward": "shaped", "delivery_bonus": -5.0}, "delivery_bonus must be a finite number >= 0"),
    ({"delivery_bonus": "10"}, "delivery_bonus must be a finite number"),
    ({"conflicts": "no"}, "conflicts must be True or False"),
    ({"per_robot": None}, "per_robot must be True or False"),
    ({"autoreset": 1}, "autoreset must be True or False"),
    ({"weights": [1e308] + [0.0] * 6}, r"weights must lie in \[-1000, 1000\]"),
    ({"weights": [float("nan")] * 7}, "weights must be finite"),
    ({"allocator": 3}, "allocator must be a policy's name"),
    ({"mode": ["allocation"]}, "unknown mode"),
])
def test_every_option_is_checked_for_type_finiteness_and_range(bad, msg):
    with pytest.raises(ValueError, match=msg) as e:
        BatchedRescueEnv(SMOKE, **bad)
    assert "\n" not in str(e.value)


def test_the_scenarios_must_be_scenarios():
    with pytest.raises(ValueError, match=r"scenarios\[1\] must be a Scenario"):
        BatchedRescueEnv([SMOKE[0], {"name": "x"}])
    with pytest.raises(ValueError, match="scenarios must be a list of Scenario objects"):
        BatchedRescueEnv(SMOKE[0])


@pytest.mark.parametrize("kw, msg", [
    ({"seed": 1.5}, "seed must be a whole number"),
    ({"seed": -1}, "seed must be a whole number from 0"),
    ({"seed": 2**64}, "seed must be a whole number"),
    ({"seed": "3"}, "seed must be a whole number"),
    ({"episode": 1.5}, "episode must be a whole number"),
    ({"episode": -1}, "episode must be a whole number from 0"),
    ({"episode": 2**63 - 1}, "episode must be a whole number from 0 to 9,223,372,036,854,775,806"),  # two envs: 2**63 - 1 is the last
    ({"episodes": np.array([2**63, 0], dtype=np.uint64)}, "episodes must be 2 integers from 0 to 2\\*\\*63 - 1"),
    ({"episodes": [0.5, 1.0]}, "episodes must be 2 integers"),
    ({"episodes": [0, 1], "episode": 3}, "episode or episodes, not both"),
])
def test_every_reset_argument_is_checked_and_a_refused_reset_changes_nothing(kw, msg):
    env = BatchedRescueEnv(SMOKE, num_envs=2)
    env.reset(seed=3, episode=10)
    with pytest.raises(ValueError, match=msg):
        env.reset(**kw)
    assert env._seed == 3 and env._info()["episode"].tolist() == [10, 11]


def test_episode_numbers_never_wrap_to_negative():
    """Episodes are int64 (the engine's trials): from 0 a run would need 9.2e18 of them to reach the
    bound; started next to it, the last episodes play and the auto-reset past it is refused."""
    from rescuebots.model.io import scenario_from_data, to_data

    short = scenario_from_data(to_data(SMOKE[0]) | {"name": SMOKE[0].name, "limits": {"step_limit": 3, "penalty": 3}}, "short")
    env = BatchedRescueEnv([short], num_envs=2)
    top = 2**63 - 1
    env.reset(seed=0, episode=top - 1)
    assert env._info()["episode"].tolist() == [top - 1, top]
    with pytest.raises(ValueError, match="would pass 2\\*\\*63 - 1"):
        for _ in range(10):
            _, _, term, _, info = env.step(np.zeros((2, env.max_robots), np.int64))
            assert (info["episode"] >= 0).all()
    assert env._info()["episode"].tolist() == [top - 1, top]  # refused before any episode moved on
    with pytest.raises(ValueError, match="would pass 2\\*\\*63 - 1"):
        env.reset()  # the next episodes would be 2**63 and on
    env.reset(episode=top - 1)
    assert env.result(1).trial == top  # the last trial the engine takes, played in full


def test_the_core_imports_without_the_rl_extra():
    code = ("import sys; sys.modules['gymnasium'] = None; sys.modules['pettingzoo'] = None\n"
            "from rescuebots.env import BatchedRescueEnv\n"
            "try:\n    from rescuebots.env import RescueParallelEnv\nexcept ImportError:\n    print('faces need the extra')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "faces need the extra"


# -- the PettingZoo face ----------------------------------------------------------------------------

pettingzoo = pytest.importorskip("pettingzoo", reason="the rl extra (pettingzoo) is not installed")


def test_parallel_api_test_passes_in_both_modes():
    from pettingzoo.test import parallel_api_test

    from rescuebots.env.parallel import RescueParallelEnv

    for kw in ({}, {"allocator": "immune"}, {"mode": "weights"}):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            parallel_api_test(RescueParallelEnv(FOUR, **kw), num_cycles=3000)  # teams of four: every agent ends
        assert not caught, [str(w.message) for w in caught]
        with pytest.warns(UserWarning, match="No agents present but not all possible_agents"):
            # teams of three and four: a team of three never has the fourth agent, and the test says so
            parallel_api_test(RescueParallelEnv(SMOKE, **kw), num_cycles=3000)


def _play_parallel(env, policy, seed: int, options: dict | None = None):
    obs, infos = env.reset(seed=seed, options=options)
    total = 0.0
    while env.agents:
        obs, rew, term, trunc, infos = env.step({a: policy(a, obs[a], infos[a]) for a in env.agents})
        total += next(iter(rew.values()))
    return infos, total


def test_the_parallel_face_reproduces_the_immune_mission_and_runs_a_random_policy():
    from rescuebots.env.parallel import RescueParallelEnv

    env = RescueParallelEnv(SMOKE, allocator="immune", weights=W)

    def immune(agent, o, info):  # the immune method's own choice: what the robot is doing
        return FIRST_PART + info["target"] if info["target"] >= 0 else SEARCH

    for episode in range(4):
        infos, total = _play_parallel(env, immune, seed=3, options={"episode": episode})
        last = next(iter(infos.values()))
        ref = run_mission(SMOKE[episode % 4], W, seed=3, trial=episode)
        assert (last["score"], last["completed"], total) == (ref.score, ref.completed, -ref.score)
    rng = np.random.default_rng(0)
    rand = RescueParallelEnv(SMOKE)
    infos, total = _play_parallel(rand, lambda a, o, i: int(rng.choice(np.flatnonzero(o["action_mask"]))), seed=1)
    assert total == -next(iter(infos.values()))["score"]


def test_a_failed_robot_leaves_the_agents_and_the_others_go_on():
    from rescuebots.env.parallel import RescueParallelEnv

    s = SMOKE[2]
    s = s.model_copy(update={"faults": s.faults.model_copy(update={"count": 1, "window": [5, 40], "duration": None})})
    env = RescueParallelEnv([s], allocator="immune", weights=W)
    env.reset(seed=0)
    gone = None
    while env.agents:
        live = list(env.agents)
        obs, rew, term, trunc, infos = env.step({a: KEEP for a in live})
        assert set(obs) == set(live)
        failed = [a for a in live if term[a] and env.agents]
        if failed:
            gone = failed
            assert len(failed) == 1 and failed[0] not in env.agents and len(env.agents) == len(live) - 1
    assert gone is not None


# -- the Gymnasium face -----------------------------------------------------------------------------


def test_the_vector_face_keeps_its_spaces_and_reproduces_the_immune_missions():
    pytest.importorskip("gymnasium", reason="the rl extra (gymnasium) is not installed")
    from gymnasium.vector import AutoresetMode

    from rescuebots.env.vector import RescueVectorEnv

    envs = RescueVectorEnv(SMOKE, num_envs=4, allocator="immune", weights=W)
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    obs, _ = envs.reset(seed=9)
    assert envs.observation_space.contains(obs)
    ended: dict[int, int] = {}
    ret = np.zeros(4)
    while len(ended) < 6:
        obs, rew, term, trunc, info = envs.step(envs.core.expert_actions())
        assert envs.observation_space.contains(obs)
        ret += rew
        for e in np.flatnonzero(term):
            ended.setdefault(int(info["episode"][e]), int(-ret[e]))
            ret[e] = 0
    for g, score in ended.items():
        assert score == run_mission(SMOKE[g % 4], W, seed=9, trial=g).score
    envs.action_space.seed(0)
    for _ in range(50):  # a random policy of the batch's own space
        obs, rew, term, trunc, info = envs.step(envs.action_space.sample())
        assert envs.observation_space.contains(obs) and (rew <= 0).all()
    rng = np.random.default_rng(1)
    for _ in range(50):
        envs.step(random_actions(obs, rng))
    w = RescueVectorEnv(SMOKE, num_envs=2, mode="weights")
    w.reset(seed=0)
    w.action_space.seed(0)
    obs, *_ = w.step(w.action_space.sample())
    assert w.observation_space.contains(obs)


def test_the_faces_pass_the_episode_option_to_the_core_unchanged():
    pytest.importorskip("gymnasium", reason="the rl extra (gymnasium) is not installed")
    from rescuebots.env.parallel import RescueParallelEnv
    from rescuebots.env.vector import RescueVectorEnv

    for env in (RescueParallelEnv(SMOKE), RescueVectorEnv(SMOKE, num_envs=2)):
        with pytest.raises(ValueError, match="episode must be a whole number"):
            env.reset(seed=0, options={"episode": 1.5})  # refused, not truncated to 1
        with pytest.raises(ValueError, match="seed must be a whole number"):
            env.reset(seed=2.5)


def test_the_checkers_environment_rows_pass():
    from rescuebots.env.check import env_checks

    rows = env_checks(["smoke-01"], W, seed=4, steps=80)
    assert [r.check for r in rows] == ["environment: repeat", "environment: one thread vs all"] + [
        f"environment: immune choice, trial {e}" for e in range(3)]
    assert all(r.passed for r in rows), rows
