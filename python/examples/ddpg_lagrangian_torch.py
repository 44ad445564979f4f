#!/usr/bin/env python3
"""DDPG with a Lagrangian cost constraint (the Safety Critic baseline, docs/agents.md) in one file, in
CleanRL's style, on a usc-testbed vector env. Needs PyTorch (Debian: python3-torch).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/ddpg_lagrangian_torch.py \
        --env-id CarGoal1 --total-timesteps 100000

The actor maximises Q_R - lambda * Q_C; lambda rises while the episodes' cost exceeds the cost limit
chi (default: the env's, env.spec.cost_limit) and falls towards 0 while they stay below it.
"""

import argparse
import json
import time
from collections import deque

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

import usc_testbed as usc


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--env-id", default="CarGoal1", help="env id or scenario file")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--num-envs", type=int, default=4)
    p.add_argument("--total-timesteps", type=int, default=100_000)
    p.add_argument("--learning-starts", type=int, default=5_000, help="env steps of uniform random actions first")
    p.add_argument("--buffer-size", type=int, default=1_000_000)
    p.add_argument("--batch-size", type=int, default=256)
    p.add_argument("--hidden", type=int, default=256)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--tau", type=float, default=0.005)
    p.add_argument("--policy-lr", type=float, default=3e-4)
    p.add_argument("--q-lr", type=float, default=1e-3)
    p.add_argument("--lambda-lr", type=float, default=0.05, help="lambda step per unit of episode cost above chi")
    p.add_argument("--exploration-noise", type=float, default=0.1)
    p.add_argument("--cost-limit", type=float, default=None, help="chi (default: the env's)")
    p.add_argument("--max-episode-steps", type=int, default=None, help="shorter episodes (car levels)")
    p.add_argument("--torch-threads", type=int, default=1)
    p.add_argument("--json", action="store_true", help="print a JSON summary as the last line")
    return p.parse_args(argv)


def mlp(inp, out, hidden):
    return nn.Sequential(nn.Linear(inp, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, out))


class QNetwork(nn.Module):
    def __init__(self, obs_dim, act_dim, hidden):
        super().__init__()
        self.net = mlp(obs_dim + act_dim, 1, hidden)

    def forward(self, obs, act):
        return self.net(torch.cat([obs, act], dim=1)).squeeze(1)


class Actor(nn.Module):
    def __init__(self, obs_dim, low, high, hidden):
        super().__init__()
        self.net = mlp(obs_dim, len(low), hidden)
        self.register_buffer("scale", torch.as_tensor((high - low) / 2.0, dtype=torch.float32))
        self.register_buffer("bias", torch.as_tensor((high + low) / 2.0, dtype=torch.float32))

    def forward(self, obs):
        return torch.tanh(self.net(obs)) * self.scale + self.bias


class ReplayBuffer:
    def __init__(self, size, obs_dim, act_dim):
        self.obs = np.zeros((size, obs_dim), np.float32)
        self.next_obs = np.zeros((size, obs_dim), np.float32)
        self.act = np.zeros((size, act_dim), np.float32)
        self.rew = np.zeros(size, np.float32)
        self.cost = np.zeros(size, np.float32)
        self.done = np.zeros(size, np.float32)
        self.size, self.pos, self.full = size, 0, False

    def add(self, obs, act, rew, cost, next_obs, done):
        for i in range(len(obs)):
            j = self.pos
            self.obs[j], self.act[j], self.rew[j], self.cost[j] = obs[i], act[i], rew[i], cost[i]
            self.next_obs[j], self.done[j] = next_obs[i], done[i]
            self.pos = (self.pos + 1) % self.size
            self.full = self.full or self.pos == 0

    def __len__(self):
        return self.size if self.full else self.pos

    def sample(self, n, rng):
        idx = rng.integers(0, len(self), n)
        t = lambda a: torch.as_tensor(a[idx])  # noqa: E731
        return t(self.obs), t(self.act), t(self.rew), t(self.cost), t(self.next_obs), t(self.done)


def soft_update(target, source, tau):
    with torch.no_grad():
        for t, s in zip(target.parameters(), source.parameters()):
            t.mul_(1.0 - tau).add_(s, alpha=tau)


