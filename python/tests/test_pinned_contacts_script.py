"""docs/log/scripts/pinned_contacts.py: the steps a cost part is active, and those the car stands still against an object."""

from sweep_scripts import deterministic_row, empty_sweep, evaluated_item_sweep, load_script, run_script


def test_pinned_steps_are_active_steps_with_a_move_below_the_threshold():
    mod = load_script("pinned_contacts")
    poses = [(0, 0, 0), (0.5, 0, 0), (0.5, 0.0005, 1.0), (0.5, 0.0005, 2.0), (0.5, 1.0, 0)]   # moves 0.5, 5e-4, 0, ~1
    assert mod.pinned_figures([True, True, False, True], poses, 1e-3) == (3, 1)
    assert mod.pinned_figures([False, True, True, False], poses, 1e-3) == (2, 2)   # turning in place is pinned


def test_a_row_from_replayed_episodes_and_a_part_the_env_lacks(trained_run, tmp_path):
    sweep, _, rows = evaluated_item_sweep(tmp_path, trained_run, 2)
    cells = deterministic_row("pinned_contacts", (sweep, "--env", "CarGoal1", "--part", "cost_hazards"), "sc")
    assert cells[1] == "2"   # both episodes replayed
    assert float(cells[2]) == sum(float(r["cost"]) for r in rows) / 2   # CarGoal1's cost is its hazards
    assert float(cells[3]) == float(cells[2]) and 0 <= float(cells[4]) <= float(cells[3])
    r = run_script("pinned_contacts", sweep, "--env", "CarGoal1")   # default part: cost_buttons
    assert r.returncode != 0 and "CarGoal1 reports no 'cost_buttons' in its info" in r.stderr


def test_no_matching_item_is_one_clear_error(tmp_path):
    r = run_script("pinned_contacts", empty_sweep(tmp_path), "--env", "CarButton1", timeout=60)
    assert r.returncode != 0 and "no evaluated item of env CarButton1" in r.stderr
