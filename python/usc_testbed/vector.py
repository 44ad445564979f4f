"""``num_envs`` envs stepped in parallel by C++ threads (testbed/core/vector_env.h), with the GIL released.

Batches are numpy arrays with one env per row. Autoreset modes (Gymnasium's names):

- ``same_step`` (default, as Safety-Gymnasium's vector envs): an env whose episode ends is reset within
  the same ``step``; ``obs[i]`` is the new episode's first observation, ``infos["final_obs"][i]`` the
  finished one's last, ``infos["final_info"]`` the finished step's info (masks ``_final_obs``,
  ``_final_info``).
- ``next_step`` (Gymnasium >= 1.0): the step that ends an episode returns its last observation; the next
  ``step`` resets that env instead, ignores its action and reports reward 0, cost 0 and no flags.
- ``disabled``: nothing is reset; ``reset(options={"reset_mask": mask})`` resets the envs in ``mask``.
"""

from . import _core
from .env import Closable, env_id, spaces_and_spec
from .spaces import batch_box


class VectorEnv(Closable, _core.VectorEnv):
    """``reset(seed=None, options=None) -> (obs, infos)``;
    ``step(actions) -> (obs, rewards, costs, terminated, truncated, infos)``.

    Env ``i`` is seeded ``seed + i``; the constructor's ``seed`` is used by the first ``reset()`` that
    gives none. ``num_threads`` 0 means one thread per core (at most one per env).
    """

    def __init__(self, id_or_path, num_envs, seed=0, autoreset="same_step", num_threads=0, **overrides):
        id_or_path = env_id(id_or_path)
        super().__init__(id_or_path, num_envs, seed, autoreset, num_threads, overrides)
        d = _core.Env(id_or_path, overrides)._spec_dict()
        self.single_observation_space, self.single_action_space, self.spec = spaces_and_spec(d)
        self.observation_space = batch_box(self.single_observation_space, num_envs)
        self.action_space = batch_box(self.single_action_space, num_envs)
        self.metadata = {"autoreset_mode": autoreset}

    def __repr__(self):
        return f"<usc_testbed.VectorEnv {self.spec.id} x {self.num_envs} ({self.autoreset})>"
