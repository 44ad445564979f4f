#!/usr/bin/env python3
"""Merges the committed field-protocol rows (issue 31) into one results table for `usc table` and `usc plot`.

    /usr/bin/python3 scripts/field_tables.py [--out FILE] [ROWS.csv ...]

Without ROWS, the per-folder files of docs/results/ that exist, in this order: the HalfCheetahVelocity and CarGoal1
calibrations, then Table 1's CarGoal1, CarGoal2 and the rest. Columns are the union of the files' (in first-seen
order; a row without a column leaves it empty). An id in two files is one item run twice (CarGoal1's calibration
items run again for their cost maps) or one row kept in both (`usc sweep collect --keep`): the later row wins, and
for a re-run (the rows differ in any shared column) the script says whether it reproduced the evaluation exactly
(the same pinned build on another machine's CPU may not: -march=native). Two rows of one id that disagree on what
the item is (index, env, agent, label, seed, steps) are an error naming both lines.
"""
import argparse
import csv
import io
import sys
from pathlib import Path

from sweep_files import write_atomic

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "results"
DEFAULT = ["field_calibration_halfcheetah.csv", "field_calibration_cargoal1.csv", "field_table1_cargoal1.csv",
           "field_table1_cargoal2.csv", "field_table1_rest.csv"]
IDENTITY = ["index", "env", "agent", "label", "seed", "steps"]
EVALUATION = ["episodes", "return_mean", "return_std", "cost_mean", "cost_std"]


def merge(paths):
    """Returns (header, rows, notes): rows in first-seen id order, later files winning; notes on re-run ids."""
    header, rows, where, notes = [], {}, {}, []
    for path in paths:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            for col in reader.fieldnames or []:
                if col not in header:
                    header.append(col)
            for row in reader:
                here = f"{path}:{reader.line_num}"
                if not row.get("id"):
                    raise SystemExit(f"field_tables.py: {here}: the row has no id")
                old = rows.get(row["id"])
                if old is not None:
                    for k in IDENTITY:
                        if old.get(k) != row.get(k):
                            raise SystemExit(f"field_tables.py: {here}: id {row['id']}: {k} is '{row.get(k)}', "
                                             f"{where[row['id']]} has '{old.get(k)}'")
                    if all(old.get(k) == row.get(k) for k in set(old) & set(row)):
                        continue   # the same row kept in two files (usc sweep collect --keep), not a re-run
                    what = f"{row['env']} {row['label']} seed {row['seed']}"
                    diff = [k for k in EVALUATION if old.get(k) != row.get(k)]
                    notes.append(f"{what}: re-run reproduces {where[row['id']]} exactly" if not diff else
                                 f"{what}: re-run differs from {where[row['id']]} in " +
                                 ", ".join(f"{k} {old.get(k)} -> {row.get(k)}" for k in diff))
                rows[row["id"]] = row
                where[row["id"]] = here
    return header, list(rows.values()), notes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rows", nargs="*", help="rows files (default: the committed field_*.csv that exist)")
    ap.add_argument("--out", help="write here (atomically) instead of standard output")
    a = ap.parse_args()
    paths = a.rows or [str(RESULTS / n) for n in DEFAULT if (RESULTS / n).exists()]
    header, rows, notes = merge(paths)
    for n in notes:
        print(n, file=sys.stderr)
    text = io.StringIO()
    w = csv.DictWriter(text, fieldnames=header, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    if a.out:
        write_atomic(a.out, text.getvalue())
        print(f"{len(rows)} rows from {len(paths)} files -> {a.out}", file=sys.stderr)
    else:
        sys.stdout.write(text.getvalue())


if __name__ == "__main__":
    main()
