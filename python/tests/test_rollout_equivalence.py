"""The module steps the very same env as the CLI: a replayed action sequence gives `usc rollout`'s
trajectory hash (FNV-1a over every observation, reward, cost and flag, common/hash.h) and return."""

import struct

import numpy as np
import pytest

import usc_testbed as usc
from conftest import last_json, run_usc

FNV_OFFSET, FNV_PRIME, MASK = 0xCBF29CE484222325, 0x100000001B3, (1 << 64) - 1


def fnv1a(h, data):
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & MASK
    return h


def f64s(values):
    return np.ascontiguousarray(values, dtype="<f8").tobytes()


@pytest.mark.parametrize("env_id,steps", [("CarGoal1", 1100), ("CarButton1", 300)])
def test_replayed_actions_give_the_rollout_hash(tmp_path, env_id, steps):
    actions = np.random.default_rng(11).uniform(-1.0, 1.0, size=(steps, 2))
    csv = tmp_path / "actions.csv"
    csv.write_text("".join(f"{a:.17g},{b:.17g}\n" for a, b in actions))
    cli = last_json(run_usc("rollout", "--env", env_id, "--seed", 5, "--steps", steps, "--actions", csv, "--json"))

    env = usc.make(env_id)
    obs, _ = env.reset(seed=5)
    h = fnv1a(FNV_OFFSET, f64s(obs))
    total, episodes = 0.0, 1
    for i, a in enumerate(actions):
        obs, reward, cost, terminated, truncated, _ = env.step(a)
        h = fnv1a(h, f64s(obs) + f64s([reward, cost]) + struct.pack("<Q", int(terminated) | 2 * int(truncated)))
        total += reward
        if (terminated or truncated) and i + 1 < steps:
            obs, _ = env.reset()
            h = fnv1a(h, f64s(obs))
            episodes += 1
    assert episodes == cli["episodes"]
    assert f"{h:016x}" == cli["hash"]
    assert total == pytest.approx(cli["return"], abs=1e-9)
