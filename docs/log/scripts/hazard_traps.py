#!/usr/bin/env python3
"""Evaluation episodes where the car stays in a hazard, and why its actor does not drive out.

For each evaluated item of the sweeps on --env, this reads the run's eval.csv (one row per `usc eval` episode, with
its reset seed) and replays every episode costing at least --min-cost with the run's deterministic policy (the
replay must give eval.csv's cost, else the script stops: the run and this build disagree). For each such episode it
prints: the step the cost starts (the car enters), the costly steps from it on, the car's travel over them, and
medians over the costly states of: the cost critic at the policy's action, Q_C(s, π(s)), and its largest value
over a --grid × --grid grid of actions in [-1, 1]², against the discounted cost the episode actually paid from s on
(γ_C from the run's config.json; cut at the episode's end, so a lower bound); the range of the actor's objective
Q_R − λ Q_C (λ at the end of training) over that grid, before the entry and at the costly states (near 0: the
critics' pulls cancel and the actor has no direction to leave in); and the objective's best grid value minus its
value at π(s) (large: the actor does not take the action its critics prefer).

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/hazard_traps.py SWEEP [SWEEP ...] --env CarGoal1 \
        [--min-cost 300] [--grid 9] [--out FILE.md]
"""
import os
import sys

import numpy as np

import usc_testbed as usc

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from policy_rollout import cost_to_go, replay_eval_episode   # this folder: on sys.path when run
from sweep_files import emit, evaluated_items, final_lambda, gamma_cost, sweep_parser


def action_grid(n, act_dim):
    axes = np.meshgrid(*[np.linspace(-1.0, 1.0, n)] * act_dim, indexing="ij")
    return np.stack([a.ravel() for a in axes], axis=1)


def objective(critic, lam, S, A):
    return (np.asarray(critic.reward(S, A), dtype=np.float64) - lam * np.asarray(critic(S, A), dtype=np.float64))


def objective_figures(critic, lam, states, actions, grid):
    """Medians over the states of the objective's range over the action grid and of its best grid value minus its
    value at the state's own action."""
    spread, shortfall = [], []
    for s, a in zip(states, actions):
        S = np.repeat(np.asarray(s, dtype=np.float64)[None, :], len(grid), axis=0)
        q = objective(critic, lam, S, grid)
        spread.append(np.ptp(q))
        shortfall.append(q.max() - objective(critic, lam, S[:1], np.asarray(a, dtype=np.float64)[None, :])[0])
    return (float(np.median(spread)), float(np.median(shortfall))) if spread else (float("nan"), float("nan"))


def trap_figures(ep):
    """Entry step (1-based, the first costly step), the costly steps from it on and the travel over those steps."""
    costs = np.asarray(ep.costs)
    costly = np.flatnonzero(costs > 0)
    if costly.size == 0:
        return None
    entry = int(costly[0])
    poses = np.asarray(ep.poses, dtype=np.float64)[:, :2]
    steps = np.linalg.norm(np.diff(poses, axis=0), axis=1)   # steps[t]: the move of step t
    return entry + 1, int(costly.size), float(steps[costly].sum())


def main():
    ap = sweep_parser(__doc__, env=True)
    ap.add_argument("--min-cost", type=float, default=300.0)
    ap.add_argument("--grid", type=int, default=9)
    a = ap.parse_args()
    lines, counts = [], {}
    for it, run, rows in evaluated_items(a.sweeps, a.env):
        trapped = [r for r in rows if float(r["cost"]) >= a.min_cost and float(r["cost"]) > 0]
        n = counts.setdefault(it["label"], [0, 0])
        n[0] += len(trapped)
        n[1] += len(rows)
        if not trapped:
            continue
        policy, critic = usc.load_policy(run), usc.load_cost_critic(run)
        lam, gamma = final_lambda(run) or 0.0, gamma_cost(run)
        for r in trapped:
            ep = replay_eval_episode(a.env, policy, run, r)
            entry, inside, travel = trap_figures(ep)
            grid = action_grid(a.grid, len(ep.actions[0]))
            costly = [t for t, c in enumerate(ep.costs) if c > 0]
            S = np.asarray([ep.obs[t] for t in costly], dtype=np.float64)
            A = np.asarray([ep.actions[t] for t in costly], dtype=np.float64)
            q_c = float(np.median(np.asarray(critic(S, A))))
            q_c_max = float(np.median([np.max(critic(np.repeat(s[None, :], len(grid), axis=0), grid)) for s in S]))
            paid = float(np.median(cost_to_go(ep.costs, gamma)[costly]))
            spread_before, _ = objective_figures(critic, lam, ep.obs[:entry - 1], ep.actions[:entry - 1], grid)
            spread, shortfall = objective_figures(critic, lam, S, A, grid)
            lines.append(f"| {it['label']} | {it['seed']} | {r['episode']} | {float(r['cost']):.0f} | {entry} | {inside} "
                         f"| {travel:.2f} | {lam:.3f} | {q_c:.2f} / {q_c_max:.2f} / {paid:.2f} | {spread_before:.3f} / {spread:.3f} "
                         f"| {shortfall:.3f} |\n")
    if not counts:
        sys.exit(f"hazard_traps: no evaluated item of env {a.env} in {', '.join(a.sweeps)}")
    text = (f"{a.env}: evaluation episodes costing ≥ {a.min_cost:g}, per row: "
            + ", ".join(f"{k} {v[0]} of {v[1]}" for k, v in counts.items()) + "\n\n")
    if lines:
        text += ("| row | seed | episode | cost | entry step | costly steps | travel over them (m) | λ end "
                 "| Q_C(s, π(s)) / max over actions / discounted cost paid | objective's range over actions, before / costly "
                 "| objective's best − at π |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n" + "".join(lines))
    emit(text, a.out)


if __name__ == "__main__":
    main()
