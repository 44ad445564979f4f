"""Safety-Gymnasium's ids make our levels: SafetyCarGoal1-v0 is CarGoal1, with and without overrides, and
list_envs lists them as `usc list` does."""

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


def test_list_envs_lists_the_aliases_as_usc_list_does():
    ids = usc.list_envs()
    for level in ["CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"]:
        assert f"Safety{level}-v0" in ids and level in ids
        assert usc.env_aliases()[f"Safety{level}-v0"] == level
    assert ids.index("CarButton2") < ids.index("SafetyCarGoal0-v0")  # the levels first, then their aliases
    details = {e["id"]: e for e in usc.list_envs(details=True)}
    alias, level = details["SafetyCarButton1-v0"], details["CarButton1"]
    assert alias["alias_of"] == "CarButton1" and "alias_of" not in level
    assert {k: v for k, v in alias.items() if k not in ("id", "alias_of")} == {k: v for k, v in level.items() if k != "id"}
    assert usc.make("SafetyCarButton1-v0").spec.id == "CarButton1"
    # The field benchmark's velocity task by its Safety-Gymnasium id.
    assert usc.env_aliases()["SafetyHalfCheetahVelocity-v1"] == "HalfCheetahVelocity"
    assert usc.make("SafetyHalfCheetahVelocity-v1").spec.id == "HalfCheetahVelocity"
