"""The registry as Python sees it: the same names and parameters as `ltt list`."""

import subprocess
import os

import pytest

import ltt


def test_names_match_the_command_line():
    listing = subprocess.run([os.environ["LTT_BINARY"], "list"], check=True,
                             capture_output=True, text=True).stdout
    assert listing == ltt.describe() or ltt.describe() in listing
    for name in ltt.domains() + ltt.teachers() + ltt.learners():
        assert name in listing
    assert {"pacman", "mountain-car", "gridworld"} <= set(ltt.domains())
    assert {"sarsa", "q", "r"} <= set(ltt.learners())
    assert {"none", "early", "importance", "zimmer", "ask-uncertain"} <= set(ltt.teachers())


def test_domain_info_names_views_and_limits():
    pacman = ltt.domain_info("pacman")
    assert pacman["episode_limit"] == 2000
    assert pacman["views"]["custom"]["features"] == 7
    assert not pacman["views"]["custom"]["sparse"]
    grid = ltt.domain_info("gridworld")
    assert grid["views"]["table"]["features"] == 400
    assert grid["views"]["table"]["sparse"]


def test_teacher_info_reports_schema():
    importance = ltt.teacher_info("importance")
    assert importance["params"]["t"]["kind"] == "number"
    assert not importance["learned"]
    assert ltt.teacher_info("mistake")["needs_intention"]


def test_unknown_names_raise_value_error_naming_them():
    with pytest.raises(ValueError, match="pacmn"):
        ltt.domain_info("pacmn")
    with pytest.raises(ValueError, match="importanse"):
        ltt.teacher_info("importanse")
