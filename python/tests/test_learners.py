"""Registered learners from Python: parameters checked as on the command line, weights as
arrays, policy files written and read, and training without the CLI."""

import os
import subprocess

import numpy as np
import pytest

import ltt

PAPER_ACTING = os.path.join(os.environ["LTT_SOURCE_DIR"], "data", "policies",
                            "paper-acting-custom-q.policy")


def test_learner_takes_the_domains_defaults_and_given_params():
    learner = ltt.Learner("sarsa", view="depth", alpha=0.01, lambda_=0.5)
    assert learner.algorithm == "sarsa" and learner.view == "depth"
    assert learner.domain == "pacman"
    assert learner.params["alpha"] == 0.01 and learner.params["lambda"] == 0.5
    assert learner.params["gamma"] == 0.999  # the reference's default
    assert learner.weights.shape == (16,) and not learner.weights.any()
    grid = ltt.Learner("q", domain="gridworld")
    assert grid.view == "table" and grid.weights.shape == (400,)
    assert grid.params["lambda"] == 0.0  # the gridworld's one-step Q-learning


def test_bad_learner_params_raise_value_error_naming_them():
    with pytest.raises(ValueError, match="alpha"):
        ltt.Learner("sarsa", alpha=2.0)
    with pytest.raises(ValueError, match="alhpa"):
        ltt.Learner("sarsa", alhpa=0.1)
    with pytest.raises(ValueError, match="dpeth"):
        ltt.Learner("sarsa", view="dpeth")
    with pytest.raises(ValueError, match="sarsaa"):
        ltt.Learner("sarsaa")


def test_weights_are_a_copy():
    learner = ltt.Learner("sarsa")
    w = learner.weights
    w[0] = 5.0
    assert learner.weights[0] == 0.0


def test_load_policy_reads_the_paper_acting_policy():
    policy = ltt.load_policy(PAPER_ACTING)
    assert policy.domain == "pacman" and policy.view == "custom" and policy.algorithm == "q"
    assert policy.weights.shape == (7,) and policy.weights.any()
    learner = policy.learner()
    assert np.array_equal(learner.weights, policy.weights) and learner.bias == policy.bias
    with pytest.raises(ValueError, match="no-such.policy"):
        ltt.load_policy("no-such.policy")


def test_train_learns_and_round_trips_through_a_policy_file(tmp_path):
    learner = ltt.train("gridworld", "q:table", episodes=50, seed=3)
    assert learner.episodes == 50 and learner.weights.any()
    again = ltt.train("gridworld", "q:table", episodes=50, seed=3)
    assert np.array_equal(learner.weights, again.weights)  # a function of its seed
    path = tmp_path / "grid.policy"
    learner.save(path)
    loaded = ltt.load_policy(path)
    assert loaded.domain == "gridworld" and loaded.episodes == 50 and loaded.seed == 3
    assert np.array_equal(loaded.weights, learner.weights)
    with pytest.raises(ValueError, match="gridworld"):
        ltt.train("pacman", learner, episodes=1)
    with pytest.raises(ValueError, match="spec text"):
        ltt.train("pacman", 3, episodes=1)


def test_train_matches_the_command_line(tmp_path):
    path = tmp_path / "cli.policy"
    subprocess.run([os.environ["LTT_BINARY"], "train", "--domain", "gridworld", "--learner", "q",
                    "--features", "table", "--episodes", "40", "--seed", "5", "--out", str(path)],
                   check=True, capture_output=True)
    learner = ltt.train("gridworld", "q:table", episodes=40, seed=5)
    assert np.array_equal(ltt.load_policy(path).weights, learner.weights)


def test_a_trained_learner_is_an_acting_policy():
    acting = ltt.train("gridworld", "q:table", episodes=200, seed=1)
    r = ltt.run_trial(domain="gridworld", student="sarsa:table", teacher="early",
                      acting_policy=acting, budget=30, protocol=dict(episodes=5, eval_every=0))
    assert r["advice_used"] == 30
    assert r["episodes"]["advice"].sum() == 30


def test_a_learner_as_student_learns_in_place():
    student = ltt.Learner("sarsa", domain="gridworld")
    r = ltt.run_trial(domain="gridworld", student=student, protocol=dict(episodes=20, eval_every=0))
    assert student.weights.any()
    fresh = ltt.run_trial(domain="gridworld", student="sarsa:table",
                          protocol=dict(episodes=20, eval_every=0))
    assert np.array_equal(r["episodes"], fresh["episodes"])
    with pytest.raises(ValueError, match="gridworld"):
        ltt.run_trial(domain="pacman", student=student, protocol=dict(episodes=1))


def test_a_mountain_car_acting_policy_without_the_cli(tmp_path):
    acting = ltt.train("mountain-car", "sarsa:tiles", episodes=5, seed=1)
    assert acting.domain == "mountain-car" and acting.view == "tiles"
    acting.save(tmp_path / "car.policy")
    r = ltt.run_trial(domain="mountain-car", student="sarsa:tiles", teacher="early",
                      acting_policy=tmp_path / "car.policy", budget=50,
                      protocol=dict(episodes=2, eval_every=0))
    assert r["advice_used"] == 50
