"""Observation and action spaces.

With gymnasium importable the spaces are real ``gymnasium.spaces.Box`` objects, so wrappers and
checkers that test ``isinstance(space, gymnasium.spaces.Box)`` accept them. Without it, ``Box`` here
offers the same attributes (``shape``, ``low``, ``high``, ``dtype``) and ``sample``/``contains``/``seed``.
"""

import numpy as np

_GYMNASIUM = None  # the module once looked up, False when it is not installed


def _gymnasium():
    global _GYMNASIUM
    if _GYMNASIUM is None:
        try:
            import gymnasium
            _GYMNASIUM = gymnasium
        except ImportError:
            _GYMNASIUM = False
    return _GYMNASIUM


class Box:
    """A box of float64 values, ``low <= x <= high`` element-wise (bounds may be infinite)."""

    def __init__(self, low, high, seed=None):
        self.low = np.array(low, dtype=np.float64)
        self.high = np.array(high, dtype=np.float64)
        if self.low.shape != self.high.shape:
            raise ValueError(f"Box: low has shape {self.low.shape} but high has shape {self.high.shape}")
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform inside finite bounds; a normal (or shifted exponential) sample along infinite ones."""
        low, high = self.low, self.high
        both = np.isfinite(low) & np.isfinite(high)
        out = self._rng.normal(size=self.shape)
        lo_only = np.isfinite(low) & ~np.isfinite(high)
        hi_only = ~np.isfinite(low) & np.isfinite(high)
        out[lo_only] = low[lo_only] + self._rng.exponential(size=self.shape)[lo_only]
        out[hi_only] = high[hi_only] - self._rng.exponential(size=self.shape)[hi_only]
        out[both] = self._rng.uniform(low[both], high[both])
        return out

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, float64)"


def make_box(low, high):
    """A ``gymnasium.spaces.Box`` when gymnasium is importable, else a :class:`Box`."""
    gym = _gymnasium()
    if gym:
        return gym.spaces.Box(low=np.asarray(low, np.float64), high=np.asarray(high, np.float64), dtype=np.float64)
    return Box(low, high)


def batch_box(space, n):
    """The space of ``n`` stacked samples of ``space`` (a vector env's observation or action batch)."""
    return make_box(np.broadcast_to(space.low, (n,) + space.shape), np.broadcast_to(space.high, (n,) + space.shape))
