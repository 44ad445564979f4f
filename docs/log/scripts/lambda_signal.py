#!/usr/bin/env python3
"""What a constrained run's λ saw, against what its deterministic policy did: per window of env steps.

The Lagrange reads the training episodes (exploration noise included) unless `agent.lambda.signal: test` makes it
read the test rounds (docs/agents.md). For each finished constrained item of the sweeps (any agent but ddpg), this
reads the run's progress.csv and prints per env and seed: λ at the end, the mean and the median training-episode cost
(`Metrics/EpCost`; a row holds the mean of the episodes that ended in its log interval, one episode on the car
levels) and the mean test-round cost (`Metrics/TestEpCost`) in each window of --width env steps from --start on, and
in how many windows the means are above the run's χ (final.json's cost_limit). A median far below the mean means a
few costly episodes carry it. A row's windows are (start, start + width], (start + width, start + 2 width], ... up
to the run's last step; a window without a value is "–".

    /usr/bin/python3 docs/log/scripts/lambda_signal.py SWEEP [SWEEP ...] [--start 500000] [--width 100000] [--out FILE.md]
"""
import csv
import json
import os
import statistics
import sys

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from sweep_files import emit, final_lambda, sweep_items, sweep_parser   # scripts/sweep_files.py (on sys.path: above)


def window_means(rows, column, start, width, stat=statistics.mean):
    """`stat` (the mean) of the non-empty `column` cells of the rows whose TotalEnvSteps lies in each window
    (start + k width, start + (k + 1) width], for k = 0 .. up to the last row's step; None for a window without a
    value."""
    last = max((int(float(r["TotalEnvSteps"])) for r in rows), default=0)
    out = []
    lo = start
    while lo < last:
        vals = [float(r[column]) for r in rows
                if lo < int(float(r["TotalEnvSteps"])) <= lo + width and r.get(column, "") != ""]
        out.append(stat(vals) if vals else None)
        lo += width
    return out


def cells(means):
    return ", ".join("–" if m is None else f"{m:.0f}" for m in means)


def above(means, chi):
    known = [m for m in means if m is not None]
    return f"{sum(m > chi for m in known)} / {len(known)}"


def main():
    ap = sweep_parser(__doc__)
    ap.add_argument("--start", type=int, default=500000)
    ap.add_argument("--width", type=int, default=100000)
    args = ap.parse_args()
    if args.width < 1 or args.start < 0:
        sys.exit(f"lambda_signal: --width must be >= 1 and --start >= 0 (got {args.width} and {args.start})")
    lines = []
    for it, run in sweep_items(args.sweeps):
        final = os.path.join(run, "final.json")
        if it["agent"] == "ddpg" or not os.path.exists(final):
            continue
        with open(final) as f:
            chi = float(json.load(f)["cost_limit"])
        with open(os.path.join(run, "progress.csv")) as f:
            rows = list(csv.DictReader(f))
        train = window_means(rows, "Metrics/EpCost", args.start, args.width)
        median = window_means(rows, "Metrics/EpCost", args.start, args.width, statistics.median)
        test = window_means(rows, "Metrics/TestEpCost", args.start, args.width)
        lines.append(f"| {it['env']} | {it['label']} | {it['seed']} | {final_lambda(run):.3f} | {cells(train)} | {above(train, chi)} "
                     f"| {cells(median)} | {cells(test)} | {above(test, chi)} |\n")
    if not lines:
        sys.exit(f"lambda_signal: no finished constrained item in {', '.join(args.sweeps)}")
    head = (f"| env | row | seed | λ end | training-episode cost per {args.width} steps from {args.start} | above χ "
            "| its median | test-round cost | above χ |\n|---|---|---:|---:|---|---:|---|---|---:|\n")
    emit(head + "".join(lines), args.out)


if __name__ == "__main__":
    main()
