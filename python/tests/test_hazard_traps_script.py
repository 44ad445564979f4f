"""docs/log/scripts/hazard_traps.py: evaluation episodes spent in a hazard, replayed, with what the critics say there."""

import numpy as np
import pytest

from sweep_scripts import empty_sweep, evaluated_item_sweep, load_script, rewrite_first_cost, run_script


def test_trap_figures_the_cost_to_go_and_the_action_grid():
    mod = load_script("hazard_traps")
    Episode = load_script("policy_rollout").Episode
    ep = Episode(costs=[0, 0, 1, 1, 0, 1],
                     poses=[(0, 0, 0), (1, 0, 0), (1, 1, 0), (1, 3, 0), (4, 7, 0), (4, 8, 0), (4, 13, 0)])
    assert mod.trap_figures(ep) == (3, 3, pytest.approx(2.0 + 5.0 + 5.0))   # the moves of steps 3, 4 and 6
    assert mod.trap_figures(Episode(costs=[0, 0], poses=[(0, 0, 0)] * 3)) is None
    np.testing.assert_allclose(load_script("policy_rollout").cost_to_go([1.0, 0.0, 1.0], 0.5), [1.25, 0.5, 1.0])
    g = mod.action_grid(3, 2)
    assert g.shape == (9, 2) and g.min() == -1.0 and g.max() == 1.0 and len({tuple(r) for r in g}) == 9


def test_objective_range_and_the_actors_shortfall():
    mod = load_script("hazard_traps")

    class Critic:   # Q_C = a0, Q_R = 2 a0 + a1: with λ = 1 the objective is a0 + a1
        def __call__(self, S, A):
            return A[:, 0]

        def reward(self, S, A):
            return 2.0 * A[:, 0] + A[:, 1]

    spread, shortfall = mod.objective_figures(Critic(), 1.0, [np.zeros(4)], [np.zeros(2)], mod.action_grid(5, 2))
    assert spread == pytest.approx(4.0) and shortfall == pytest.approx(2.0)   # best (1, 1): 2, at (0, 0): 0


def test_the_replay_agrees_with_usc_eval_and_a_disagreement_is_one_error(trained_run, tmp_path):
    sweep, run, rows = evaluated_item_sweep(tmp_path, trained_run, 3)
    costly = sum(float(r["cost"]) > 0 for r in rows)
    r = run_script("hazard_traps", sweep, "--env", "CarGoal1", "--min-cost", "0", "--grid", "3")
    assert r.returncode == 0, r.stderr   # every replay gave eval.csv's cost
    assert f"sc {costly} of 3" in r.stdout
    assert sum(l.startswith("| sc |") for l in r.stdout.splitlines()) == costly
    rewrite_first_cost(run, rows, "999")
    r = run_script("hazard_traps", sweep, "--env", "CarGoal1", "--min-cost", "500")
    assert r.returncode != 0 and "episode 0: the replay costs" in r.stderr and "eval.csv says 999" in r.stderr


def test_no_matching_item_is_one_clear_error(tmp_path):
    r = run_script("hazard_traps", empty_sweep(tmp_path), "--env", "CarGoal2", timeout=60)
    assert r.returncode != 0 and "no evaluated item of env CarGoal2" in r.stderr
