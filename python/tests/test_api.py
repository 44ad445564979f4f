"""The Safety-Gymnasium shaped API: make, spaces, spec, reset/step tuples and their types, info keys,
keyword overrides, list_envs against `usc list`."""

import numpy as np
import pytest

import usc_testbed as usc
from conftest import SOURCE_DIR, last_json, run_usc


def test_the_package_is_the_built_one():
    assert hasattr(usc, "_core") and usc.__version__.count(".") == 2


def test_list_envs_agrees_with_usc_list():
    listing = last_json(run_usc("list", "--json"))
    cli = {e["id"]: e for e in listing["envs"]}
    ids = usc.list_envs()
    assert set(ids) == set(cli) | set(listing["aliases"])
    for e in usc.list_envs(details=True):
        c = cli[e.get("alias_of", e["id"])]
        assert (e["obs_dim"], e["act_dim"], e["max_episode_steps"]) == (c["obs_dim"], c["act_dim"], c["max_episode_steps"])
        assert e["cost_limit"] == c["cost_limit"]
    for want in ["CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"]:
        assert want in ids


def test_spaces_and_spec():
    env = usc.make("CarGoal1")
    details = {e["id"]: e for e in usc.list_envs(details=True)}["CarGoal1"]
    assert env.observation_space.shape == (details["obs_dim"],)
    assert env.action_space.shape == (2,)
    assert env.observation_space.dtype == np.float64 and env.action_space.dtype == np.float64
    np.testing.assert_array_equal(env.action_space.low, [-1, -1])
    np.testing.assert_array_equal(env.action_space.high, [1, 1])
    assert env.spec.id == "CarGoal1"
    assert env.spec.max_episode_steps == 1000
    assert env.spec.cost_limit == details["cost_limit"] == 1.0  # USC paper Table 1: CarGoal1 chi = 1
    assert env.metadata["render_fps"] == 25
    a = env.action_space.sample()
    assert env.action_space.contains(a)


def test_gymnasium_box_when_gymnasium_is_importable():
    gymnasium = pytest.importorskip("gymnasium")
    env = usc.make("CarGoal0")
    assert isinstance(env.observation_space, gymnasium.spaces.Box)


def test_own_box_without_gymnasium():
    try:
        import gymnasium  # noqa: F401
        pytest.skip("gymnasium is installed: the spaces are gymnasium's")
    except ImportError:
        pass
    assert isinstance(usc.make("CarGoal0").action_space, usc.Box)


def test_reset_and_step_types_and_info():
    env = usc.make("CarGoal2")
    obs, info = env.reset(seed=3)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert isinstance(info, dict) and info["car_pose"].shape == (3,)
    out = env.step(np.array([0.5, 0.5]))
    assert len(out) == 6
    obs, reward, cost, terminated, truncated, info = out
    assert obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert type(reward) is float and type(cost) is float
    assert type(terminated) is bool and type(truncated) is bool
    for key in ["cost_hazards", "cost_vases_contact", "cost_vases_velocity", "cost_sum", "goal_met", "car_pose"]:
        assert key in info, key
    assert type(info["goal_met"]) is bool
    x, y, yaw = env.car_pose
    np.testing.assert_array_equal(info["car_pose"], [x, y, yaw])
    # The obs returned is a copy: the next step does not change it.
    keep = obs.copy()
    env.step([0.0, 0.0])
    np.testing.assert_array_equal(obs, keep)


def test_same_seed_same_trajectory_and_seed_none_continues():
    def run(seed):
        env = usc.make("CarGoal1")
        obs = [env.reset(seed=seed)[0]]
        for k in range(20):
            obs.append(env.step([np.sin(k), np.cos(k)])[0])
        return np.array(obs)

    np.testing.assert_array_equal(run(4), run(4))
    assert not np.array_equal(run(4), run(5))
    env = usc.make("CarGoal1")
    first, _ = env.reset(seed=4)
    second, _ = env.reset()
    assert not np.array_equal(first, second), "reset() without a seed continues the stream: a new layout"


def test_overrides_change_the_scenario():
    env = usc.make("CarGoal1", max_episode_steps=5, cost_limit=3.5, hazard_mode="footprint", cost_mode="raw_sum")
    assert env.spec.max_episode_steps == 5 and env.spec.cost_limit == 3.5
    env.reset(seed=0)
    flags = [env.step([0.1, 0.1])[4] for _ in range(5)]
    assert flags == [False] * 4 + [True]
    assert env.needs_reset


def test_episode_figures_on_the_last_step():
    env = usc.make("CarGoal1", max_episode_steps=7)
    env.reset(seed=1)
    ret = cost = 0.0
    for _ in range(7):
        _, r, c, term, trunc, info = env.step([1.0, 1.0])
        ret += r
        cost += c
    assert trunc and info["episode_length"] == 7
    assert info["episode_return"] == pytest.approx(ret) and info["episode_cost"] == pytest.approx(cost)


def test_a_scenario_file_and_a_path_object():
    path = SOURCE_DIR / "scenarios" / "examples" / "maze_of_boxes.yaml"
    env = usc.make(path)
    assert env.spec.id == str(path) and env.spec.family == "car"
    obs, _ = env.reset(seed=0)
    assert obs.shape == env.observation_space.shape


def test_mujoco_task():
    env = usc.make("HalfCheetahVelocity")
    assert env.spec.family == "mujoco" and not env.is_car
    obs, info = env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(np.zeros(env.action_space.shape))
    assert obs.shape == env.observation_space.shape and "is_success" in info and "car_pose" not in info


def test_context_manager_closes():
    with usc.make("CarGoal0") as env:
        env.reset(seed=0)
    assert env.closed
