"""Box and Discrete with Gymnasium's interface, for when gymnasium is not installed.

ltt.Env uses gymnasium.spaces.Box and gymnasium.spaces.Discrete when gymnasium can be
imported (ltt.GYMNASIUM is then True) and these classes otherwise. They follow Gymnasium 1.x:
the same constructor arguments, attributes (shape, dtype, n, start, low, high, np_random),
sample() (Discrete honours an int8 mask as Gymnasium does; Box takes none), contains() and
seed(). They are deliberately small: no flatten, no JSON, no composite spaces.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, SupportsFloat, Tuple, Union

import numpy as np

__all__ = ["Space", "Box", "Discrete"]


class Space:
    """The common part of Box and Discrete: a shape, a dtype and a seeded generator."""

    def __init__(self, shape: Optional[Sequence[int]], dtype: Any,
                 seed: Optional[int] = None) -> None:
        self._shape = None if shape is None else tuple(int(d) for d in shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random: Optional[np.random.Generator] = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self) -> Optional[Tuple[int, ...]]:
        """The shape of an element."""
        return self._shape

    @property
    def np_random(self) -> np.random.Generator:
        """The generator sample() draws from (seeded from fresh entropy if seed() was not
        called)."""
        if self._np_random is None:
            self.seed()
        assert self._np_random is not None
        return self._np_random

    def seed(self, seed: Optional[int] = None) -> int:
        """Seeds sample()'s generator and returns the seed used (a fresh one for None)."""
        if seed is None:
            seed = int(np.random.SeedSequence().entropy) % (2**63)
        self._np_random = np.random.default_rng(seed)
        return int(seed)

    def sample(self, mask: Any = None) -> Any:
        """A random element."""
        raise NotImplementedError

    def contains(self, x: Any) -> bool:
        """Whether x is an element."""
        raise NotImplementedError

    def __contains__(self, x: Any) -> bool:
        return self.contains(x)


class Discrete(Space):
    """The integers start, start + 1, ..., start + n - 1 (Gymnasium's Discrete)."""

    def __init__(self, n: int, seed: Optional[int] = None, start: int = 0) -> None:
        if int(n) <= 0:
            raise ValueError(f"Discrete: n = {n}: expected a positive number")
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def sample(self, mask: Optional[np.ndarray] = None) -> np.int64:
        """A uniform element; with mask (int8, shape (n,), 1 where allowed) a uniform
        allowed one, or start when none is allowed."""
        if mask is None:
            return np.int64(self.start + self.np_random.integers(self.n))
        if not (isinstance(mask, np.ndarray) and mask.dtype == np.int8
                and mask.shape == (int(self.n),)):
            raise ValueError(f"Discrete.sample: the mask must be an int8 array of shape "
                             f"({int(self.n)},), got {getattr(mask, 'dtype', type(mask))} "
                             f"{getattr(mask, 'shape', '')}")
        if not np.all((mask == 0) | (mask == 1)):
            raise ValueError(f"Discrete.sample: mask values must be 0 or 1, got {mask}")
        allowed = np.flatnonzero(mask)
        if allowed.size == 0:
            return np.int64(self.start)
        return np.int64(self.start + self.np_random.choice(allowed))

    def contains(self, x: Any) -> bool:
        """Whether x is an integer (a Python int or a 0-d integer numpy value) in range."""
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, int):
            value = np.int64(x)
        elif (isinstance(x, (np.generic, np.ndarray)) and np.issubdtype(x.dtype, np.integer)
              and x.shape == ()):
            value = np.int64(x)
        else:
            return False
        return bool(self.start <= value < self.start + self.n)

    def __repr__(self) -> str:
        return f"Discrete({int(self.n)})" if self.start == 0 else \
            f"Discrete({int(self.n)}, start={int(self.start)})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class Box(Space):
    """Arrays of one shape and dtype with every entry in [low, high] (Gymnasium's Box)."""

    def __init__(self, low: Union[SupportsFloat, np.ndarray], high: Union[SupportsFloat, np.ndarray],
                 shape: Optional[Sequence[int]] = None, dtype: Any = np.float32,
                 seed: Optional[int] = None) -> None:
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast_shapes(np.shape(low), np.shape(high))
        shape = tuple(int(d) for d in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=np.float64), shape).astype(dtype)
        self.high = np.broadcast_to(np.asarray(high, dtype=np.float64), shape).astype(dtype)
        if np.any(self.low > self.high):
            raise ValueError("Box: some low bound is above its high bound")
        super().__init__(shape, dtype, seed)

    @property
    def shape(self) -> Tuple[int, ...]:
        """The shape of an element."""
        assert self._shape is not None
        return self._shape

    @property
    def bounded_below(self) -> np.ndarray:
        """Where low is finite."""
        return np.asarray(-np.inf < self.low.astype(np.float64))

    @property
    def bounded_above(self) -> np.ndarray:
        """Where high is finite."""
        return np.asarray(self.high.astype(np.float64) < np.inf)

    def is_bounded(self, manner: str = "both") -> bool:
        """Whether every entry is bounded: manner 'both', 'below' or 'above'."""
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError(f"manner = {manner!r}: expected 'both', 'below' or 'above'")

    def sample(self, mask: None = None) -> np.ndarray:
        """A random element: uniform where both bounds are finite, otherwise normal (no
        bound), or shifted exponential (one bound), as Gymnasium draws. Takes no mask."""
        if mask is not None:
            raise ValueError("Box.sample cannot be given a mask")
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        if self.dtype.kind in "iu":
            high = high + 1
        rng = self.np_random
        out = np.empty(self.shape, dtype=np.float64)
        below, above = self.bounded_below, self.bounded_above
        free, both = ~below & ~above, below & above
        only_low, only_high = below & ~above, ~below & above
        out[free] = rng.normal(size=free[free].shape)
        out[only_low] = rng.exponential(size=only_low[only_low].shape) + low[only_low]
        out[only_high] = high[only_high] - rng.exponential(size=only_high[only_high].shape)
        out[both] = rng.uniform(low[both], high[both])
        if self.dtype.kind in "iu":
            out = np.floor(out)
            out = np.clip(out, self.low, self.high)
        return out.astype(self.dtype)

    def contains(self, x: Any) -> bool:
        """Whether x (an array, or anything np.asarray turns into one) has this shape, a
        dtype that casts safely to this one, and every entry within the bounds."""
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self) -> str:
        def bound(b: np.ndarray) -> str:
            return str(b.flat[0]) if b.size and np.all(b == b.flat[0]) else str(b)
        return f"Box({bound(self.low)}, {bound(self.high)}, {self.shape}, {self.dtype})"

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))
