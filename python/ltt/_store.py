"""load_store: a results store as numpy structured arrays (or pandas DataFrames)."""

from __future__ import annotations

import os
from typing import Any, Dict, Union

import numpy as np

from ltt import _ltt

_FIXED_TRIAL_COLUMNS = ("arm", "trial", "seed", "failed", "error", "seconds")


def _text_dtype(values):
    return f"U{max([len(v) for v in values] + [1])}"


def _summary_column(values):
    """A summary key's values as one numpy column: numbers (None as NaN), booleans or text."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present) and len(present) == len(values):
        return np.array(values, dtype=bool)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return np.array([np.nan if v is None else float(v) for v in values], dtype=np.float64)
    texts = ["" if v is None else str(v) for v in values]
    return np.array(texts, dtype=_text_dtype(texts))


def _table(columns):
    """A read-only structured array of a dict of equally long columns (texts as unicode)."""
    arrays = {}
    for name, column in columns.items():
        if isinstance(column, list) and (not column or isinstance(column[0], str)):
            arrays[name] = np.array(column, dtype=_text_dtype(column))
        else:
            arrays[name] = np.asarray(column)
    n = len(next(iter(arrays.values()))) if arrays else 0
    out = np.empty(n, dtype=[(name, a.dtype) for name, a in arrays.items()])
    for name, a in arrays.items():
        out[name] = a
    out.flags.writeable = False
    return out


def load_store(path: Union[str, "os.PathLike[str]"], frames: bool = False) -> Dict[str, Any]:
    """Reads a results store (the .db of `ltt run`) without writing to it.

    Returns a dict: manifest (dict), config (the experiment's TOML text), trials (arm, trial,
    seed, failed, error, seconds, then every summary key: average_score, advice_used,
    budget_finish_episode, ... with NaN where a trial lacks a number), episodes (arm, trial,
    episode, score, length, advice), curves (arm, trial, point, episodes, mean_score,
    sd_score, advice_used) as read-only numpy structured arrays, and artifacts (names).
    With frames=True the three tables are pandas DataFrames (pandas must be installed).
    """
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"result store {path}: no such file")
    if frames:
        try:
            import pandas
        except ImportError as e:
            raise ImportError("ltt.load_store(frames=True) needs pandas, which is not "
                              "installed; frames=False gives numpy arrays") from e
    columns = _ltt._load_store(path)
    trials = {key: columns["trials"][key] for key in _FIXED_TRIAL_COLUMNS}
    for key, values in columns["summary"].items():
        name = key if key not in trials else f"summary_{key}"
        trials[name] = _summary_column(values)
    out = {"manifest": columns["manifest"], "config": columns["config"],
           "artifacts": list(columns["artifacts"]), "trials": _table(trials),
           "episodes": _table(columns["episodes"]), "curves": _table(columns["curves"])}
    if frames:
        for key in ("trials", "episodes", "curves"):
            out[key] = pandas.DataFrame.from_records(out[key])
    return out
