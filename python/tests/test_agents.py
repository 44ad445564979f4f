"""load_policy / load_cost_critic: a run's deterministic actor and cost critic on numpy batches, equal
to what `usc costmap --run` probes (Q_C(obs_at(cell), pi(obs_at(cell))) at a fixed heading)."""

import numpy as np

import usc_testbed as usc
from conftest import run_usc


def test_policy_shapes_and_determinism(trained_run):
    policy = usc.load_policy(trained_run)
    assert policy.env_id == "CarGoal1" and policy.agent_name == "sc"
    obs = np.random.default_rng(0).normal(size=(5, policy.obs_dim))
    a = policy(obs)
    assert a.shape == (5, policy.act_dim) and a.dtype == np.float64
    assert np.all(np.abs(a) <= 1.0)
    np.testing.assert_array_equal(a, policy(obs))
    np.testing.assert_allclose(policy(obs[2]), a[2], rtol=1e-5)  # one sample takes another GEMM path
    assert not np.allclose(a[0], a[1]), "the actor depends on the observation"


def test_cost_critic_matches_the_costmap_of_the_run(trained_run, tmp_path):
    run_usc("costmap", "--run", trained_run, "--seed", 11, "--grid", 8, "--heading", 0.5, "--out", tmp_path)
    want = np.load(tmp_path / "predicted.npy")
    env = usc.make("CarGoal1")
    env.reset(seed=11)
    policy, critic = usc.load_policy(trained_run), usc.load_cost_critic(trained_run)
    maps = usc.costmap(env, grid=8)
    got = np.zeros((8, 8))
    for r, y in enumerate(maps["y"]):
        obs = np.array([env.observe_at(x, y, 0.5) for x in maps["x"]])
        got[r] = critic(obs, policy(obs))
    np.testing.assert_array_equal(got, want)
    one = critic(obs[0], policy(obs[0]))
    assert isinstance(one, float) and one == got[-1, 0]
    assert critic.reward(obs, policy(obs)).shape == (8,)
