"""load_store: a store made by `ltt run` read as arrays, equal to what `ltt export` writes,
without touching the file."""

import csv
import hashlib
import os
import shutil
import subprocess

import numpy as np
import pytest

import ltt

EXPERIMENT = """
[experiment]
name = "python-store"
domain = "gridworld"
seed = 3
trials = 2

[protocol]
episodes = 6
eval_every = 3
eval_games = 2

[[acting]]
name = "grid"
file = "grid.policy"

[[arm]]
name = "none"

[[arm]]
name = "early"
teacher = "early"
acting = "grid"
budget = 20
"""


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    work = tmp_path_factory.mktemp("store")
    ltt.train("gridworld", "q:table", episodes=100, seed=1).save(work / "grid.policy")
    (work / "exp.toml").write_text(EXPERIMENT)
    binary = os.environ["LTT_BINARY"]
    subprocess.run([binary, "run", str(work / "exp.toml"), "--store", str(work / "s.db"), "-j", "1"],
                   check=True, capture_output=True)
    subprocess.run([binary, "export", str(work / "s.db"), "--csv", str(work / "csv")], check=True,
                   capture_output=True)
    return work


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_tables_match_the_csv_export(store):
    s = ltt.load_store(store / "s.db")
    episodes = read_csv(store / "csv" / "episodes.csv")
    assert len(s["episodes"]) == len(episodes) == 2 * 2 * 6
    for row, rec in zip(episodes, s["episodes"]):
        assert (row["arm"], int(row["trial"]), int(row["episode"])) == (
            rec["arm"], rec["trial"], rec["episode"])
        assert float(row["score"]) == rec["score"]
        assert (int(row["length"]), int(row["advice"])) == (rec["length"], rec["advice"])
    curves = read_csv(store / "csv" / "curves.csv")
    assert len(s["curves"]) == len(curves) == 2 * 2 * 3
    for row, rec in zip(curves, s["curves"]):
        assert (row["arm"], int(row["trial"]), int(row["point"]), int(row["episodes"])) == (
            rec["arm"], rec["trial"], rec["point"], rec["episodes"])
        assert float(row["mean_score"]) == rec["mean_score"]
        assert float(row["sd_score"]) == rec["sd_score"]
        assert int(row["advice_used"]) == rec["advice_used"]
    trials = read_csv(store / "csv" / "trials.csv")
    arms = [t for t in s["trials"] if t["arm"] in ("none", "early")]
    assert len(arms) == 4
    by_key = {(t["arm"], int(t["trial"])): t for t in trials}
    for rec in arms:
        row = by_key[(rec["arm"], rec["trial"])]
        assert int(row["seed"]) == rec["seed"] and not rec["failed"]
        assert float(row["average_score"]) == rec["average_score"]
        assert float(row["advice_used"]) == rec["advice_used"]
        if row["budget_finish_episode"]:
            assert float(row["budget_finish_episode"]) == rec["budget_finish_episode"]
        else:
            assert np.isnan(rec["budget_finish_episode"])
    early = s["trials"][s["trials"]["arm"] == "early"]
    assert (early["advice_used"] == 20).all()
    assert "[experiment]" in s["config"] and "python-store" in s["config"]
    assert s["manifest"]["config_hash"] and s["manifest"]["shard_count"] == 1


def test_arrays_are_read_only(store):
    s = ltt.load_store(store / "s.db")
    with pytest.raises(ValueError):
        s["episodes"]["score"][0] = 1.0


def test_loading_leaves_the_store_untouched(store, tmp_path):
    path = tmp_path / "copy.db"
    shutil.copy2(store / "s.db", path)
    before = (hashlib.sha256(path.read_bytes()).hexdigest(), os.stat(path).st_mtime_ns)
    ltt.load_store(path)
    ltt.load_store(str(path))
    after = (hashlib.sha256(path.read_bytes()).hexdigest(), os.stat(path).st_mtime_ns)
    assert before == after
    assert sorted(os.listdir(tmp_path)) == ["copy.db"]  # no journal or WAL beside it


def test_bad_paths_name_the_path(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.db"):
        ltt.load_store(tmp_path / "missing.db")
    junk = tmp_path / "junk.db"
    junk.write_text("not a store")
    with pytest.raises(ValueError, match="junk.db"):
        ltt.load_store(junk)


def test_a_store_cut_short_is_refused(store, tmp_path):
    # read as good data before: SQLite takes the missing byte for a zero
    cut = tmp_path / "cut.db"
    cut.write_bytes((store / "s.db").read_bytes()[:-1])
    with pytest.raises(ValueError, match="cut.db: corrupt store"):
        ltt.load_store(cut)


def test_frames_need_pandas(store):
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            ltt.load_store(store / "s.db", frames=True)
    else:
        frames = ltt.load_store(store / "s.db", frames=True)
        assert list(frames["episodes"].columns)[:3] == ["arm", "trial", "episode"]
        assert len(frames["curves"]) == 12
