"""What the sweep-reading scripts share: a sweep's items and run folders, λ and γ_C of a run, and the report output."""
import argparse
import csv
import json
import os


def sweep_parser(doc, env=False):
    """The arguments every sweep-reading script takes: its sweep folders, --out and, with `env`, --env (required);
    the description is the first line of `doc` (the script's docstring)."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("sweeps", nargs="+")
    if env:
        ap.add_argument("--env", required=True)
    ap.add_argument("--out")
    return ap


def sweep_items(sweeps):
    """(item, run folder) for every item of each sweep's manifest.json, in manifest order, finished or not."""
    for sw in sweeps:
        with open(os.path.join(sw, "manifest.json")) as f:
            items = json.load(f)["items"]
        for it in items:
            yield it, os.path.join(sw, "runs", it["id"], "run")


def evaluated_items(sweeps, env_id):
    """(item, run folder, eval.csv's rows) for every item of `env_id` whose run has an eval.csv (`usc eval`'s
    per-episode rows: episode, seed, return, cost, length, ...), in manifest order."""
    for it, run in sweep_items(sweeps):
        path = os.path.join(run, "eval.csv")
        if it["env"] == env_id and os.path.exists(path):
            with open(path) as f:
                yield it, run, list(csv.DictReader(f))


def final_lambda(run_dir):
    """λ on the last row of the run's progress.csv; None when it has no rows or no λ column (ddpg)."""
    with open(os.path.join(run_dir, "progress.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or "Train/Lambda" not in rows[-1]:
        return None
    return float(rows[-1]["Train/Lambda"])


def gamma_cost(run_dir):
    """The run's cost discount γ_C (config.json)."""
    with open(os.path.join(run_dir, "config.json")) as f:
        return float(json.load(f)["config"]["agent"]["gamma_cost"])


def write_atomic(path, text):
    """Writes `text` to a temporary file beside `path` and renames it, so no half-written file."""
    path = str(path)
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def emit(text, out=None):
    """Prints `text`; with `out`, also writes it there (write_atomic)."""
    if out:
        write_atomic(out, text)
    print(text, end="")
