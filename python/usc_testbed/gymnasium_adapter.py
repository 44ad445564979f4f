"""A ``gymnasium.Env`` over a usc-testbed env, for libraries that expect Gymnasium's 5-tuple.

gymnasium is imported only when :func:`gymnasium_env` is called, so usc_testbed itself never needs it.
The cost goes into ``info["cost"]`` (as Safety-Gymnasium's Gymnasium conversion does).
"""

_CLASS = None


def _adapter_class():
    global _CLASS
    if _CLASS is not None:
        return _CLASS
    try:
        import gymnasium
    except ImportError as e:
        raise ImportError("usc_testbed.gymnasium_env needs gymnasium (not installed): "
                          "use usc_testbed.make() for the Safety-Gymnasium 6-tuple API") from e

    from .env import Env

    class UscGymnasiumEnv(gymnasium.Env):
        """reset -> (obs, info); step -> (obs, reward, terminated, truncated, info) with info["cost"]."""

        metadata = {"render_modes": ["rgb_array"]}

        def __init__(self, id_or_path, render_mode=None, **overrides):
            self.env = Env(id_or_path, render_mode=render_mode, **overrides)
            self.observation_space = self.env.observation_space
            self.action_space = self.env.action_space
            self.render_mode = render_mode
            self.metadata = dict(self.env.metadata)
            self.usc_spec = self.env.spec

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self.env.reset(seed=seed, options=options)

        def step(self, action):
            obs, reward, cost, terminated, truncated, info = self.env.step(action)
            info["cost"] = cost
            return obs, reward, terminated, truncated, info

        def render(self):
            return self.env.render()

        def close(self):
            self.env.close()

    _CLASS = UscGymnasiumEnv
    return _CLASS


def gymnasium_env(id_or_path, **kwargs):
    """A ``gymnasium.Env`` for an env id or scenario file (ImportError when gymnasium is missing)."""
    return _adapter_class()(id_or_path, **kwargs)
