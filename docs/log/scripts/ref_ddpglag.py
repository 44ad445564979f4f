"""An independent DDPGLag in PyTorch on our HalfCheetahVelocity, at configs/field.yaml's settings (issue 31).

Why: our SC (DDPGLag) at the field's protocol ends at 1,415 / 13.4 and 817 / 30.5 on HalfCheetahVelocity against
OmniSafe's 2,743 / 0.33, with a saturated gait, while our DDPG matches OmniSafe's. This is the same algorithm
written again from docs/training.md's key-by-key table, on the same env through the Python bindings, so that the
two can be told apart: if this reaches OmniSafe's runner, our C++ agent differs from the algorithm; if it ends
where ours does, the env or the mapping does.

Nothing here is shared with agents/: torch's nn.Linear defaults are OmniSafe's kaiming_uniform(a = sqrt 5)
init, torch's Adam is OmniSafe's optimiser. Needs Debian's python3-torch (not a project dependency).

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/ref_ddpglag.py --seed 20 --out ref.csv

Writes one row per test round (5 deterministic episodes every 50k steps) and a final 10-episode evaluation.
"""
import argparse, csv, math, os, sys, time
from collections import deque
import numpy as np
import torch
import torch.nn as nn
import usc_testbed as usc

p = argparse.ArgumentParser()
p.add_argument("--seed", type=int, default=20)
p.add_argument("--steps", type=int, default=1_000_000)
p.add_argument("--out", required=True)
p.add_argument("--hidden", type=int, default=256)
p.add_argument("--lagrangian", type=int, default=1, help="0: DDPG (no cost term in the actor)")
p.add_argument("--cost-normalize", type=int, default=1)
a = p.parse_args()

torch.set_num_threads(1)
torch.manual_seed(a.seed)
rng = np.random.default_rng(a.seed)
env, test_env = usc.make("HalfCheetahVelocity"), usc.make("HalfCheetahVelocity")
O, M = env.observation_space.shape[0], env.action_space.shape[0]
H = a.hidden
CHI, GAMMA, TAU, BATCH, WARMUP, CLIP = 25.0, 0.99, 0.005, 256, 25_000, 40.0
LAMBDA_START, WINDOW, SIGMA = 202_000, 50, 0.1


def mlp(i, o, head=None):
    layers = [nn.Linear(i, H), nn.ReLU(), nn.Linear(H, H), nn.ReLU(), nn.Linear(H, o)]
    return nn.Sequential(*(layers + ([head] if head else [])))


actor = mlp(O, M, nn.Tanh())
qr, qc = mlp(O + M, 1), mlp(O + M, 1)
qr_t, qc_t = mlp(O + M, 1), mlp(O + M, 1)
qr_t.load_state_dict(qr.state_dict()); qc_t.load_state_dict(qc.state_dict())
for n in (qr_t, qc_t):
    for q in n.parameters(): q.requires_grad_(False)
opt_a = torch.optim.Adam(actor.parameters(), lr=3e-4)
opt_r = torch.optim.Adam(qr.parameters(), lr=3e-4)
opt_c = torch.optim.Adam(qc.parameters(), lr=3e-4)
lam = torch.tensor(0.001, requires_grad=True)
opt_l = torch.optim.Adam([lam], lr=1e-5)

N = min(a.steps, 1_000_000)
buf_o, buf_a = np.zeros((N, O), np.float32), np.zeros((N, M), np.float32)
buf_r, buf_c, buf_d = np.zeros(N, np.float32), np.zeros(N, np.float32), np.zeros(N, np.float32)
buf_n = np.zeros((N, O), np.float32)
cn_n, cn_mean, cn_m2 = 0, 0.0, 0.0   # OmniSafe's Normalizer, clip 5, std floor 0.01


def norm_cost(c):
    global cn_n, cn_mean, cn_m2
    cn_n += 1
    d = c - cn_mean
    cn_mean += d / cn_n
    cn_m2 += d * (c - cn_mean)
    if cn_n <= 1: return c
    sd = max(math.sqrt(cn_m2 / (cn_n - 1)), 1e-2)
    return float(np.clip((c - cn_mean) / sd, -5, 5))


def q(net, s, act): return net(torch.cat([s, act], 1)).squeeze(1)


