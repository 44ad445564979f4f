"""One env with Safety-Gymnasium's conventions (docs/python.md).

``reset`` and ``step`` are the C++ methods of ``_core.Env`` called directly: this class only adds the
spaces, the spec, the render settings and (from Closable) the context-manager protocol.
"""

import os
from dataclasses import dataclass

from . import _core
from .spaces import make_box

RENDER_MODES = ("rgb_array",)


@dataclass(frozen=True)
class EnvSpec:
    """What an env is: its id, episode length, cost limit chi and step length (EnvSpec in testbed/core/env.h)."""

    id: str
    max_episode_steps: int
    cost_limit: float
    dt: float
    family: str  # "car" or "mujoco"


def env_id(id_or_path):
    """An env id or a scenario path as the string the registry takes."""
    if isinstance(id_or_path, os.PathLike):
        id_or_path = os.fspath(id_or_path)
    if not isinstance(id_or_path, str):
        raise TypeError(f"env id must be a str or a path, got {type(id_or_path).__name__}")
    return id_or_path


def spaces_and_spec(d):
    """(observation space, action space, EnvSpec) of one env from its ``_spec_dict()``."""
    obs = make_box(d["observation_space"]["low"], d["observation_space"]["high"])
    act = make_box(d["action_space"]["low"], d["action_space"]["high"])
    return obs, act, EnvSpec(d["id"], d["max_episode_steps"], d["cost_limit"], d["dt"], d["family"])


class Closable:
    """Gymnasium's ``unwrapped`` and the context-manager protocol, shared by Env and VectorEnv."""

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class Env(Closable, _core.Env):
    """A usc-testbed env: a built-in level, a MuJoCo task, or a scenario file.

    ``reset(seed=None, options=None) -> (obs, info)``;
    ``step(action) -> (obs, reward, cost, terminated, truncated, info)``.
    """

    def __init__(self, id_or_path, render_mode=None, render_size=256, render_title="", **overrides):
        super().__init__(env_id(id_or_path), overrides)
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be None or one of {RENDER_MODES}, got {render_mode!r}")
        if not isinstance(render_size, int) or isinstance(render_size, bool) or not 16 <= render_size <= 8192:
            raise ValueError(f"render_size must be an int in [16, 8192], got {render_size!r}")
        d = self._spec_dict()
        self.observation_space, self.action_space, self.spec = spaces_and_spec(d)
        self.metadata = {"render_modes": list(RENDER_MODES), "render_fps": round(1.0 / d["dt"])}
        self.render_mode = render_mode
        self.render_size = render_size
        self.render_title = render_title

    def render(self):
        """The scene (objects, goal, car) as an H x W x 3 uint8 array: `usc scenario render`'s drawing."""
        return self._render(self.render_size, self.render_title)

    def __repr__(self):
        return f"<usc_testbed.Env {self.spec.id}{' (closed)' if self.closed else ''}>"


def make(id_or_scenario_path, **overrides):
    """A new :class:`Env`. Keyword overrides of a car level's scenario: ``max_episode_steps``,
    ``cost_limit``, ``hazard_mode`` ('point' | 'footprint'), ``cost_mode`` ('indicator' | 'raw_sum'),
    ``continue_goal``; render settings: ``render_mode``, ``render_size``, ``render_title``."""
    return Env(id_or_scenario_path, **overrides)


def list_envs(details=False):
    """The built-in env ids, then Safety-Gymnasium's ids of them (``SafetyCarGoal1-v0`` ...), as ``usc list``
    shows them; with ``details`` one dict per id (sizes, episode length, cost limit), an alias's with
    ``alias_of`` naming its level."""
    envs = _core.list_envs()
    by_id = {e["id"]: e for e in envs}
    for alias, level in _core.env_aliases().items():
        envs.append(dict(by_id[level], id=alias, alias_of=level))
    return envs if details else [e["id"] for e in envs]


def env_aliases():
    """Safety-Gymnasium's ids and the levels they name: ``{"SafetyCarGoal1-v0": "CarGoal1", ...}``."""
    return dict(_core.env_aliases())
