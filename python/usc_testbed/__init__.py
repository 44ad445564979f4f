"""usc-testbed from Python: the car levels and MuJoCo tasks with Safety-Gymnasium conventions, a
thread-parallel vector env, the exact hazard cost field, and trained runs' actors and cost critics.

    import usc_testbed as usc
    env = usc.make("CarGoal1")                      # or a scenario file: usc.make("my_level.yaml")
    obs, info = env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(env.action_space.sample())

See docs/python.md.
"""

from ._core import UscError, __version__, cost_field, costmap
from .agents import CostCritic, Policy, load_cost_critic, load_policy
from .env import Env, EnvSpec, env_aliases, list_envs, make
from .gymnasium_adapter import gymnasium_env
from .spaces import Box
from .vector import VectorEnv

__all__ = [
    "Box", "CostCritic", "Env", "EnvSpec", "Policy", "UscError", "VectorEnv", "__version__", "cost_field", "costmap",
    "env_aliases", "gymnasium_env", "list_envs", "load_cost_critic", "load_policy", "make",
]
