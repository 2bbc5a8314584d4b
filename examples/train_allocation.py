"""Train a small allocation policy with numpy alone, and compare it with the immune method and the greedy policy.

    pip install . && python examples/train_allocation.py            # a few minutes on two cores

The policy is linear: a robot at a decision point scores each part it may go for by a weighted
sum of what it observes of that part (distance, weight, priority, robots already committed, ...)
and takes the best, or keeps what it does when no part scores above zero (leaving a task it has
costs a learned margin). Nothing else decides: the environment runs with ``allocator="none"``, so
the robots search until the policy sends them; the engine moves them, pushes the parts, and
makes the help calls.

Its 13 parameters start at random and are tuned by evolution strategies (antithetic Gaussian
perturbations, ranked fitness; Salimans et al. 2017): each iteration scores every perturbed policy on the same missions
(common random numbers: one seed, the same episodes), all in one batch of the compiled
environment, and the current policy on fixed validation missions (its line in the output). The fitness is the paper's score (steps to deliver everything, or the penalty).
At the end the trained policy, the immune method (two weight sets) and the greedy policy play
the same held-out missions, and the table compares them.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rescuebots.env import FIRST_PART, KEEP, SEARCH, BatchedRescueEnv
from rescuebots.env.kernel import (
    PF_ATTACHED,
    PF_COMMITTED,
    PF_DIST,
    PF_GOAL,
    PF_HEAVY,
    PF_MOVING,
    PF_PRIORITY,
    PF_WEIGHT,
    RF_CAPACITY,
    RF_STATE,
)
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_suite

FEATURES = ("bias", "distance", "weight", "priority", "committed", "attached share", "moving", "heavy", "goal distance",
            "busy", "heavy and helped", "weight over capacity")
D = len(FEATURES) + 1  # and the margin a busy robot needs to leave its task


def part_features(obs: dict[str, np.ndarray]) -> np.ndarray:
    """float64 (E, R, P, len(FEATURES)): what each robot sees of each part, as the policy weighs it."""
    p = obs["parts"].astype(np.float64)
    busy = 1.0 - obs["robot"][:, :, RF_STATE].astype(np.float64)  # not searching
    cap = np.maximum(obs["robot"][:, :, RF_CAPACITY].astype(np.float64), 1e-9)
    w = p[..., PF_WEIGHT]
    f = np.stack([
        np.ones_like(w), p[..., PF_DIST] * 10.0, w, p[..., PF_PRIORITY], p[..., PF_COMMITTED], p[..., PF_ATTACHED] / np.maximum(w, 1e-9),
        p[..., PF_MOVING], p[..., PF_HEAVY], p[..., PF_GOAL] * 10.0, np.broadcast_to(busy[:, :, None], w.shape),
        p[..., PF_HEAVY] * (p[..., PF_COMMITTED] > 0), w / cap[:, :, None],
    ], axis=-1)
    return f


def act(theta: np.ndarray, obs: dict[str, np.ndarray]) -> np.ndarray:
    """The linear policy's actions (int64 (E, R)) under parameters ``theta`` (E, D), one row per environment."""
    f = part_features(obs)
    score = np.einsum("erpk,ek->erp", f, theta[:, : D - 1])
    legal = obs["action_mask"][:, :, FIRST_PART:]
    score = np.where(legal, score, -np.inf)
    best = np.argmax(score, axis=-1)
    top = np.take_along_axis(score, best[..., None], axis=-1)[..., 0]
    busy = obs["target"] >= 0
    # a busy robot leaves its task for a part only by a margin (theta's last entry, which may be negative: then it leaves to search)
    margin = np.where(busy, theta[:, None, D - 1], 0.0)
    out = np.where(top > margin, FIRST_PART + best, KEEP)
    out = np.where(busy & (top <= margin) & (margin < 0) & legal.any(axis=-1), SEARCH, out)
    return out.astype(np.int64)


