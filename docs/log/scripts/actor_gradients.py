#!/usr/bin/env python3
"""Which critic steers the actor: |λ ∇_a Q_C| against |∇_a Q_R| at the trained policy's own states and actions.

The constrained agents' actor loss is mean[−Q_R(s, π(s)) + λ Q_C(s, π(s))] / (1 + λ) (agents/actor_loss.h), so at
each state the actor follows ∇_a Q_R − λ ∇_a Q_C. For each evaluated item of a sweep this rolls the run's
deterministic policy out for --steps env steps (the env reset with the item's seed), takes the action gradients
of both critics at (s, π(s)) by central differences (step --h, both critics are smooth MLPs), and prints per
row, medians over states then means over seeds: |∇_a Q_R|, λ|∇_a Q_C| (λ at the end of training), their ratio,
the share of states where the cost term is the larger, and the cosine between ∇_a Q_R and −∇_a Q_C (1: the
critics agree on the direction, −1: they pull against each other).

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/actor_gradients.py SWEEP [SWEEP ...] --env CarGoal1 \
        [--labels sc,usc] [--steps 1000] [--out FILE.md]
"""
import os
import statistics as st
import sys

import numpy as np

import usc_testbed as usc

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from policy_rollout import rollout                         # this folder: on sys.path when run
from sweep_files import emit, final_lambda, sweep_items, sweep_parser  # noqa: E402
def visited_states(env_id, policy, seed, steps):
    return np.asarray([o for ep in rollout(env_id, policy, seed, steps) for o in ep.obs], dtype=np.float64)


def action_gradients(f, S, A, h):
    """Central-difference gradient of f(S, A) in A, row per state: (N, act_dim)."""
    g = np.zeros_like(A)
    for d in range(A.shape[1]):
        up, down = A.copy(), A.copy()
        up[:, d] += h
        down[:, d] -= h
        g[:, d] = (np.asarray(f(S, up)) - np.asarray(f(S, down))) / (2.0 * h)
    return g


def item_figures(run_dir, env_id, seed, steps, h):
    policy = usc.load_policy(run_dir)
    critic = usc.load_cost_critic(run_dir)
    lam = final_lambda(run_dir) or 0.0   # ddpg: no λ, no cost term
    S = visited_states(env_id, policy, seed, steps)
    A = np.asarray(policy(S), dtype=np.float64)
    gr = action_gradients(critic.reward, S, A, h)
    gc = action_gradients(critic, S, A, h)
    nr, nc_raw = np.linalg.norm(gr, axis=1), np.linalg.norm(gc, axis=1)
    nc = lam * nc_raw
    cos = np.sum(gr * -gc, axis=1) / np.maximum(nr * nc_raw, 1e-12)
    return {"lambda": lam, "grad_r": float(np.median(nr)), "grad_c": float(np.median(nc)),
            "ratio": float(np.median(nc / np.maximum(nr, 1e-12))), "cost_larger": float(np.mean(nc > nr)),
            "cosine": float(np.median(cos))}


def main():
    ap = sweep_parser(__doc__, env=True)
    ap.add_argument("--labels", default="sc,csc,usc-nr,usc", help="comma-separated rows (default the constrained agents)")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--h", type=float, default=1e-2)
    a = ap.parse_args()
    labels = a.labels.split(",")
    groups = {}
    for it, run in sweep_items(a.sweeps):
        if it["env"] != a.env or it["label"] not in labels or not os.path.exists(os.path.join(run, "eval.json")):
            continue
        groups.setdefault(it["label"], []).append(item_figures(run, it["env"], it["seed"], a.steps, a.h))
        print(f"{it['label']} seed {it['seed']}: {groups[it['label']][-1]}", file=sys.stderr)
    if not groups:
        sys.exit(f"actor_gradients: no evaluated item of env {a.env} with a row in {labels}")
    cols = [("lambda", "λ end", "%.3f"), ("grad_r", "‖∇_a Q_R‖", "%.3g"), ("grad_c", "λ‖∇_a Q_C‖", "%.3g"),
            ("ratio", "λ‖∇_a Q_C‖ / ‖∇_a Q_R‖", "%.3g"), ("cost_larger", "states where the cost term is larger", "%.2f"),
            ("cosine", "cos(∇_a Q_R, −∇_a Q_C)", "%.2f")]
    lines = [f"{a.env}, {a.steps} policy steps per seed; medians over states, means over seeds", "",
             "| row | seeds | " + " | ".join(c[1] for c in cols) + " |", "|---|---:|" + "---:|" * len(cols)]
    for label in labels:
        if label not in groups:
            continue
        g = groups[label]
        lines.append(f"| {label} | {len(g)} | " + " | ".join(fmt % st.mean(x[k] for x in g) for k, _, fmt in cols) + " |")
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
