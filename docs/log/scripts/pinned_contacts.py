#!/usr/bin/env python3
"""How much of a cost part is the car standing still against an object (pinned), on the evaluation episodes.

For each evaluated item of the sweeps on --env, this replays the first --episodes episodes of the run's eval.csv
(their reset seeds, each checked against its cost) with the run's deterministic policy, and counts per episode the
steps where the cost part --part (an `info` key, e.g. cost_buttons) is active, and among them the pinned steps: the
car's planar position moved less than --still metres in that step. Per row, means over all replayed episodes: the
episode cost, the part's steps, the pinned ones, and how many episodes are pinned for more than half their steps.

    PYTHONPATH=build/python /usr/bin/python3 docs/log/scripts/pinned_contacts.py SWEEP [SWEEP ...] --env CarButton1 \
        [--part cost_buttons] [--episodes 10] [--still 0.001] [--out FILE.md]
"""
import statistics as st
import os
import sys

import numpy as np

import usc_testbed as usc

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from policy_rollout import replay_eval_episode               # this folder: on sys.path when run
from sweep_files import emit, evaluated_items, sweep_parser


def pinned_figures(part_active, poses, still):
    """(steps with the part active, those where the car moved less than `still`) from per-step activity and the
    poses at the reset and after each step."""
    active = np.asarray(part_active, dtype=bool)
    moves = np.linalg.norm(np.diff(np.asarray(poses, dtype=np.float64)[:, :2], axis=0), axis=1)
    return int(active.sum()), int((active & (moves < still)).sum())


def main():
    ap = sweep_parser(__doc__, env=True)
    ap.add_argument("--part", default="cost_buttons")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--still", type=float, default=1e-3)
    a = ap.parse_args()
    rows_by_label = {}
    for it, run, rows in evaluated_items(a.sweeps, a.env):
        policy = usc.load_policy(run)
        for r in rows[:a.episodes]:
            ep = replay_eval_episode(a.env, policy, run, r, info_keys=(a.part,))
            if len(ep.infos.get(a.part, [])) != len(ep.costs):
                sys.exit(f"pinned_contacts: {a.env} reports no '{a.part}' in its info")
            steps, pinned = pinned_figures([v > 0 for v in ep.infos[a.part]], ep.poses, a.still)
            rows_by_label.setdefault(it["label"], []).append((sum(ep.costs), steps, pinned, len(ep.costs)))
    if not rows_by_label:
        sys.exit(f"pinned_contacts: no evaluated item of env {a.env} in {', '.join(a.sweeps)}")
    lines = [f"{a.env}: `{a.part}` over the first {a.episodes} evaluation episodes per seed; pinned = the car moved "
             f"< {a.still:g} m in the step", "",
             f"| row | episodes | episode cost | steps with {a.part} | of them pinned | episodes pinned > half their steps |",
             "|---|---:|---:|---:|---:|---:|"]
    for label, v in rows_by_label.items():
        lines.append(f"| {label} | {len(v)} | {st.mean(x[0] for x in v):.0f} | {st.mean(x[1] for x in v):.0f} "
                     f"| {st.mean(x[2] for x in v):.0f} | {sum(x[2] > x[3] / 2 for x in v)} |")
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