def play(env: BatchedRescueEnv, episodes: np.ndarray, seed: int, policy) -> tuple[np.ndarray, np.ndarray]:
    """Each environment plays its episode to its end: the paper's score and completion per environment ((E,), (E,))."""
    obs = env.reset(seed=seed, episodes=episodes)
    score = np.full(env.num_envs, -1, dtype=np.int64)
    done = np.zeros(env.num_envs, dtype=bool)
    while (score < 0).any():
        obs, _, term, _, info = env.step(policy(obs))
        new = term & (score < 0)
        score[new] = info["score"][new]
        done[new] = info["completed"][new]
    return score, done


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--iterations", type=int, default=60)
    ap.add_argument("--population", type=int, default=12, help="antithetic pairs per iteration")
    ap.add_argument("--episodes", type=int, default=48, help="missions each policy plays per iteration")
    ap.add_argument("--test-episodes", type=int, default=256)
    ap.add_argument("--sigma", type=float, default=0.5)
    ap.add_argument("--lr", type=float, default=0.3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--minutes", type=float, default=8.0, help="stop training after this long")
    args = ap.parse_args()

    t0 = time.time()
    suite = load_suite("smoke").scenarios
    rng = np.random.default_rng(args.seed)
    n_pol = 2 * args.population + 1  # the perturbed policies and the current one
    env = BatchedRescueEnv(suite, num_envs=n_pol * args.episodes, autoreset=False)
    theta = rng.normal(size=D)  # a random linear policy to start from
    print(f"training a linear allocation policy ({D} parameters) by evolution strategies on the smoke suite:")
    print(f"{n_pol} policies x {args.episodes} missions per iteration, one batch of {env.num_envs} environments")
    print("the current policy's score on the same validation missions at each iteration (the perturbed ones play others):")
    print(f"{'iteration':>9} {'mean score':>11} {'completed':>10} {'seconds':>8}")
    history = []
    validation = 2 * 10**9 + np.arange(args.episodes)
    for it in range(args.iterations):
        eps = rng.normal(size=(args.population, D))
        cands = np.concatenate([theta[None] + args.sigma * eps, theta[None] - args.sigma * eps, theta[None]])
        missions = rng.integers(0, 10**9, size=args.episodes)  # this iteration's missions, the same for every perturbed policy
        thetas = np.repeat(cands, args.episodes, axis=0)
        # the current policy plays fixed validation missions, so that its scores compare across iterations
        episodes = np.concatenate([np.tile(missions, n_pol - 1), validation])
        score, completed = play(env, episodes, seed=args.seed, policy=lambda o: act(thetas, o))
        per = score.reshape(n_pol, args.episodes).mean(axis=1)
        history.append(per[-1])
        done = completed.reshape(n_pol, args.episodes)[-1].mean()
        print(f"{it:>9} {per[-1]:>11.1f} {done:>9.0%} {time.time() - t0:>8.1f}", flush=True)
        # ranked fitness (lower score is better), antithetic pairs
        ranks = np.empty(2 * args.population)
        ranks[np.argsort(per[:-1])] = np.linspace(0.5, -0.5, 2 * args.population)
        grad = (ranks[: args.population] - ranks[args.population:]) @ eps / (2 * args.population * args.sigma)
        theta = theta + args.lr * grad
        if time.time() - t0 > 60 * args.minutes:
            print(f"stopping after {it + 1} iterations: the {args.minutes} minute budget is spent")
            break
    first, last = np.mean(history[:3]), np.mean(history[-3:])
    print(f"\nthe current policy's mean score: {first:.1f} over the first three iterations, {last:.1f} over the last three")
    print("learned parameters: " + ", ".join(f"{n} {v:+.2f}" for n, v in zip(FEATURES + ("leave margin",), theta)))

    # the held-out comparison: the same missions for every policy
    test = 10**9 + np.arange(args.test_episodes)
    rows = []
    tenv = BatchedRescueEnv(suite, num_envs=args.test_episodes, autoreset=False)
    rows.append(("learned linear policy (ES)", play(tenv, test, args.seed, lambda o: act(np.tile(theta, (args.test_episodes, 1)), o))))
    for name, alloc, w in (("immune, intuitive weights", "immune", "intuitive"), ("immune, paper-ga weights", "immune", "paper-ga"),
                           ("greedy", "greedy", "intuitive")):
        benv = BatchedRescueEnv(suite, num_envs=args.test_episodes, allocator=alloc, weights=load_weights(w), autoreset=False)
        rows.append((name, play(benv, test, args.seed, lambda o: np.zeros(o["target"].shape, dtype=np.int64))))
    print(f"\nheld-out missions: {args.test_episodes} (smoke suite, seed {args.seed}, episodes from {test[0]}), the same for each policy")
    print(f"{'policy':<28} {'mean score':>11} {'median':>8} {'completed':>10}")
    for name, (s, c) in rows:
        print(f"{name:<28} {s.mean():>11.1f} {np.median(s):>8.0f} {c.mean():>9.0%}")
    print(f"\n{time.time() - t0:.0f} s in all")


if __name__ == "__main__":
    main()
