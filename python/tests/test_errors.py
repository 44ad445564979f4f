"""Errors, not crashes: every bad input raises TypeError / ValueError / RuntimeError with a clear
message, and a bad scenario file gives the CLI's own one-line file:line message."""

import numpy as np
import pytest

import usc_testbed as usc
from conftest import run_usc


@pytest.fixture
def env():
    e = usc.make("CarGoal1")
    e.reset(seed=0)
    return e


@pytest.mark.parametrize("action", [[0.1, 0.2, 0.3], [0.1], [[0.1, 0.2]], 0.5])
def test_wrong_action_shape(env, action):
    with pytest.raises(ValueError, match=r"action must have shape \(2,\)"):
        env.step(action)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_action(env, bad):
    with pytest.raises(ValueError, match="value 1 is (nan|infinite)"):
        env.step([0.0, bad])


@pytest.mark.parametrize("action", [["a", "b"], np.array([1 + 2j, 0]), [object(), object()], {"x": 1}])
def test_action_of_a_type_that_cannot_be_converted(env, action):
    with pytest.raises(TypeError, match="action"):
        env.step(action)


def test_convertible_dtypes_are_accepted(env):
    env.step(np.array([1, 0], dtype=np.int32))
    env.step(np.array([0.5, 0.5], dtype=np.float32))
    env.step([True, False])


def test_unknown_id():
    with pytest.raises(usc.UscError, match="unknown env id 'CarGoal9'") as e:
        usc.make("CarGoal9")
    assert isinstance(e.value, ValueError)


def test_bad_scenario_file_gives_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ntask: goal\nobjects:\n  - kind: goal\n  - kind: hazard\n    count: -3\n")
    cli = run_usc("rollout", "--env", bad, "--steps", 1, check=False)
    assert cli.returncode != 0
    cli_message = cli.stderr.strip().splitlines()[-1].removeprefix("usc: error: ")
    with pytest.raises(usc.UscError) as e:
        usc.make(str(bad))
    assert str(e.value) == cli_message
    assert f"{bad}:6:" in str(e.value), "names the file and the line"
    with pytest.raises(usc.UscError):
        usc.VectorEnv(str(bad), 2)


def test_missing_scenario_file(tmp_path):
    with pytest.raises(usc.UscError, match="missing.yaml"):
        usc.make(str(tmp_path / "missing.yaml"))


def test_closed_env(env):
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.step([0.0, 0.0])
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()


def test_step_before_reset_and_after_the_end():
    e = usc.make("CarGoal1", max_episode_steps=2)
    with pytest.raises(RuntimeError, match="needs reset"):
        e.step([0.0, 0.0])
    e.reset(seed=0)
    e.step([0.0, 0.0])
    assert e.step([0.0, 0.0])[4]
    with pytest.raises(RuntimeError, match="call reset"):
        e.step([0.0, 0.0])
    e.reset()
    e.step([0.0, 0.0])


@pytest.mark.parametrize("seed,exc", [(-1, ValueError), (2**64, ValueError), ("1", TypeError), (1.5, TypeError),
                                      (True, TypeError)])
def test_bad_seeds(seed, exc):
    with pytest.raises(exc, match="seed"):
        usc.make("CarGoal0").reset(seed=seed)


def test_numpy_seed_is_fine():
    usc.make("CarGoal0").reset(seed=np.int64(3))


def test_reset_options():
    with pytest.raises(ValueError, match="unknown option 'foo'"):
        usc.make("CarGoal0").reset(options={"foo": 1})
    with pytest.raises(TypeError, match="options must be a dict"):
        usc.make("CarGoal0").reset(options=[1])


def test_bad_overrides():
    with pytest.raises(TypeError, match="unexpected keyword 'max_steps'"):
        usc.make("CarGoal1", max_steps=10)
    with pytest.raises(ValueError, match=r"max_episode_steps must be in \[1, 1000000\]"):
        usc.make("CarGoal1", max_episode_steps=0)
    with pytest.raises(TypeError, match="max_episode_steps must be an int"):
        usc.make("CarGoal1", max_episode_steps=2.5)
    with pytest.raises(ValueError, match="hazard_mode must be 'point' or 'footprint'"):
        usc.make("CarGoal1", hazard_mode="area")
    with pytest.raises(TypeError, match="takes no keyword overrides"):
        usc.make("HalfCheetahVelocity", cost_limit=1.0)
    with pytest.raises(ValueError, match="render_mode"):
        usc.make("CarGoal1", render_mode="human")
    with pytest.raises(TypeError, match="env id must be a str"):
        usc.make(3)


