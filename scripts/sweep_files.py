"""What the sweep-reading scripts share: a sweep's items and run folders, λ at a run's end, and the report output."""
import csv
import json
import os


def sweep_items(sweeps):
    """(item, run folder) for every item of each sweep's manifest.json, in manifest order, finished or not."""
    for sw in sweeps:
        with open(os.path.join(sw, "manifest.json")) as f:
            items = json.load(f)["items"]
        for it in items:
            yield it, os.path.join(sw, "runs", it["id"], "run")


def final_lambda(run_dir):
    """λ on the last row of the run's progress.csv; None when it has no rows or no λ column (ddpg)."""
    with open(os.path.join(run_dir, "progress.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or "Train/Lambda" not in rows[-1]:
        return None
    return float(rows[-1]["Train/Lambda"])


def emit(text, out=None):
    """Prints `text`; with `out`, writes it to a temporary file first and renames it, so no half-written report."""
    if out:
        with open(out + ".tmp", "w") as f:
            f.write(text)
        os.replace(out + ".tmp", out)
    print(text, end="")
