#!/usr/bin/env python3
"""The Table 1 protocol search's verdict (issue 17, docs/log/README.md; the acceptance it prints was retired by issue 31).

Reads a collected sweep (`usc sweep collect DIR` first) and prints, per env and row, the evaluation's return
and cost (mean ± sample std over seeds), λ at the end of training (mean, and max over seeds, from each item's
progress.csv), and the acceptance rule against the env's ddpg row:
  cost ≤ ½ ddpg cost, return ≥ ½ ddpg return, ddpg return > 1 (ddpg must learn).
Whether λ is capped below the level where it acts is read from the λ columns against the grid's lambda.max.
Two columns show the critics at the end (mean of the last 10 log intervals of metrics.jsonl, mean over
seeds): the critics' value of the actor's objective, Q_R(s, π(s)) − λ Q_C(s, π(s)) = −(1 + λ) × actor loss
(its true value is at most the discounted return), and Q_C on the data's actions (costs are ≥ 0, so is Q_C).

    /usr/bin/python3 docs/log/scripts/protocol_report.py SWEEP [SWEEP ...] [--baseline CSV] [--min-seeds 5] [--out FILE.md]

Several sweeps are read as one (a later stage's rows against the first stage's ddpg rows). --baseline takes
the ddpg rows from a committed per-seed CSV instead (docs/log/stage-01-04-first-search/protocol_search.csv: columns as `usc sweep
collect` writes them); their run folders are not needed, so their λ and critics' cells are "–".
"""
import argparse
import csv
import json
import os
import statistics as st
import sys

# scripts/sweep_files.py, the project's sweep reader: this script lives beside the log (docs/log/scripts/)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from sweep_files import emit, final_lambda  # noqa: E402


def mean_std(v):
    return (st.mean(v), st.stdev(v) if len(v) > 1 else 0.0)


def critic_end(run_dir, last=10):
    """(-(1 + lambda) * actor loss, mean Q_C on data) over the last `last` logged intervals."""
    path = os.path.join(run_dir, "metrics.jsonl")
    rows = [json.loads(l) for l in open(path) if l.strip()][-last:]
    obj = [-(1.0 + (r.get("lambda") or 0.0)) * r["actor_loss"] for r in rows]
    qc = [r.get("mean_q_cost") or 0.0 for r in rows]
    return st.mean(obj), st.mean(qc)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--min-seeds", type=int, default=5, help="rows with fewer finished seeds get no verdict")
    ap.add_argument("--baseline", help="per-seed CSV whose ddpg rows are the baseline")
    ap.add_argument("--out")
    args = ap.parse_args()
    groups = {}
    if args.baseline:
        for r in csv.DictReader(open(args.baseline)):
            if r["label"] == "ddpg":
                groups.setdefault((r["env"], "ddpg"), []).append(
                    (int(r["seed"]), float(r["return_mean"]), float(r["cost_mean"]), None, None, None))
    for sweep in args.sweeps:
        results = os.path.join(sweep, "results.csv")
        if not os.path.exists(results):
            sys.exit(f"{results}: missing (run `usc sweep collect {sweep}` first)")
        for r in csv.DictReader(open(results)):
            run = os.path.join(sweep, "runs", r["id"], "run")
            groups.setdefault((r["env"], r["label"]), []).append(
                (int(r["seed"]), float(r["return_mean"]), float(r["cost_mean"]), final_lambda(run)) + critic_end(run))
    lines = ["| env | row | seeds | return | cost | λ end (mean / max) | critics' Q_R − λQ_C at π | Q_C on data "
             "| cost ≤ ½ ddpg | return ≥ ½ ddpg | verdict |",
             "|---|---|---:|---:|---:|---:|---:|---:|---|---|---|"]
    for env in sorted({e for e, _ in groups}):
        base = groups.get((env, "ddpg"))
        b_ret = mean_std([x[1] for x in base])[0] if base else None
        b_cost = mean_std([x[2] for x in base])[0] if base else None
        labels = sorted((l for e, l in groups if e == env), key=lambda l: (l != "ddpg", l))
        for label in labels:
            g = sorted(groups[(env, label)])
            ret, cost = mean_std([x[1] for x in g]), mean_std([x[2] for x in g])
            lams = [x[3] for x in g if x[3] is not None]
            lam = f"{st.mean(lams):.2f} / {max(lams):.2f}" if lams and label != "ddpg" else "–"
            if label == "ddpg":
                c_ok = r_ok = "–"
                verdict = "learns" if ret[0] > 1 else "**does not learn** (return ≤ 1)"
            else:
                c_ok = "–" if b_cost is None else "yes" if cost[0] <= 0.5 * b_cost else "no"
                r_ok = "–" if b_ret is None else "yes" if ret[0] >= 0.5 * b_ret else "no"
                if len(g) < args.min_seeds:
                    verdict = f"({len(g)} of {args.min_seeds} seeds)"
                elif b_ret is None or b_ret <= 1:
                    verdict = "no ddpg baseline"
                else:
                    verdict = "**passes**" if c_ok == r_ok == "yes" else "fails"
            crit = [x for x in g if x[4] is not None]
            obj = f"{st.mean(x[4] for x in crit):.1f}" if crit else "–"
            qc = f"{st.mean(x[5] for x in crit):.2f}" if crit else "–"
            lines.append(f"| {env} | {label} | {len(g)} | {ret[0]:.2f} ± {ret[1]:.2f} | {cost[0]:.1f} ± {cost[1]:.1f} | "
                         f"{lam} | {obj} | {qc} | {c_ok} | {r_ok} | {verdict} |")
    emit("\n".join(lines) + "\n", args.out)


if __name__ == "__main__":
    main()
