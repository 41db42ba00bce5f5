"""Spaces: Gymnasium's ``spaces.Box`` when Gymnasium can be imported, else a Box of our own with
the same ``shape``, ``dtype``, ``low``, ``high``, ``sample()``, ``contains()`` and ``seed()``."""

from __future__ import annotations

import numpy as np

try:  # Gymnasium is optional: Debian does not package it.
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _gym_spaces = None


class Box:
    """A box in R^n: ``low <= x <= high`` element-wise, of one shape and dtype (Gymnasium's Box API)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("a box's low must not exceed its high")
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds the sampler; returns the seed used, as Gymnasium does."""
        if seed is None:
            seed = int(np.random.SeedSequence().entropy % (2**63))
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def is_bounded(self, manner: str = "both") -> bool:
        below = bool(np.all(np.isfinite(self.low)))
        above = bool(np.all(np.isfinite(self.high)))
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError("manner is neither 'both', 'below' nor 'above'")

    def sample(self, mask=None, probability=None):
        """Uniform where bounded on both sides, exponential or normal where not (as Gymnasium)."""
        if mask is not None or probability is not None:
            raise ValueError("a box samples without a mask")
        rng = self.np_random
        low = self.low.astype(np.float64)
        high = self.high.astype(np.float64)
        both = np.isfinite(low) & np.isfinite(high)
        lower = np.isfinite(low) & ~np.isfinite(high)
        upper = ~np.isfinite(low) & np.isfinite(high)
        x = rng.normal(size=self.shape)
        x[lower] = low[lower] + rng.exponential(size=int(lower.sum()))
        x[upper] = high[upper] - rng.exponential(size=int(upper.sum()))
        x[both] = rng.uniform(low[both], high[both])
        return x.astype(self.dtype)

    def contains(self, x) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __contains__(self, x) -> bool:
        return self.contains(x)

    def __eq__(self, other) -> bool:
        return (
            isinstance(other, Box)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def make_box(low, high, dtype) -> "Box":
    """Gymnasium's Box when Gymnasium is there, else ours."""
    low = np.asarray(low, dtype=dtype)
    high = np.asarray(high, dtype=dtype)
    if _gym_spaces is not None:
        return _gym_spaces.Box(low=low, high=high, shape=low.shape, dtype=dtype)
    return Box(low, high, low.shape, dtype)


def batch_box(single, n: int):
    """The batched space of n copies of a box, as Gymnasium's vector environments give it."""
    low = np.broadcast_to(single.low, (n,) + tuple(single.shape))
    high = np.broadcast_to(single.high, (n,) + tuple(single.shape))
    return make_box(low, high, single.dtype)
