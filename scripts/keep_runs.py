#!/usr/bin/env python3
"""Keeps the small record of a sweep's finished runs in the repository, so that its curves and per-episode rows
outlive the machine (a sweep folder is lost with it; the committed rows alone cannot draw a learning curve).

    /usr/bin/python3 scripts/keep_runs.py SWEEP_DIR [--dest DIR]

DIR defaults to docs/results/field_runs/<SWEEP_DIR's name>. Per finished item (result.json present) it writes
DIR/<id>/result.json and DIR/<id>/run/ with config.json, final.json, eval.json, eval.csv and progress.csv cut to its
test rounds and every 10,000th step: about 15 KB a run, enough for `usc plot --runs DIR/<id>/run` (with or without
--train) and for the per-episode evaluation. Not kept: agent.bin, checkpoints/, metrics.jsonl, costmap/ (their
figures are in result.json). Items already kept are left as they are; each file is written to a temporary name and
renamed, so an interrupted copy leaves no half-written file.
"""
import argparse
import csv
import io
import sys
from pathlib import Path

from sweep_files import write_atomic

ROOT = Path(__file__).resolve().parent.parent
COPIED = ["config.json", "final.json", "eval.json", "eval.csv"]
EVERY = 10_000   # env steps between the training rows kept (test rounds are all kept)


def cut_progress(text):
    """progress.csv's header, its test-round rows and the rows at every EVERY-th env step."""
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return text
    head = rows[0]
    steps, test = head.index("TotalEnvSteps"), head.index("Metrics/TestEpRet")
    keep = [r for r in rows[1:] if r and (r[test] != "" or int(float(r[steps])) % EVERY == 0)]
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows([head] + keep)
    return out.getvalue()


def keep_item(item_dir, dest):
    run = item_dir / "run"
    missing = [n for n in COPIED + ["progress.csv"] if not (run / n).is_file()]
    if missing:
        raise SystemExit(f"keep_runs.py: {run}: {', '.join(missing)} missing from a finished item")
    (dest / "run").mkdir(parents=True, exist_ok=True)
    for n in COPIED:
        write_atomic(dest / "run" / n, (run / n).read_text())
    write_atomic(dest / "run" / "progress.csv", cut_progress((run / "progress.csv").read_text()))
    write_atomic(dest / "result.json", (item_dir / "result.json").read_text())   # last: it marks the item kept


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", type=Path)
    ap.add_argument("--dest", type=Path)
    a = ap.parse_args()
    if not (a.sweep / "manifest.json").is_file():
        raise SystemExit(f"keep_runs.py: {a.sweep}: not a sweep folder (no manifest.json)")
    dest = a.dest or ROOT / "docs" / "results" / "field_runs" / a.sweep.resolve().name
    kept = have = 0
    for item in sorted((a.sweep / "runs").glob("*/result.json")):
        target = dest / item.parent.name
        if (target / "result.json").is_file():
            have += 1
            continue
        keep_item(item.parent, target)
        kept += 1
    print(f"{kept} runs kept in {dest} ({have} were already there)", file=sys.stderr)


if __name__ == "__main__":
    main()
