"""Shared fixtures: the `usc` program of the same build (the CLI the module must agree with) and one
tiny trained run. ctest sets USC_BINARY_DIR and PYTHONPATH; run by hand from the repository root:
PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("USC_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY_DIR = Path(os.environ.get("USC_BINARY_DIR", SOURCE_DIR / "build"))
USC = BINARY_DIR / "usc"

# The settings of the CLI suites' small runs: a few hundred steps, small networks.
SMALL_RUN = ["--set", "agent.actor_hidden=[16,16]", "--set", "agent.critic_hidden=[16,16]", "--set", "agent.batch=32",
             "--set", "agent.warmup_steps=50", "--set", "agent.update_after=50", "--set", "train.max_episode_steps=100",
             "--set", "train.eval_every=150", "--set", "train.eval_episodes=1", "--set", "train.log_every=50",
             "--set", "train.checkpoint_every=100", "--set", "train.progress=none"]


def run_usc(*args, cwd=None, check=True):
    """Runs build/usc; returns the CompletedProcess (text). check: fail the test on a non-zero exit."""
    assert USC.exists(), f"{USC} is missing: build the `usc` target first"
    r = subprocess.run([str(USC), *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, f"usc {' '.join(map(str, args))} failed:\n{r.stderr}"
    return r


def last_json(r):
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="session")
def trained_run(tmp_path_factory):
    """A 200-step SC run on CarGoal1 (seconds): a real run folder for load_policy / load_cost_critic."""
    d = tmp_path_factory.mktemp("run") / "sc"
    run_usc("train", "--env", "CarGoal1", "--agent", "sc", "--steps", 200, "--seed", 2, "--out", d, *SMALL_RUN)
    return d
