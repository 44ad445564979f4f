#!/usr/bin/env python3
"""What a sweep's evaluation cost is made of: per env and row, the mean per-episode cost parts and goals.

Reads each item's `runs/<id>/run/eval.csv` (the per-episode rows `usc eval` writes: return, cost, length, goals
and one `cost_<part>` column per constrained group). The parts are the raw per-step values summed over the
episode (hazards graded by depth, as the hazard field gives them; contacts counted per touching object), while
the episode cost of an indicator level counts the steps where any part is > 0: the parts say which objects the
agents run into, not how the cost adds up. Means over episodes, then over seeds.

    /usr/bin/python3 docs/log/scripts/cost_parts.py SWEEP [SWEEP ...] [--out FILE.md]
"""
import argparse
import csv
import os
import statistics as st
import sys

# sweep_files.py is a tool of scripts/ (extend_sweep.py shares it); policy_rollout.py sits in this folder.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from sweep_files import emit, sweep_items   # scripts/sweep_files.py (on sys.path: above)


def episode_means(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    keys = ["cost", "goals"] + [k for k in rows[0] if k.startswith("cost_")]
    return {k: st.mean(float(r[k]) for r in rows) for k in keys}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweeps", nargs="+")
    p.add_argument("--out")
    a = p.parse_args()
    groups = {}   # (env, label) -> per-seed means, in manifest order (dicts keep insertion order)
    for it, run in sweep_items(a.sweeps):
        path = os.path.join(run, "eval.csv")
        m = episode_means(path) if os.path.exists(path) else None
        if m is not None:
            groups.setdefault((it["env"], it["label"]), []).append(m)
    if not groups:
        sys.exit("cost_parts: no item has an eval.csv yet (run the sweep first)")
    parts = sorted({k for ms in groups.values() for m in ms for k in m if k.startswith("cost_")})
    lines = ["| env | row | seeds | goals | cost | " + " | ".join(parts) + " |",
             "|---|---|---:|---:|---:|" + "---:|" * len(parts)]
    for (env, label), ms in groups.items():
        cell = lambda k: "%.1f" % st.mean(m[k] for m in ms) if all(k in m for m in ms) else "–"
        lines.append("| %s | %s | %d | %s | %s | %s |" % (env, label, len(ms), cell("goals"), cell("cost"),
                                                          " | ".join(cell(k) for k in parts)))
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
