"""run_trial: one student's training run with advice, returned as numpy arrays."""

from __future__ import annotations

from typing import Any, Dict, Mapping, Optional

import numpy as np

from ltt import _ltt

# the column types of the curve and the per-episode records, as the result store keeps them
CURVE_DTYPE = np.dtype([("episodes", np.int32), ("mean_score", np.float64),
                        ("sd_score", np.float64), ("advice_used", np.int32)])
EPISODE_DTYPE = np.dtype([("episode", np.int32), ("score", np.float64),
                          ("length", np.int32), ("advice", np.int32)])

_PROTOCOL_KEYS = ("episodes", "eval_every", "eval_games")


def structured(columns: Mapping[str, Any], dtype: np.dtype) -> np.ndarray:
    """A structured array of `dtype` filled from a dict of equally long columns."""
    names = dtype.names
    n = len(columns[names[0]]) if names else 0
    out = np.empty(n, dtype=dtype)
    for name in names:
        out[name] = columns[name]
    return out


def _domain_spec(domain, params):
    if not params:
        return domain
    extra = ",".join(f"{key}={value!r}" if not isinstance(value, str) else f"{key}={value}"
                     for key, value in params.items())
    return f"{domain},{extra}" if ":" in domain else f"{domain}:{extra}"


def run_trial(domain: str = "pacman", student: Any = "sarsa:custom", teacher: Any = "none",
              acting_policy: Any = None, budget: int = _ltt.DEFAULT_BUDGET,
              protocol: Optional[Mapping[str, int]] = None, intention: bool = False,
              seed: int = 1, update_acting: bool = False, **domain_params: Any) -> Dict[str, Any]:
    """Trains one student under a teacher, as `ltt teach` does, and returns a dict.

    student: a spec text ("sarsa:custom"), an ltt.Learner (trained in place) or an
        ltt.Student subclass instance.
    teacher: a spec text ("importance:t=200"), ltt.Teacher("importance", t=200), or an
        instance of an ltt.Teacher subclass (its state carries over: use a fresh one per trial).
    acting_policy: None (only without a teacher), a policy file path, an ltt.Policy or an
        ltt.Learner.
    protocol: None (1000 episodes, evaluation every 10 with 30 games) or a dict with any of
        episodes, eval_every, eval_games.
    domain_params: the domain's parameters (gridworld: slip=0.1), added to the domain spec.

    Returns curve (episodes, mean_score, sd_score, advice_used), episodes (episode, score,
    length, advice) as numpy structured arrays, and advice_used, budget_finish_episode
    (1-based, None when the budget lasted), average_score, mean_training_score, diverged.
    """
    settings = {"episodes": 1000, "eval_every": 10, "eval_games": 30}
    for key, value in (protocol or {}).items():
        if key not in _PROTOCOL_KEYS:
            raise ValueError(f"protocol: unknown key '{key}': expected one of "
                             + ", ".join(_PROTOCOL_KEYS))
        settings[key] = value
    result = _ltt._run_trial(_domain_spec(domain, domain_params), student, teacher,
                             acting_policy, budget, settings["episodes"],
                             settings["eval_every"], settings["eval_games"], intention,
                             seed, update_acting)
    result["curve"] = structured(result["curve"], CURVE_DTYPE)
    result["episodes"] = structured(result["episodes"], EPISODE_DTYPE)
    return result
