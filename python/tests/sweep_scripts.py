"""What the tests of the sweep-reading scripts (docs/log/scripts/*.py, scripts/extend_sweep.py) share: loading a
script as a module, a one-item sweep around the shared tiny run, and running a script."""

import csv
import importlib.util
import json
import shutil
import subprocess
import sys

from conftest import SOURCE_DIR, run_usc

# The columns of a run's progress.csv (train/run_log.h), for hand-made runs.
PROGRESS_HEADER = ("TotalEnvSteps,Episodes,Metrics/EpRet,Metrics/EpCost,Metrics/EpLen,Metrics/TestEpRet,"
                   "Metrics/TestEpCost,Metrics/TestEpLen,Metrics/TestEpRetStd,Metrics/TestEpCostStd,Train/Lambda,Time,"
                   "Time/FPS")


def script_path(name):
    """The protocol search's analyses live beside its record (docs/log/scripts/); the project's tools in scripts/."""
    logged = SOURCE_DIR / "docs" / "log" / "scripts" / f"{name}.py"
    return logged if logged.exists() else SOURCE_DIR / "scripts" / f"{name}.py"


def load_script(name):
    path = script_path(name)
    sys.path.insert(0, str(path.parent))   # as when run: its folder's sweep_files module
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def one_item_sweep(tmp_path, trained_run):
    """A sweep folder whose one evaluated item (CarGoal1, sc, seed 2) is a copy of the shared tiny SC run; returns
    (sweep folder, run folder)."""
    sweep = tmp_path / "sw"
    run = sweep / "runs" / "x" / "run"
    shutil.copytree(trained_run, run)   # a copy: the marker below must not change the shared fixture
    (run / "eval.json").write_text("{}")   # the scripts take evaluated items only
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": [
        {"index": 0, "id": "x", "env": "CarGoal1", "agent": "sc", "label": "sc", "seed": 2}]}))
    return sweep, run


def evaluated_item_sweep(tmp_path, trained_run, episodes):
    """one_item_sweep with a real `usc eval` of its run; returns (sweep folder, run folder, eval.csv's rows)."""
    sweep, run = one_item_sweep(tmp_path, trained_run)
    run_usc("eval", "--run", run, "--episodes", episodes)
    with open(run / "eval.csv") as f:
        return sweep, run, list(csv.DictReader(f))


def rewrite_first_cost(run, rows, cost):
    """Rewrites the run's eval.csv with its first episode's cost replaced (a replay must then disagree)."""
    rows = [dict(r) for r in rows]
    rows[0]["cost"] = cost
    with open(run / "eval.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def run_script(name, *args, timeout=120):
    return subprocess.run([sys.executable, str(script_path(name)), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def empty_sweep(tmp_path):
    sweep = tmp_path / "sw"
    sweep.mkdir()
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": []}))
    return sweep


def deterministic_row(name, args, label):
    """Runs the script twice on the same arguments, checks it succeeds with the same output, and returns the cells
    of the table's one row for `label`."""
    r = run_script(name, *args)
    assert r.returncode == 0, r.stderr
    assert run_script(name, *args).stdout == r.stdout, "not deterministic"
    rows = [l for l in r.stdout.splitlines() if l.startswith(f"| {label} |")]
    assert len(rows) == 1
    return [c.strip() for c in rows[0].strip("|").split("|")]
