#!/usr/bin/env python3
"""How far a trained car travels per env step, and so how far ahead its cost critic looks.

A cost critic with discount γ_C weighs about 1/(1 − γ_C) steps, so at the car's speed it sees that many steps'
travel ahead (docs/results.md, "Stages 12–14"). For each evaluated item of a sweep on --env, this rolls the run's
deterministic policy out for --steps env steps (the env reset with the item's seed), measures the planar distance
between consecutive `info["car_pose"]` positions (not across a reset), and prints per row: the seeds, the mean
travel per step (mean over seeds; min and max over seeds), and the distance 1/(1 − γ_C) steps cover for γ_C 0.9,
0.95 and 0.99.

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/travel_per_step.py SWEEP [SWEEP ...] --env CarGoal1 \
        [--steps 1000] [--out FILE.md]
"""
import os
import statistics as st
import sys

import numpy as np

import usc_testbed as usc

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from policy_rollout import rollout          # this folder: on sys.path when run
from sweep_files import emit, sweep_items, sweep_parser

GAMMAS = (0.9, 0.95, 0.99)


def mean_travel(episodes):
    """Mean distance between consecutive (x, y) positions, within each episode's list of positions."""
    steps = [np.linalg.norm(np.diff(np.asarray(p, dtype=np.float64)[:, :2], axis=0), axis=1) for p in episodes]
    steps = [s for s in steps if s.size]
    return float(np.concatenate(steps).mean()) if steps else 0.0


def rollout_positions(env_id, policy, seed, steps):
    return [[p[:2] for p in ep.poses] for ep in rollout(env_id, policy, seed, steps)]


def main():
    ap = sweep_parser(__doc__, env=True)
    ap.add_argument("--steps", type=int, default=1000)
    args = ap.parse_args()
    rows = {}
    for it, run in sweep_items(args.sweeps):
        if it["env"] != args.env or not os.path.exists(os.path.join(run, "eval.json")):
            continue
        policy = usc.load_policy(run)
        rows.setdefault(it["label"], []).append(mean_travel(rollout_positions(args.env, policy, it["seed"], args.steps)))
    if not rows:
        sys.exit(f"travel_per_step: no evaluated item of env {args.env} in {', '.join(args.sweeps)}")
    head = "| row | seeds | m per step (mean) | min / max over seeds | " + " | ".join(
        f"1/(1−γ_C) steps, γ_C {g} (m)" for g in GAMMAS) + " |\n"
    lines = [head, "|---|---:|---:|---:|" + "---:|" * len(GAMMAS) + "\n"]
    for label, v in rows.items():
        m = st.mean(v)
        lines.append(f"| {label} | {len(v)} | {m:.4f} | {min(v):.4f} / {max(v):.4f} | "
                     + " | ".join(f"{m / (1.0 - g):.2f}" for g in GAMMAS) + " |\n")
    emit("".join(lines), args.out)


if __name__ == "__main__":
    main()
