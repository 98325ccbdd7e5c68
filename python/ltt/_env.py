"""ltt.make: one environment of a registered domain as a Gymnasium environment.

When gymnasium can be imported, ltt.Env is a gymnasium.Env subclass and its spaces are
gymnasium.spaces.Box and Discrete; otherwise it subclasses a small stand-in (EnvBase below)
and uses ltt.spaces' Box and Discrete, which have the same interface. The simulation, the
features and the observation layout are the C++ core's (python/src/bind_env.cc); this file
only adds the spaces and Gymnasium's signatures.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from ltt import _ltt, spaces

try:
    import gymnasium as _gymnasium
    from gymnasium import spaces as _gymnasium_spaces
except ImportError:  # the fallback path: no gymnasium installed
    _gymnasium = None

GYMNASIUM: bool = _gymnasium is not None
"""True when ltt.Env is a gymnasium.Env with gymnasium's spaces, False when it uses the
stand-ins of ltt.spaces."""


class EnvBase:
    """The part of gymnasium.Env that ltt.Env relies on, for when gymnasium is absent."""

    metadata: Dict[str, Any] = {"render_modes": []}
    render_mode: Optional[str] = None
    spec: Any = None
    _np_random: Optional[np.random.Generator] = None

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[Dict[str, Any]] = None) -> Any:
        """Seeds np_random when given a seed (as gymnasium.Env.reset does)."""
        if seed is not None:
            self._np_random = np.random.default_rng(seed)
        return None

    @property
    def np_random(self) -> np.random.Generator:
        """A generator for the environment's own use, seeded by reset(seed=...)."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @property
    def unwrapped(self) -> "EnvBase":
        """The environment itself (there are no wrappers here)."""
        return self

    def render(self) -> None:
        """ltt's environments do not render (render_mode is None)."""
        return None

    def close(self) -> None:
        """Nothing to release."""
        return None

    def __enter__(self) -> "EnvBase":
        return self

    def __exit__(self, *args: Any) -> bool:
        self.close()
        return False


if _gymnasium is not None:
    _Base: Any = _gymnasium.Env
    _Box: Any = _gymnasium_spaces.Box
    _Discrete: Any = _gymnasium_spaces.Discrete
else:
    _Base, _Box, _Discrete = EnvBase, spaces.Box, spaces.Discrete

Obs = np.ndarray
Info = Dict[str, Any]


class Env(_Base):  # type: ignore[misc,valid-type]
    """One environment of a registered domain, with Gymnasium's interface (see ltt.make).

    obs is float32 of shape (action_space.n, num_features): row a holds the features of
    action id a, zero where a is not legal (ltt.make_vec's layout for one environment).
    info holds action_mask (int8, 1 at the legal ids), legal_actions (their ids, a list),
    legal_obs (the legal rows alone, in that order), score, steps, and for a sparse view
    active (int32 indices of each row's ones, -1 in rows not legal).

    observation_space is Box(low, high, (4, num_features), float32), [0, 1] for a sparse
    (one-hot) view and unbounded for a dense one; action_space is Discrete(4), whose
    sample(info["action_mask"]) draws a legal id.
    """

    metadata: Dict[str, Any] = {"render_modes": []}
    render_mode: Optional[str] = None

    def __init__(self, domain: str, features: Optional[str] = None, seed: Optional[int] = None,
                 state: Optional[str] = None, **params: Any) -> None:
        self._core = _ltt._make(domain, features, seed, state, **params)
        core = self._core
        shape = (core.action_space_n, core.num_features)
        low, high = (0.0, 1.0) if core.sparse else (-np.inf, np.inf)
        self.observation_space = _Box(low, high, shape, np.float32)
        self.action_space = _Discrete(core.action_space_n)

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[Obs, Info]:
        """Starts an episode -> (obs, info). With a seed, episode 0 of that seed's sequence;
        without, the next episode of the current one (ltt.make's seed starts it)."""
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset: options {sorted(options)} are not used by ltt's "
                             "environments (load_state starts in a given state)")
        return self._core.reset(seed)

    def step(self, action: int) -> Tuple[Obs, float, bool, bool, Info]:
        """Takes the action with this id -> (obs, reward, terminated, truncated, info).
        An action id that is not legal raises ValueError naming the legal ones."""
        return self._core.step(action)

    def render(self) -> None:
        """ltt's environments do not render (render_mode is None): returns None."""
        return None

    def observe(self) -> Tuple[Obs, Info]:
        """The current (obs, info) without stepping."""
        return self._core.observe()

    def state_string(self) -> str:
        """The current state as one line that ltt.make(..., state=S) or load_state
        restores."""
        return self._core.state_string()

    def load_state(self, state: str) -> None:
        """Starts an episode in the state of a state string (the next episode's seed drives
        what follows); observe() gives its obs and info."""
        self._core.load_state(state)

    def describe(self) -> str:
        """The current state in words (empty where the domain does not say)."""
        return self._core.describe()

    @property
    def action_space_n(self) -> int:
        """The number of action ids, action_space.n (4, the most actions any state has)."""
        return self._core.action_space_n

    @property
    def num_features(self) -> int:
        """The size of one feature row."""
        return self._core.num_features

    @property
    def feature_names(self) -> List[str]:
        """The features' names (f0, f1, ... where the domain has none)."""
        return self._core.feature_names

    @property
    def sparse(self) -> bool:
        """True for a binary sparse view: one-hot rows, info['active'] the ones' indices."""
        return self._core.sparse

    @property
    def active_per_row(self) -> int:
        """The ones in each legal row of a sparse view (0 for a dense view)."""
        return self._core.active_per_row

    @property
    def domain(self) -> str:
        """The domain's name."""
        return self._core.domain

    @property
    def view(self) -> str:
        """The feature view's name."""
        return self._core.view

    @property
    def episode_limit(self) -> int:
        """The decisions after which an episode is truncated."""
        return self._core.episode_limit

    def __repr__(self) -> str:
        return f"<ltt.Env {self.domain}:{self.view}>"


def make(domain: str, features: Optional[str] = None, seed: Optional[int] = None,
         state: Optional[str] = None, **params: Any) -> Env:
    """An environment of a registered domain: make('gridworld', slip=0.2).

    features names the view (default: the domain's), seed starts the episode seeds (default
    1), state starts in a state string (then reset() is not needed); other keywords are the
    domain's parameters. Bad names or values raise ValueError with the CLI's message.
    """
    return Env(domain, features, seed, state, **params)
