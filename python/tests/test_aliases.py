"""Safety-Gymnasium's ids make our levels: SafetyCarGoal1-v0 is CarGoal1, with and without overrides."""

import numpy as np

import usc_testbed as usc


def test_safety_gymnasium_ids_make_the_same_levels():
    for level in ["CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"]:
        a, b = usc.make(f"Safety{level}-v0"), usc.make(level)
        oa, _ = a.reset(seed=3)
        ob, _ = b.reset(seed=3)
        assert np.array_equal(oa, ob), level


def test_alias_takes_keyword_overrides():
    env = usc.make("SafetyCarGoal1-v0", max_episode_steps=5)
    env.reset(seed=0)
    for _ in range(5):
        out = env.step(np.zeros(2))
    assert out[4]  # truncated at the fifth step
