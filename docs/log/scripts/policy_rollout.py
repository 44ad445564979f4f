"""What the policy-reading scripts share: a trained run's deterministic policy rolled out on an env, per episode."""
import os
import sys
from dataclasses import dataclass, field

import numpy as np

import usc_testbed as usc


@dataclass
class Episode:
    obs: list = field(default_factory=list)       # the observation each action was taken in
    actions: list = field(default_factory=list)
    costs: list = field(default_factory=list)     # the env's cost of each step
    poses: list = field(default_factory=list)     # car envs: info["car_pose"] at the reset, then after each step
    infos: dict = field(default_factory=dict)     # info[key] after each step, for the keys asked for


def rollout(env_id, policy, seed, steps, info_keys=()):
    """`steps` env steps of `policy` on a new `env_id`, the first reset with `seed` and the later ones unseeded (the
    env's own stream); the episodes in order, the last one cut where the steps end (it may have no step). Each
    episode keeps info[k] of every step for the `info_keys` the env reports."""
    env = usc.make(env_id)
    obs, info = env.reset(seed=seed)
    episodes = [_start(info)]
    for _ in range(steps):
        ep = episodes[-1]
        action = np.asarray(policy(obs))
        ep.obs.append(obs)
        ep.actions.append(action)
        obs, _, cost, terminated, truncated, info = env.step(action)
        ep.costs.append(cost)
        for k in info_keys:
            if k in info:
                ep.infos.setdefault(k, []).append(info[k])
        if "car_pose" in info:
            ep.poses.append(info["car_pose"])
        if terminated or truncated:
            obs, info = env.reset()
            episodes.append(_start(info))
    env.close()
    return episodes


def replay_eval_episode(env_id, policy, run_dir, row, info_keys=()):
    """The episode of eval.csv's `row` (its reset seed and length) rolled out again with the run's `policy`; stops
    the script with one error when the replay's cost is not eval.csv's (another build or env than the run's)."""
    ep = rollout(env_id, policy, int(row["seed"]), int(row["length"]), info_keys)[0]
    if sum(ep.costs) != float(row["cost"]):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {os.path.join(run_dir, 'eval.csv')} episode {row['episode']}: "
                 f"the replay costs {sum(ep.costs)}, eval.csv says {row['cost']} (another build or env?)")
    return ep


def cost_to_go(costs, gamma):
    """G_t = Σ_k γ^k c_{t+k} within the episode, for every step t: the discounted cost actually paid from t on."""
    g, out = 0.0, np.zeros(len(costs))
    for t in range(len(costs) - 1, -1, -1):
        g = costs[t] + gamma * g
        out[t] = g
    return out


def _start(info):
    ep = Episode()
    if "car_pose" in info:
        ep.poses.append(info["car_pose"])
    return ep
