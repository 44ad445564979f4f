"""docs/log/scripts/actor_gradients.py: the critics' action gradients at the policy's states, on the shared tiny run."""

import csv

import numpy as np

from sweep_scripts import deterministic_row, empty_sweep, load_script, one_item_sweep, run_script


def test_central_differences_match_the_analytic_gradient():
    mod = load_script("actor_gradients")
    S = np.zeros((3, 4))
    A = np.array([[0.1, -0.2], [0.5, 0.3], [-0.9, 0.8]])
    f = lambda s, a: 2.0 * a[:, 0] ** 2 - 3.0 * a[:, 1] + a[:, 0] * a[:, 1]
    g = mod.action_gradients(f, S, A, 1e-3)
    want = np.stack([4.0 * A[:, 0] + A[:, 1], -3.0 + A[:, 0]], axis=1)
    np.testing.assert_allclose(g, want, atol=1e-8)


def test_a_sweep_row_reads_lambda_and_is_deterministic(trained_run, tmp_path):
    sweep, run = one_item_sweep(tmp_path, trained_run)   # its run: the shared tiny SC run (200 steps on CarGoal1)
    args = (sweep, "--env", "CarGoal1", "--labels", "sc", "--steps", "50")
    cells = deterministic_row("actor_gradients", args, "sc")
    with open(run / "progress.csv") as f:
        lam = float(list(csv.DictReader(f))[-1]["Train/Lambda"])
    assert cells[1] == "1" and float(cells[2]) == round(lam, 3)
    assert float(cells[5]) >= 0.0 and 0.0 <= float(cells[6]) <= 1.0 and -1.0 <= float(cells[7]) <= 1.0


def test_no_matching_item_is_one_clear_error(tmp_path):
    r = run_script("actor_gradients", empty_sweep(tmp_path), "--env", "CarGoal2", timeout=60)
    assert r.returncode != 0
    assert "no evaluated item of env CarGoal2" in r.stderr
