"""The adapters import their targets lazily: usc_testbed works without gymnasium, omnisafe or torch;
where those are installed, the adapters are exercised (skipped otherwise)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import usc_testbed as usc

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_importing_usc_testbed_imports_no_optional_package():
    code = "import sys, usc_testbed; print(sorted(m for m in ('gymnasium', 'torch', 'omnisafe') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_gymnasium_env_without_gymnasium_says_what_is_missing():
    try:
        import gymnasium  # noqa: F401
        pytest.skip("gymnasium is installed")
    except ImportError:
        pass
    with pytest.raises(ImportError, match="needs gymnasium"):
        usc.gymnasium_env("CarGoal1")


def test_gymnasium_env():
    gymnasium = pytest.importorskip("gymnasium")
    env = usc.gymnasium_env("CarGoal1", max_episode_steps=4)
    assert isinstance(env, gymnasium.Env)
    obs, info = env.reset(seed=0)
    out = env.step(env.action_space.sample())
    assert len(out) == 5 and "cost" in out[4]
    from gymnasium.utils.env_checker import check_env
    check_env(env, skip_render_check=True)


def test_omnisafe_cmdp_example():
    pytest.importorskip("omnisafe")
    sys.path.insert(0, str(EXAMPLES))
    import omnisafe_cmdp
    import torch
    env = omnisafe_cmdp.UscCMDP("CarGoal1")
    obs, _ = env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(torch.zeros(2))
    assert obs.shape == (env._env.observation_space.shape[0],) and reward.dtype == torch.float32


def test_ddpg_lagrangian_torch_example_trains_a_few_thousand_steps():
    pytest.importorskip("torch")
    sys.path.insert(0, str(EXAMPLES))
    import ddpg_lagrangian_torch as ex
    s = ex.main(["--env-id", "CarGoal1", "--total-timesteps", "2000", "--learning-starts", "1800", "--num-envs", "2",
                 "--batch-size", "32", "--hidden", "32", "--max-episode-steps", "250", "--seed", "3"])
    assert s["updates"] == 200 and s["episodes"] == 2000 // 250
    assert np.isfinite(s["mean_return"]) and s["lambda"] >= 0.0
