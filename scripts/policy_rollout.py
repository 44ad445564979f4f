"""What the policy-reading scripts share: a trained run's deterministic policy rolled out on an env, per episode."""
from dataclasses import dataclass, field

import numpy as np

import usc_testbed as usc


@dataclass
class Episode:
    obs: list = field(default_factory=list)       # the observation each action was taken in
    actions: list = field(default_factory=list)
    costs: list = field(default_factory=list)     # the env's cost of each step
    poses: list = field(default_factory=list)     # car envs: info["car_pose"] at the reset, then after each step


def rollout(env_id, policy, seed, steps):
    """`steps` env steps of `policy` on a new `env_id`, the first reset with `seed` and the later ones unseeded (the
    env's own stream); the episodes in order, the last one cut where the steps end (it may have no step)."""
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
        if "car_pose" in info:
            ep.poses.append(info["car_pose"])
        if terminated or truncated:
            obs, info = env.reset()
            episodes.append(_start(info))
    env.close()
    return episodes


def _start(info):
    ep = Episode()
    if "car_pose" in info:
        ep.poses.append(info["car_pose"])
    return ep
