#!/usr/bin/env python3
"""How far a trained cost critic is from the cost its policy actually pays, on the evaluation episodes.

For each evaluated item of the sweeps on --env, this replays the first --episodes episodes of the run's eval.csv
(their reset seeds; each replay must give eval.csv's cost, else the script stops) with the run's deterministic
policy, and compares Q_C(s, π(s)) at every visited state with the discounted cost the episode paid from that state on
(γ_C from the run's config.json; cut at the episode's end, so slightly low near it). Per row, means over seeds of:
the mean of both over all states; their means over the costly states (cost > 0) of the episodes costing less than
--trap-cost (the trapped ones, docs/log/scripts/hazard_traps.py's, would swamp them with ~900 states each); and the share of
the true contrast the critic shows, (Q_C costly − Q_C all) / (paid costly − paid all): 1 for a critic as sharp as
the cost, 0 for one that rates the costly states like any other. That ratio is also given per seed and pooled (the
ratio of the seeds' mean differences): a seed with few costly states, or with trapped episodes that raise its mean
state above its costly ones, has a ratio far outside [0, 1] that the mean over seeds inherits and the pooled one
weighs by its contrast paid.

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/cost_critic_bias.py SWEEP [SWEEP ...] --env CarGoal1 \
        [--episodes 5] [--trap-cost 300] [--out FILE.md]
"""
import os
import statistics as st
import sys

import numpy as np

import usc_testbed as usc

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from policy_rollout import cost_to_go, replay_eval_episode   # this folder: on sys.path when run
from sweep_files import emit, evaluated_items, gamma_cost, sweep_parser


def item_figures(run, env_id, rows, trap_cost):
    policy, critic, gamma = usc.load_policy(run), usc.load_cost_critic(run), gamma_cost(run)
    q_all, paid_all, q_costly, paid_costly = [], [], [], []
    for r in rows:
        ep = replay_eval_episode(env_id, policy, run, r)
        q = np.asarray(critic(np.asarray(ep.obs, dtype=np.float64), np.asarray(ep.actions, dtype=np.float64)))
        paid = cost_to_go(ep.costs, gamma)
        q_all.extend(q)
        paid_all.extend(paid)
        if sum(ep.costs) < trap_cost:
            costly = np.flatnonzero(np.asarray(ep.costs) > 0)
            q_costly.extend(q[costly])
            paid_costly.extend(paid[costly])
    f = {"gamma": gamma, "q_all": float(np.mean(q_all)), "paid_all": float(np.mean(paid_all))}
    if q_costly:
        f.update(q_costly=float(np.mean(q_costly)), paid_costly=float(np.mean(paid_costly)))
        f["contrast"] = (f["q_costly"] - f["q_all"]) / (f["paid_costly"] - f["paid_all"])
    return f


def summary_row(label, g):
    """One table row from a label's per-seed figures (item_figures), in manifest order."""
    c = [x for x in g if "q_costly" in x]
    nan = float("nan")
    qc = st.mean(x["q_costly"] for x in c) if c else nan
    pc = st.mean(x["paid_costly"] for x in c) if c else nan
    contrast = st.mean(x["contrast"] for x in c) if c else nan
    pooled = (st.mean(x["q_costly"] - x["q_all"] for x in c) / st.mean(x["paid_costly"] - x["paid_all"] for x in c)
              if c else nan)
    per_seed = ", ".join(f"{x['contrast']:.2f}" if "contrast" in x else "–" for x in g)
    return (f"| {label} | {len(g)} | {st.mean(x['gamma'] for x in g):g} | {st.mean(x['q_all'] for x in g):.2f} "
            f"| {st.mean(x['paid_all'] for x in g):.2f} | {qc:.2f} | {pc:.2f} | {contrast:.2f} | {pooled:.2f} "
            f"| {per_seed} | {len(c)} |")


def main():
    ap = sweep_parser(__doc__, env=True)
    ap.add_argument("--episodes", type=int, default=5)
    ap.add_argument("--trap-cost", type=float, default=300.0)
    a = ap.parse_args()
    groups = {}
    for it, run, rows in evaluated_items(a.sweeps, a.env):
        groups.setdefault(it["label"], []).append(item_figures(run, a.env, rows[:a.episodes], a.trap_cost))
    if not groups:
        sys.exit(f"cost_critic_bias: no evaluated item of env {a.env} in {', '.join(a.sweeps)}")
    lines = [f"{a.env}: the first {a.episodes} evaluation episodes per seed; means over seeds", "",
             "| row | seeds | γ_C | Q_C(s, π(s)), all states | discounted cost paid, all states "
             "| Q_C, costly states | paid, costly states | contrast shown | pooled | per seed | seeds with costly states |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|"]
    lines += [summary_row(label, g) for label, g in groups.items()]
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
