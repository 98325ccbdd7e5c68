"""run_trial: the arrays it returns, its checks, and students written in Python (a numpy
Sarsa(lambda) that is the built-in one bit for bit on the gridworld's table)."""

import os

import numpy as np
import pytest

import ltt

PAPER_ACTING = os.path.join(os.environ["LTT_SOURCE_DIR"], "data", "policies",
                            "paper-acting-custom-q.policy")


class NumpySarsa(ltt.Student):
    """Sarsa(lambda) with accumulating traces and the delayed update of the built-in one
    (src/ltt/learn/sarsa.cc), over a sparse view: obs holds each action's active indices."""

    def __init__(self, features, alpha=0.1, epsilon=0.1, gamma=0.95, lam=0.9, view="table"):
        super().__init__(view=view, epsilon=epsilon)
        self.alpha, self.gamma, self.lam = alpha, gamma, lam
        self.w = np.zeros(features)
        self.e = np.zeros(features)
        self.episodes = 0

    def values(self, obs):
        return self.w[obs].sum(axis=1)

    def start_episode(self, obs, test):
        self.pending, self.delta1 = False, 0.0
        self.e[:] = 0.0
        self.obs, self.q = obs, self.values(obs)
        return self.q

    def step(self, executed, reward, next_obs, test):
        q_sa = self.q[executed]
        # complete the previous transition, bootstrapping on the action executed here
        if self.pending:
            self.w += (self.alpha * (self.delta1 + self.gamma * q_sa)) * self.e
        self.e *= self.gamma * self.lam
        self.e[self.obs[executed]] += 1.0
        self.delta1 = reward - q_sa
        if next_obs is not None:
            self.obs, self.q = next_obs, self.values(next_obs)
        if test:
            return self.q if next_obs is not None else None
        if next_obs is None:
            self.w += (self.alpha * self.delta1) * self.e
            self.episodes += 1
            return None
        self.pending = True
        return self.q


def grid_protocol(episodes=60):
    return dict(domain="gridworld", protocol=dict(episodes=episodes, eval_every=20, eval_games=5),
                seed=8)


def test_result_arrays():
    r = ltt.run_trial(domain="gridworld", student="sarsa:table",
                      protocol=dict(episodes=30, eval_every=10, eval_games=3), seed=2)
    curve, episodes = r["curve"], r["episodes"]
    assert curve.dtype.names == ("episodes", "mean_score", "sd_score", "advice_used")
    assert list(curve["episodes"]) == [0, 10, 20, 30]
    assert episodes.dtype.names == ("episode", "score", "length", "advice")
    assert list(episodes["episode"]) == list(range(1, 31))
    assert (episodes["length"] > 0).all() and not episodes["advice"].any()
    assert r["budget_finish_episode"] is None and r["advice_used"] == 0 and not r["diverged"]
    assert r["mean_training_score"] == pytest.approx(episodes["score"].mean())
    assert r["average_score"] == pytest.approx(curve["mean_score"][1:].mean())


def test_the_curves_advice_is_what_was_spent_before_each_point():
    r = ltt.run_trial(student="sarsa:custom", teacher="importance:t=100",
                      acting_policy=PAPER_ACTING, budget=200,
                      protocol=dict(episodes=20, eval_every=5, eval_games=2))
    spent = np.cumsum(r["episodes"]["advice"])
    assert list(r["curve"]["advice_used"]) == [0] + [spent[e - 1] for e in (5, 10, 15, 20)]
    assert r["advice_used"] == spent[-1]


def test_the_same_seed_gives_the_same_trial_and_another_seed_another():
    kw = dict(domain="gridworld", student="sarsa:table", protocol=dict(episodes=20, eval_every=0))
    a, b, c = (ltt.run_trial(seed=s, **kw) for s in (3, 3, 4))
    assert np.array_equal(a["episodes"], b["episodes"])
    assert not np.array_equal(a["episodes"], c["episodes"])


def test_sizes_are_bounded_with_an_error_naming_the_limit():
    with pytest.raises(ValueError, match=r"protocol: episodes = 1000000000: expected a whole number in 1\.\.100000000"):
        ltt.run_trial("gridworld", student="q:table", protocol={"episodes": 10**9})
    with pytest.raises(ValueError, match=r"protocol: eval_games = 2147483648: expected"):
        ltt.run_trial("gridworld", student="q:table", protocol={"eval_games": 2**31})
    with pytest.raises(ValueError, match=r"budget = 1e\+20: expected a whole number"):
        ltt.run_trial("gridworld", student="q:table", budget=1e20)
    with pytest.raises(ValueError, match=r"train: episodes = 1000000000000: expected a whole number in 0\.\.100000000"):
        ltt.train("gridworld", "q:table", episodes=10**12)
    with pytest.raises(ValueError, match=r"train: eval_games = True: a bool"):
        ltt.train("gridworld", "q:table", episodes=1, eval_games=True)