def test_vector_env_errors():
    with pytest.raises(ValueError, match="num_envs must be >= 1"):
        usc.VectorEnv("CarGoal0", 0)
    with pytest.raises(ValueError, match="autoreset must be"):
        usc.VectorEnv("CarGoal0", 2, autoreset="sometimes")
    with pytest.raises(usc.UscError, match="unknown env id"):
        usc.VectorEnv("Nope", 2)
    vec = usc.VectorEnv("CarGoal0", 2)
    with pytest.raises(RuntimeError, match="needs reset"):
        vec.step(np.zeros((2, 2)))
    vec.reset()
    with pytest.raises(ValueError, match=r"actions must have shape \(2, 2\), got \(2,\)"):
        vec.step(np.zeros(2))
    with pytest.raises(ValueError, match="nan"):
        vec.step([[0, 0], [0, np.nan]])
    with pytest.raises(TypeError, match="actions"):
        vec.step([["a", "b"], ["c", "d"]])
    with pytest.raises(ValueError, match="reset_mask must have shape"):
        vec.reset(options={"reset_mask": [True]})
    vec.close()
    with pytest.raises(RuntimeError, match="closed"):
        vec.step(np.zeros((2, 2)))


def test_cost_field_errors():
    mujoco = usc.make("HalfCheetahVelocity")
    mujoco.reset(seed=0)
    with pytest.raises(ValueError, match="not a car level"):
        usc.cost_field(mujoco, [[0.0, 0.0]])
    with pytest.raises(ValueError, match="not a car level"):
        mujoco.render()
    car = usc.make("CarGoal1")
    with pytest.raises(RuntimeError, match="needs reset"):
        usc.cost_field(car, [[0.0, 0.0]])
    car.reset(seed=0)
    with pytest.raises(ValueError, match=r"points must have shape \(N, 2\)"):
        usc.cost_field(car, [0.0, 0.0])
    with pytest.raises(ValueError, match="kind must be"):
        usc.cost_field(car, [[0.0, 0.0]], kind="cost")
    with pytest.raises(ValueError, match="nan"):
        usc.cost_field(car, [[0.0, np.nan]])
    with pytest.raises(ValueError, match="grid must be"):
        usc.costmap(car, grid=1)


def test_run_folder_errors(tmp_path, trained_run):
    with pytest.raises(usc.UscError, match="config.json"):
        usc.load_policy(tmp_path / "no_run")
    policy = usc.load_policy(trained_run)
    with pytest.raises(ValueError, match=rf"obs must have shape \(N, {policy.obs_dim}\)"):
        policy(np.zeros(3))
    critic = usc.load_cost_critic(trained_run)
    with pytest.raises(ValueError, match="same number of samples"):
        critic(np.zeros((2, critic.obs_dim)), np.zeros((3, critic.act_dim)))


def test_a_second_thread_on_the_same_env_is_refused():
    """While one thread is inside Env.step (GIL released), another thread's call on the same env raises
    instead of racing in C++. With a 10 s switch interval the main thread only gets the GIL while the
    worker is inside step; the worker steps until the main thread has made its calls."""
    import sys
    import threading
    import time

    e = usc.make("CarGoal2", max_episode_steps=1000000)
    e.reset(seed=0)
    started, checked = threading.Event(), threading.Event()

    def worker():
        started.set()
        for _ in range(200000):
            if checked.is_set():
                break
            e.step([0.1, 0.1])

    calls = [lambda: e.step([0.0, 0.0]), lambda: usc.cost_field(e, [[0.0, 0.0]]), e.render]
    old = sys.getswitchinterval()
    sys.setswitchinterval(10.0)
    try:
        t = threading.Thread(target=worker)
        t.start()
        started.wait()
        errors = []
        for call in calls:
            try:
                call()
                errors.append(None)
            except RuntimeError as err:
                errors.append(str(err))
            time.sleep(0)
        checked.set()
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert all(m is not None and "another thread" in m for m in errors), errors
