"""scripts/actor_gradients.py: the critics' action gradients at the policy's states, on the shared tiny run."""

import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys

import numpy as np

from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "scripts" / "actor_gradients.py"


def load_script():
    sys.path.insert(0, str(SCRIPT.parent))   # as when run: its folder's sweep_files module
    spec = importlib.util.spec_from_file_location("actor_gradients", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_central_differences_match_the_analytic_gradient():
    mod = load_script()
    S = np.zeros((3, 4))
    A = np.array([[0.1, -0.2], [0.5, 0.3], [-0.9, 0.8]])
    f = lambda s, a: 2.0 * a[:, 0] ** 2 - 3.0 * a[:, 1] + a[:, 0] * a[:, 1]
    g = mod.action_gradients(f, S, A, 1e-3)
    want = np.stack([4.0 * A[:, 0] + A[:, 1], -3.0 + A[:, 0]], axis=1)
    np.testing.assert_allclose(g, want, atol=1e-8)


def test_a_sweep_row_reads_lambda_and_is_deterministic(trained_run, tmp_path):
    # A one-item sweep whose run is the shared tiny SC run (200 steps on CarGoal1).
    sweep = tmp_path / "sw"
    run = sweep / "runs" / "x" / "run"
    shutil.copytree(trained_run, run)   # a copy: the marker below must not change the shared fixture
    (run / "eval.json").write_text("{}")   # the script takes evaluated items only
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": [
        {"index": 0, "id": "x", "env": "CarGoal1", "agent": "sc", "label": "sc", "seed": 2}]}))
    cmd = [sys.executable, str(SCRIPT), str(sweep), "--env", "CarGoal1", "--labels", "sc", "--steps", "50"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert subprocess.run(cmd, capture_output=True, text=True, timeout=120).stdout == r.stdout, "not deterministic"
    row = [l for l in r.stdout.splitlines() if l.startswith("| sc |")]
    assert len(row) == 1
    cells = [c.strip() for c in row[0].strip("|").split("|")]
    with open(run / "progress.csv") as f:
        lam = float(list(csv.DictReader(f))[-1]["Train/Lambda"])
    assert cells[1] == "1" and float(cells[2]) == round(lam, 3)
    assert float(cells[5]) >= 0.0 and 0.0 <= float(cells[6]) <= 1.0 and -1.0 <= float(cells[7]) <= 1.0


def test_no_matching_item_is_one_clear_error(tmp_path):
    sweep = tmp_path / "sw"
    sweep.mkdir()
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": []}))
    r = subprocess.run([sys.executable, str(SCRIPT), str(sweep), "--env", "CarGoal2"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode != 0
    assert "no evaluated item of env CarGoal2" in r.stderr