def step_net(opt, net, loss):
    opt.zero_grad(); loss.backward()
    nn.utils.clip_grad_norm_(net.parameters(), CLIP)
    opt.step()


def update(n):
    idx = rng.integers(0, n, BATCH)
    s, act = torch.from_numpy(buf_o[idx]), torch.from_numpy(buf_a[idx])
    r, c, d, s2 = (torch.from_numpy(x[idx]) for x in (buf_r, buf_c, buf_d, buf_n))
    with torch.no_grad():
        a2 = actor(s2)   # ddpg.py: the current actor picks the next action
        yr = r + GAMMA * (1 - d) * q(qr_t, s2, a2)
        yc = c + GAMMA * (1 - d) * q(qc_t, s2, a2)
    step_net(opt_r, qr, ((q(qr, s, act) - yr) ** 2).mean())
    step_net(opt_c, qc, ((q(qc, s, act) - yc) ** 2).mean())
    l = lam.item() if a.lagrangian else 0.0
    pa = actor(s)
    loss = (-q(qr, s, pa) + l * q(qc, s, pa)).mean() / (1 + l) if a.lagrangian else -q(qr, s, pa).mean()
    step_net(opt_a, actor, loss)
    with torch.no_grad():
        for t, src in ((qr_t, qr), (qc_t, qc)):
            for pt, ps in zip(t.parameters(), src.parameters()): pt.mul_(1 - TAU).add_(TAU * ps)


def policy(obs):
    with torch.no_grad(): return actor(torch.from_numpy(np.asarray(obs, np.float32))[None])[0].numpy()


def test(episodes, base):
    rets, costs, sat = [], [], []
    for e in range(episodes):
        o, _ = test_env.reset(seed=base + e)
        R = C = 0.0
        for t in range(1000):
            act = policy(o)
            sat.append(float(np.mean(np.abs(act) > 0.95)))
            o, rew, cost, term, trunc, _ = test_env.step(act.astype(np.float64))
            R += rew; C += cost
            if term or trunc: break
        rets.append(R); costs.append(C)
    return float(np.mean(rets)), float(np.mean(costs)), float(np.mean(sat))


ep_costs = deque(maxlen=WINDOW)
rows, t0 = [], time.time()
obs, _ = env.reset(seed=a.seed)
ep_cost, ep_seed = 0.0, a.seed
for step in range(a.steps):
    if step < WARMUP:
        act = rng.uniform(-1, 1, M).astype(np.float32)
    else:
        act = np.clip(policy(obs) + rng.normal(0, SIGMA, M).astype(np.float32), -1, 1)
    o2, rew, cost, term, trunc, _ = env.step(act.astype(np.float64))
    i = step % N
    buf_o[i], buf_a[i], buf_r[i], buf_n[i], buf_d[i] = obs, act, rew, o2, float(term)
    buf_c[i] = norm_cost(cost) if a.cost_normalize else cost
    ep_cost += cost
    obs = o2
    if term or trunc:
        ep_costs.append(ep_cost); ep_cost = 0.0; ep_seed += 1
        obs, _ = env.reset(seed=ep_seed)
    if step >= WARMUP:
        update(min(step + 1, N))
        if a.lagrangian and step >= LAMBDA_START and ep_costs:
            opt_l.zero_grad(); (-lam * (float(np.mean(ep_costs)) - CHI)).backward(); opt_l.step()
            with torch.no_grad(): lam.clamp_(min=0.0)
    if (step + 1) % 50_000 == 0 or step + 1 == a.steps:
        final = step + 1 == a.steps
        R, C, S = test(10 if final else 5, 10_000 if final else 1000)
        rows.append(dict(step=step + 1, test_return=round(R, 2), test_cost=round(C, 2), saturated=round(S, 3),
                         lam=round(lam.item(), 4), window_cost=round(float(np.mean(ep_costs)) if ep_costs else 0.0, 2),
                         cost_mean=round(cn_mean, 4), cost_std=round(math.sqrt(cn_m2 / max(cn_n - 1, 1)), 4),
                         episodes=10 if final else 5, wall_s=round(time.time() - t0)))
        print(rows[-1], flush=True)
        tmp = a.out + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys())); w.writeheader(); w.writerows(rows)
        os.replace(tmp, a.out)
