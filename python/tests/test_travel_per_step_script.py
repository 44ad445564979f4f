"""docs/log/scripts/travel_per_step.py: a trained car's travel per env step and its cost critic's look-ahead distance."""

import pytest

from sweep_scripts import deterministic_row, empty_sweep, load_script, one_item_sweep, run_script


def test_mean_travel_is_per_step_within_episodes_never_across_a_reset():
    mod = load_script("travel_per_step")
    # Steps of 3-4-5 (length 5) and 0.5 in the first episode; the jump to the second episode's start is no step.
    first = [(0.0, 0.0, 0.3), (3.0, 4.0, 0.1), (3.0, 4.5, 0.0)]
    second = [(10.0, 10.0, 0.0), (10.0, 11.0, 0.0)]
    assert mod.mean_travel([first, second]) == pytest.approx((5.0 + 0.5 + 1.0) / 3)
    assert mod.mean_travel([[(1.0, 1.0, 0.0)]]) == 0.0   # no step taken


def test_a_sweep_row_is_its_runs_travel_and_the_horizons_follow(trained_run, tmp_path):
    sweep, _ = one_item_sweep(tmp_path, trained_run)
    args = (sweep, "--env", "CarGoal1", "--steps", "80")
    cells = deterministic_row("travel_per_step", args, "sc")
    m = float(cells[2])
    assert cells[1] == "1" and cells[3] == f"{m:.4f} / {m:.4f}"   # one seed: min = max = mean
    assert 0.0 < m < 0.1   # the car moves, and by less than 0.1 m per env step
    assert [float(c) for c in cells[4:7]] == pytest.approx([m * 10, m * 20, m * 100], abs=0.006)


def test_no_matching_item_is_one_clear_error(tmp_path):
    r = run_script("travel_per_step", empty_sweep(tmp_path), "--env", "CarGoal2", timeout=60)
    assert r.returncode != 0
    assert "no evaluated item of env CarGoal2" in r.stderr
