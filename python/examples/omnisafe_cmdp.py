#!/usr/bin/env python3
"""usc-testbed levels as an OmniSafe environment (a ``CMDP`` registered with ``env_register``), so any
OmniSafe algorithm trains on them, scenario files included. Needs omnisafe (and so torch).

    PYTHONPATH=build/python:python/examples python3 -c "
    import omnisafe, omnisafe_cmdp
    omnisafe.Agent('PPOLag', 'CarGoal1', custom_cfgs={'train_cfgs': {'total_steps': 20000}}).learn()"

OmniSafe works on torch tensors: actions come in as tensors, observations, rewards and costs go out as
float32 tensors. Time limits are the env's own (truncated), so OmniSafe's TimeLimit wrapper is not
needed; its AutoReset wrapper is.
"""

from typing import Any, ClassVar

import numpy as np
import torch
from omnisafe.envs.core import CMDP, env_register

import usc_testbed as usc


@env_register
class UscCMDP(CMDP):
    """One usc-testbed env (built-in id; a scenario file path works too when added to _support_envs)."""

    _support_envs: ClassVar[list] = usc.list_envs()
    need_auto_reset_wrapper = True
    need_time_limit_wrapper = False
    metadata: ClassVar[dict] = {"render_modes": ["rgb_array"]}
    _num_envs = 1

    def __init__(self, env_id: str, num_envs: int = 1, device: str = "cpu", **kwargs: Any) -> None:
        super().__init__(env_id)
        if num_envs != 1:
            raise ValueError("UscCMDP runs one env; use usc_testbed.VectorEnv for batches")
        self._device = torch.device(device)
        self._env = usc.make(env_id, **kwargs)
        self._observation_space = self._env.observation_space
        self._action_space = self._env.action_space
        self.env_spec_log = {}

    def _tensor(self, x):
        return torch.as_tensor(np.asarray(x, dtype=np.float32), device=self._device)

    def step(self, action: torch.Tensor):
        obs, reward, cost, terminated, truncated, info = self._env.step(action.detach().cpu().numpy().astype(np.float64))
        info["final_observation"] = self._tensor(obs)
        return (self._tensor(obs), self._tensor(reward), self._tensor(cost), torch.as_tensor(terminated),
                torch.as_tensor(truncated), info)

    def reset(self, seed=None, options=None):
        obs, info = self._env.reset(seed=seed, options=options)
        return self._tensor(obs), info

    @property
    def max_episode_steps(self) -> int:
        return self._env.spec.max_episode_steps

    def set_seed(self, seed: int) -> None:
        self.reset(seed=seed)

    def sample_action(self) -> torch.Tensor:
        return self._tensor(self._action_space.sample())

    def spec_log(self, logger) -> None:
        pass

    def render(self):
        return self._env.render()

    def close(self) -> None:
        self._env.close()