def test_checks_raise_value_error():
    with pytest.raises(ValueError, match="acting policy"):
        ltt.run_trial(teacher="early", protocol=dict(episodes=1))
    with pytest.raises(ValueError, match="budget"):
        ltt.run_trial(budget=-1, protocol=dict(episodes=1))
    with pytest.raises(ValueError, match="evry"):
        ltt.run_trial(protocol=dict(evry=1))
    with pytest.raises(ValueError, match="gridworld"):
        ltt.run_trial(domain="gridworld", teacher="early", acting_policy=PAPER_ACTING)
    with pytest.raises(ValueError, match="student"):
        ltt.run_trial(student=3)


def test_domain_params_reach_the_domain():
    kw = dict(domain="gridworld", student="sarsa:table", protocol=dict(episodes=20, eval_every=0))
    plain = ltt.run_trial(**kw)
    slippery = ltt.run_trial(slip=0.3, **kw)
    assert not np.array_equal(plain["episodes"], slippery["episodes"])
    same = ltt.run_trial(**dict(kw, domain="gridworld:slip=0.3"))
    assert np.array_equal(same["episodes"], slippery["episodes"])


def test_numpy_sarsa_is_the_builtin_sarsa_bit_for_bit():
    python = ltt.run_trial(student=NumpySarsa(400), **grid_protocol())
    builtin = ltt.run_trial(student="sarsa:table", **grid_protocol())
    assert np.array_equal(python["episodes"], builtin["episodes"])
    assert np.array_equal(python["curve"], builtin["curve"])


def test_numpy_sarsa_is_its_twin_under_a_teacher_that_reads_its_intention_and_values():
    acting = ltt.train("gridworld", "q:table", episodes=300, seed=2)
    for teacher in ("mistake:t=1", "ask-uncertain:ask=0.5"):
        kw = dict(grid_protocol(), teacher=teacher, acting_policy=acting, budget=40,
                  intention=True)
        python = ltt.run_trial(student=NumpySarsa(400), **kw)
        builtin = ltt.run_trial(student="sarsa:table", **kw)
        assert python["advice_used"] > 0
        assert np.array_equal(python["episodes"], builtin["episodes"]), teacher
        assert np.array_equal(python["curve"], builtin["curve"]), teacher


def test_a_python_student_learns_and_advice_changes_its_episodes():
    student = NumpySarsa(400)
    r = ltt.run_trial(student=student, **grid_protocol(200))
    scores = r["episodes"]["score"]
    assert scores[-50:].mean() > scores[:50].mean() + 10
    assert student.episodes == 200  # the test episodes did not learn
    acting = ltt.train("gridworld", "q:table", episodes=300, seed=2)
    taught = ltt.run_trial(student=NumpySarsa(400), teacher="early", acting_policy=acting,
                           budget=40, **grid_protocol(200))
    assert taught["advice_used"] == 40
    assert not np.array_equal(taught["episodes"]["score"], scores)


class Dense(ltt.Student):
    """A linear student on Pac-Man's dense custom view, and what it was told."""

    def __init__(self):
        super().__init__(view="custom", epsilon=0.0)
        self.w = np.zeros(7)
        self.seen = []
        self.seed = None

    def begin_trial(self, seed):
        self.seed = seed

    def start_episode(self, obs, test):
        self.seen.append(("start", obs.shape, obs.dtype, test))
        return obs @ self.w

    def step(self, executed, reward, next_obs, test):
        if next_obs is None:
            self.seen.append(("end", executed, test))
            return None
        return next_obs @ self.w


def test_a_python_student_sees_dense_rows_and_the_trials_seed():
    student = Dense()
    ltt.run_trial(student=student, protocol=dict(episodes=1, eval_every=1, eval_games=1), seed=9)
    assert student.seed == 9
    starts = [s for s in student.seen if s[0] == "start"]
    assert [s[3] for s in starts] == [True, False, True]  # evaluate, train, evaluate
    assert starts[0][1][1] == 7 and starts[0][2] == np.float64
    assert student.seen[1][0] == "end"


def test_a_python_students_errors():
    class WrongSize(ltt.Student):
        def start_episode(self, obs, test):
            return [0.0]

        def step(self, executed, reward, next_obs, test):
            return None

    with pytest.raises(ValueError, match="one Q-value per action"):
        ltt.run_trial(domain="gridworld", student=WrongSize(), protocol=dict(episodes=1))

    class Raises(ltt.Student):
        def start_episode(self, obs, test):
            raise KeyError("from start_episode")

    with pytest.raises(KeyError, match="from start_episode"):
        ltt.run_trial(domain="gridworld", student=Raises(), protocol=dict(episodes=1))
    with pytest.raises(ValueError, match="epsilon"):
        NumpySarsa(400, epsilon=2.0)


def test_the_default_budget_is_the_one_the_library_declares():
    import inspect
    assert ltt.DEFAULT_BUDGET == 1000  # the paper's B
    assert inspect.signature(ltt.run_trial).parameters["budget"].default == ltt.DEFAULT_BUDGET


def test_learner_params_are_the_schemas_keys_in_order():
    learner = ltt.Learner("sarsa", domain="gridworld", lambda_=0.5)
    assert list(learner.params) == ["alpha", "epsilon", "gamma", "lambda", "beta"]
    assert learner.params["lambda"] == 0.5
