"""docs/log/scripts/cost_critic_bias.py: a cost critic against the discounted cost its policy pays, on replayed episodes."""

import json

import numpy as np
import pytest

import usc_testbed as usc
from sweep_scripts import deterministic_row, empty_sweep, evaluated_item_sweep, load_script, rewrite_first_cost, \
    run_script


def test_item_figures_are_the_critic_and_the_paid_cost_on_the_replayed_episodes(trained_run, tmp_path):
    sweep, run, rows = evaluated_item_sweep(tmp_path, trained_run, 2)
    mod = load_script("cost_critic_bias")
    f = mod.item_figures(str(run), "CarGoal1", rows, 1e9)
    gamma = json.loads((run / "config.json").read_text())["config"]["agent"]["gamma_cost"]
    assert f["gamma"] == gamma
    # The same figures by hand: the two episodes rolled out again, the critic at every state.
    ro = load_script("policy_rollout")
    policy, critic = usc.load_policy(str(run)), usc.load_cost_critic(str(run))
    q, paid = [], []
    for r in rows:
        ep = ro.rollout("CarGoal1", policy, int(r["seed"]), int(r["length"]))[0]
        q.extend(critic(np.asarray(ep.obs, dtype=np.float64), np.asarray(ep.actions, dtype=np.float64)))
        paid.extend(ro.cost_to_go(ep.costs, gamma))
    assert f["q_all"] == pytest.approx(np.mean(q)) and f["paid_all"] == pytest.approx(np.mean(paid))
    assert ("contrast" in f) == any(float(r["cost"]) > 0 for r in rows)


def test_a_row_per_label_and_a_replay_disagreement_is_one_error(trained_run, tmp_path):
    sweep, run, rows = evaluated_item_sweep(tmp_path, trained_run, 2)
    cells = deterministic_row("cost_critic_bias", (sweep, "--env", "CarGoal1", "--episodes", "2"), "sc")
    assert cells[1] == "1"   # one seed
    rewrite_first_cost(run, rows, "999")
    r = run_script("cost_critic_bias", sweep, "--env", "CarGoal1")
    assert r.returncode != 0 and "episode 0: the replay costs" in r.stderr and "eval.csv says 999" in r.stderr


def test_no_matching_item_is_one_clear_error(tmp_path):
    r = run_script("cost_critic_bias", empty_sweep(tmp_path), "--env", "CarGoal2", timeout=60)
    assert r.returncode != 0 and "no evaluated item of env CarGoal2" in r.stderr


def test_the_row_gives_the_contrast_per_seed_its_mean_and_the_pooled_ratio():
    mod = load_script("cost_critic_bias")
    g = [dict(gamma=0.99, q_all=1.0, paid_all=2.0, q_costly=3.0, paid_costly=6.0, contrast=0.5),    # (3-1)/(6-2)
         dict(gamma=0.99, q_all=1.0, paid_all=1.0),                                             # no costly state
         dict(gamma=0.99, q_all=0.0, paid_all=1.0, q_costly=1.5, paid_costly=1.5, contrast=3.0)]  # 1.5/0.5: few
    cells = [c.strip() for c in mod.summary_row("sc", g).strip("|").split("|")]
    assert cells[0:3] == ["sc", "3", "0.99"]
    assert cells[7] == "1.75"          # the mean of 0.5 and 3.0: the fragile seed doubles it
    assert cells[8] == "0.78"          # pooled: mean(2, 1.5) / mean(4, 0.5) = 1.75 / 2.25
    assert cells[9] == "0.50, –, 3.00"
    assert cells[10] == "2"