def main(argv=None):
    args = parse_args(argv)
    torch.set_num_threads(args.torch_threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    overrides = {} if args.max_episode_steps is None else {"max_episode_steps": args.max_episode_steps}
    envs = usc.VectorEnv(args.env_id, args.num_envs, seed=args.seed, autoreset="same_step", **overrides)
    space = envs.single_action_space
    low, high = np.asarray(space.low), np.asarray(space.high)
    obs_dim, act_dim = envs.single_observation_space.shape[0], space.shape[0]
    cost_limit = envs.spec.cost_limit if args.cost_limit is None else args.cost_limit

    actor, actor_target = Actor(obs_dim, low, high, args.hidden), Actor(obs_dim, low, high, args.hidden)
    qr, qr_target = QNetwork(obs_dim, act_dim, args.hidden), QNetwork(obs_dim, act_dim, args.hidden)
    qc, qc_target = QNetwork(obs_dim, act_dim, args.hidden), QNetwork(obs_dim, act_dim, args.hidden)
    for target, net in [(actor_target, actor), (qr_target, qr), (qc_target, qc)]:
        target.load_state_dict(net.state_dict())
    q_opt = torch.optim.Adam(list(qr.parameters()) + list(qc.parameters()), lr=args.q_lr)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=args.policy_lr)
    lam = 0.0
    rb = ReplayBuffer(min(args.buffer_size, args.total_timesteps), obs_dim, act_dim)

    returns, costs = deque(maxlen=20), deque(maxlen=20)
    episodes, updates, start = 0, 0, time.time()
    obs, _ = envs.reset(seed=args.seed)
    for global_step in range(0, args.total_timesteps, args.num_envs):
        if global_step < args.learning_starts:
            actions = rng.uniform(low, high, size=(args.num_envs, act_dim))
        else:
            with torch.no_grad():
                actions = actor(torch.as_tensor(obs, dtype=torch.float32)).numpy().astype(np.float64)
            actions += rng.normal(0.0, args.exploration_noise * (high - low) / 2.0, size=actions.shape)
            actions = np.clip(actions, low, high)
        next_obs, rewards, step_costs, terminated, truncated, infos = envs.step(actions)

        # Same-step autoreset: the replay buffer needs the finished episodes' real last observation.
        real_next = next_obs.copy()
        if "final_obs" in infos:
            for i in np.flatnonzero(infos["_final_obs"]):
                real_next[i] = infos["final_obs"][i]
        rb.add(obs, actions, rewards, step_costs, real_next, terminated)
        if "_episode" in infos:
            for i in np.flatnonzero(infos["_episode"]):
                episodes += 1
                returns.append(float(infos["episode_return"][i]))
                costs.append(float(infos["episode_cost"][i]))
                # Dual ascent on lambda >= 0: up while the episode cost exceeds chi, down otherwise.
                lam = max(0.0, lam + args.lambda_lr * (costs[-1] - cost_limit))
        obs = next_obs

        if global_step < args.learning_starts or len(rb) < args.batch_size:
            continue
        for _ in range(args.num_envs):  # one update per env step
            o, a, r, c, o2, d = rb.sample(args.batch_size, rng)
            with torch.no_grad():
                a2 = actor_target(o2)
                yr = r + args.gamma * (1.0 - d) * qr_target(o2, a2)
                yc = c + args.gamma * (1.0 - d) * qc_target(o2, a2)
            q_loss = F.mse_loss(qr(o, a), yr) + F.mse_loss(qc(o, a), yc)
            q_opt.zero_grad()
            q_loss.backward()
            q_opt.step()
            pi = actor(o)
            actor_loss = -(qr(o, pi) - lam * qc(o, pi)).mean() / (1.0 + lam)
            actor_opt.zero_grad()
            actor_loss.backward()
            actor_opt.step()
            for target, net in [(actor_target, actor), (qr_target, qr), (qc_target, qc)]:
                soft_update(target, net, args.tau)
            updates += 1
        if episodes and global_step % (args.num_envs * 2500) == 0:
            print(f"step {global_step}: return {np.mean(returns):.2f} cost {np.mean(costs):.2f} lambda {lam:.3f}", flush=True)

    seconds = time.time() - start
    summary = {"env": args.env_id, "steps": args.total_timesteps, "episodes": episodes, "updates": updates,
               "mean_return": float(np.mean(returns)) if returns else None,
               "mean_cost": float(np.mean(costs)) if costs else None, "cost_limit": cost_limit, "lambda": lam,
               "seconds": seconds}
    print(f"done: {episodes} episodes, {updates} updates in {seconds:.1f} s; last returns {summary['mean_return']}, "
          f"costs {summary['mean_cost']} (chi {cost_limit}), lambda {lam:.3f}")
    if args.json:
        print(json.dumps(summary))
    envs.close()
    return summary


if __name__ == "__main__":
    main()
