"""A trained run's deterministic actor and cost critic as numpy functions.

The agent is the one `usc eval` uses: RUN/agent.bin when the run completed, else the newest good
checkpoint. Batches are (N, dim) arrays; a single (dim,) sample gives a single result.
"""

import os

import numpy as np

from . import _core


class _RunFunction:
    def __init__(self, run_dir):
        self._agent = _core.RunAgent(os.fspath(run_dir))
        self.run_dir = os.fspath(run_dir)
        self.env_id = self._agent.env_id
        self.agent_name = self._agent.agent_name
        self.agent_file = self._agent.agent_file
        self.obs_dim = self._agent.obs_dim
        self.act_dim = self._agent.act_dim
        self.cost_limit = self._agent.cost_limit

    def __repr__(self):
        return f"<usc_testbed.{type(self).__name__} {self.agent_name} on {self.env_id} from {self.agent_file}>"


class Policy(_RunFunction):
    """obs (N, obs_dim) or (obs_dim,) -> the deterministic action, float64, in [-1, 1]."""

    def __call__(self, obs):
        return self._agent.policy(obs)


class CostCritic(_RunFunction):
    """(obs, act) -> Q_C, the critic's expected discounted cost: (N,) for batches, a float for one sample."""

    def __call__(self, obs, act):
        q = self._agent.cost_values(obs, act)
        return float(q[0]) if np.ndim(obs) == 1 and np.ndim(act) == 1 else q

    def reward(self, obs, act):
        """Q_R, the reward critic, in the same shapes."""
        q = self._agent.reward_values(obs, act)
        return float(q[0]) if np.ndim(obs) == 1 and np.ndim(act) == 1 else q


def load_policy(run_dir):
    """A run folder's deterministic actor as a callable obs -> action."""
    return Policy(run_dir)


def load_cost_critic(run_dir):
    """A run folder's cost critic as a callable (obs, act) -> Q_C."""
    return CostCritic(run_dir)
