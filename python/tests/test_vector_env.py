"""VectorEnv: batches equal N single envs seeded seed + i, whatever the thread count; the autoreset
modes same_step (final_obs / final_info), next_step and disabled (reset_mask)."""

import numpy as np
import pytest

import usc_testbed as usc


def actions_for(k, n):
    rng = np.random.default_rng(100 + k)
    return rng.uniform(-1, 1, size=(n, 2))


@pytest.mark.parametrize("threads", [1, 2])
def test_vector_env_equals_single_envs(threads):
    n, steps = 3, 40
    vec = usc.VectorEnv("CarGoal1", n, seed=7, num_threads=threads)
    assert vec.num_envs == n and vec.observation_space.shape == (n,) + vec.single_observation_space.shape
    obs, infos = vec.reset()
    assert obs.shape == (n,) + vec.single_observation_space.shape and obs.dtype == np.float64
    singles = [usc.make("CarGoal1") for _ in range(n)]
    for i, e in enumerate(singles):
        np.testing.assert_array_equal(obs[i], e.reset(seed=7 + i)[0])
    for k in range(steps):
        a = actions_for(k, n)
        obs, rew, cost, term, trunc, infos = vec.step(a)
        assert rew.shape == (n,) and cost.shape == (n,) and term.dtype == np.bool_ and trunc.dtype == np.bool_
        for i, e in enumerate(singles):
            o, r, c, t, tr, info = e.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert (rew[i], cost[i], term[i], trunc[i]) == (r, c, t, tr)
            assert infos["cost_hazards"][i] == info["cost_hazards"]
            np.testing.assert_array_equal(infos["car_pose"][i], info["car_pose"])


def test_reset_seed_and_none():
    vec = usc.VectorEnv("CarGoal0", 2, seed=0)
    a, _ = vec.reset(seed=9)
    b, _ = vec.reset(seed=9)
    c, _ = vec.reset()
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    np.testing.assert_array_equal(a[1], usc.make("CarGoal0").reset(seed=10)[0])


def run_singles_over_an_episode_end(steps, length):
    """Single envs seeded 1 + i stepped `steps` times with episodes of `length`: the expected values."""
    e = usc.make("CarGoal1", max_episode_steps=length)
    e.reset(seed=1)
    last = None
    for k in range(steps):
        last = e.step(actions_for(k, 1)[0])
    first_of_next, _ = e.reset()
    return last, first_of_next, e.step(actions_for(steps + 1, 1)[0])[0]


def test_same_step_autoreset():
    L = 5
    vec = usc.VectorEnv("CarGoal1", 1, seed=1, autoreset="same_step", max_episode_steps=L)
    vec.reset()
    for k in range(L - 1):
        _, _, _, term, trunc, infos = vec.step(actions_for(k, 1))
        assert not (term[0] or trunc[0]) and "final_obs" not in infos
    obs, rew, cost, term, trunc, infos = vec.step(actions_for(L - 1, 1))
    last, first_of_next, _ = run_singles_over_an_episode_end(L, L)
    assert trunc[0] and infos["_final_obs"][0]
    np.testing.assert_array_equal(infos["final_obs"][0], last[0])   # the finished episode's last obs
    np.testing.assert_array_equal(obs[0], first_of_next)            # already the next episode's first
    assert rew[0] == last[1] and cost[0] == last[2]
    assert infos["final_info"]["episode_length"][0] == L and infos["_episode"][0]
    assert infos["final_info"]["cost_hazards"][0] == last[5]["cost_hazards"]


def test_next_step_autoreset():
    L = 5
    vec = usc.VectorEnv("CarGoal1", 1, seed=1, autoreset="next_step", max_episode_steps=L)
    vec.reset()
    for k in range(L):
        obs, rew, cost, term, trunc, infos = vec.step(actions_for(k, 1))
    last, first_of_next, _ = run_singles_over_an_episode_end(L, L)
    assert trunc[0] and "final_obs" not in infos
    np.testing.assert_array_equal(obs[0], last[0])
    obs, rew, cost, term, trunc, infos = vec.step(np.full((1, 2), 0.7))  # ignored: this step resets
    np.testing.assert_array_equal(obs[0], first_of_next)
    assert (rew[0], cost[0], term[0], trunc[0]) == (0.0, 0.0, False, False)


def test_disabled_autoreset_needs_reset_mask():
    vec = usc.VectorEnv("CarGoal1", 2, seed=1, autoreset="disabled", max_episode_steps=3)
    vec.reset()
    for k in range(3):
        _, _, _, _, trunc, _ = vec.step(actions_for(k, 2))
    assert trunc.all()
    with pytest.raises(RuntimeError, match="reset_mask"):
        vec.step(actions_for(9, 2))
    vec.reset(options={"reset_mask": np.array([True, True])})
    vec.step(actions_for(9, 2))


def test_step_accepts_float32_and_lists():
    vec = usc.VectorEnv("CarGoal0", 2, seed=0)
    vec.reset()
    vec.step(np.zeros((2, 2), dtype=np.float32))
    vec.step([[0, 0], [1, 1]])


def test_step_releases_the_gil_and_refuses_a_second_thread():
    """With a 10 s switch interval a thread holding the GIL keeps it, so the main thread runs while the
    worker is busy stepping only if VectorEnv.step releases the GIL. The main thread's own step on the
    same vector env meanwhile is refused (RuntimeError), not a data race."""
    import sys
    import threading
    import time

    vec = usc.VectorEnv("CarGoal2", 64, seed=0, num_threads=1)
    vec.reset()
    actions = np.zeros((64, 2))
    started, checked, done = threading.Event(), threading.Event(), threading.Event()

    def worker():
        started.set()
        for _ in range(400):  # until the main thread has seen enough (bounded without a release)
            if checked.is_set():
                break
            vec.step(actions)
        done.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(10.0)
    try:
        t = threading.Thread(target=worker)
        t.start()
        started.wait()
        ran_meanwhile, refused = 0, None
        while not done.is_set():
            if refused is None:
                try:
                    vec.step(actions)
                    refused = False
                except RuntimeError as e:
                    refused = "another thread" in str(e)
            ran_meanwhile += 1
            if ran_meanwhile >= 5:
                checked.set()
            time.sleep(0)  # hands the GIL back to the worker when it wants it
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert ran_meanwhile >= 5
    assert refused is True
