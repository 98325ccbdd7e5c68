"""Teachers from Python: registered ones by name, and teachers written in Python that give
bit for bit the trials of their C++ twins."""

import os

import numpy as np
import pytest

import ltt

PAPER_ACTING = os.path.join(os.environ["LTT_SOURCE_DIR"], "data", "policies",
                            "paper-acting-custom-q.policy")
PACMAN = dict(domain="pacman", student="sarsa:custom", acting_policy=PAPER_ACTING, budget=300,
              protocol=dict(episodes=30, eval_every=10, eval_games=5), seed=4)


@pytest.fixture(scope="module")
def grid_acting():
    return ltt.train("gridworld", "q:table", episodes=300, seed=2)


def grid(acting):
    return dict(domain="gridworld", student="sarsa:table", acting_policy=acting, budget=40,
                protocol=dict(episodes=40, eval_every=10, eval_games=5), seed=6)


class Importance(ltt.Teacher):
    """Importance Advising: advise where the acting policy's gap exceeds t (strict)."""

    def __init__(self, t):
        super().__init__()
        self.t = t

    def should_advise(self, context):
        return context.gap > self.t


class Early(ltt.Teacher):
    """Early Advising: every decision while the budget lasts."""

    def should_advise(self, context):
        return True


class AskUncertain(ltt.Teacher):
    """The student asks where its own values barely separate its moves."""

    def __init__(self, ask):
        super().__init__()
        self.ask = ask

    def should_advise(self, context):
        q = context.student_q
        gap = q.max() - q.min() if len(q) >= 2 else 0.0
        return gap < self.ask


class Mistake(ltt.Teacher):
    """Mistake Correcting: important states where the announced move is not the teacher's."""

    needs_intention = True

    def __init__(self, t):
        super().__init__()
        self.t = t

    def should_advise(self, context):
        return context.gap > self.t and context.intended != context.greedy


def same(a, b):
    assert np.array_equal(a["curve"], b["curve"])
    assert np.array_equal(a["episodes"], b["episodes"])
    for key in ("advice_used", "budget_finish_episode", "average_score", "mean_training_score"):
        assert a[key] == b[key], key


def test_registered_teacher_by_name_is_the_spec_text():
    teacher = ltt.Teacher("importance", t=150)
    assert teacher.spec == "importance:t=150" and teacher.name == "importance"
    same(ltt.run_trial(teacher=teacher, **PACMAN), ltt.run_trial(teacher="importance:t=150", **PACMAN))
    assert ltt.Teacher("mistake").needs_intention


def test_bad_teacher_params_raise_the_parsers_error():
    with pytest.raises(ValueError, match="t=-1"):
        ltt.Teacher("importance", t=-1)
    with pytest.raises(ValueError, match="importanse"):
        ltt.Teacher("importanse")
    with pytest.raises(ValueError, match="tt"):
        ltt.Teacher("importance", tt=3)


def test_python_importance_is_its_cpp_twin_on_pacman():
    r = ltt.run_trial(teacher=Importance(150), **PACMAN)
    assert 0 < r["advice_used"] <= 300
    same(r, ltt.run_trial(teacher="importance:t=150", **PACMAN))


def test_python_early_is_its_cpp_twin_on_pacman():
    r = ltt.run_trial(teacher=Early(), **PACMAN)
    assert r["advice_used"] == 300 and r["budget_finish_episode"] is not None
    same(r, ltt.run_trial(teacher="early", **PACMAN))


def test_python_teachers_are_their_twins_on_the_gridworld(grid_acting):
    setup = grid(grid_acting)
    same(ltt.run_trial(teacher=Importance(1.0), **setup),
         ltt.run_trial(teacher="importance:t=1", **setup))
    same(ltt.run_trial(teacher=Early(), **setup), ltt.run_trial(teacher="early", **setup))
    asked = ltt.run_trial(teacher=AskUncertain(0.5), **setup)
    assert asked["advice_used"] > 0
    same(asked, ltt.run_trial(teacher="ask-uncertain:ask=0.5", **setup))


def test_python_ask_uncertain_is_its_twin_on_pacman():
    same(ltt.run_trial(teacher=AskUncertain(20), **PACMAN),
         ltt.run_trial(teacher="ask-uncertain:ask=20", **PACMAN))


def test_intention_reaches_a_python_teacher():
    with pytest.raises(ValueError, match="intended"):
        ltt.run_trial(teacher=Mistake(100), **PACMAN)
    r = ltt.run_trial(teacher=Mistake(100), intention=True, **PACMAN)
    same(r, ltt.run_trial(teacher="mistake:t=100", intention=True, **PACMAN))


class Recorder(ltt.Teacher):
    """Advises nothing and records what the run tells it."""

    def __init__(self):
        super().__init__()
        self.calls = []
        self.kept = None

    def begin_episode(self, episode):
        self.calls.append(("begin", episode))

    def should_advise(self, context):
        if self.kept is None:
            self.kept = context
            self.first = dict(features=context.acting_features, values=context.values,
                              greedy=context.greedy, worst=context.worst, gap=context.gap,
                              intended=context.intended, left=context.budget_left,
                              total=context.budget_total, episode=context.student_episode,
                              step=context.episode_step, student_q=context.student_q,
                              n=context.num_actions)
        return False

    def after_step(self, reward, episode_end):
        if episode_end:
            self.calls.append(("last step", reward))

    def end_episode(self, score):
        self.calls.append(("end", score))


def test_a_python_teacher_sees_the_context_and_the_lifecycle():
    recorder = Recorder()
    r = ltt.run_trial(teacher=recorder, intention=True,
                      **dict(PACMAN, protocol=dict(episodes=2, eval_every=0)))
    assert r["advice_used"] == 0
    f = recorder.first
    assert f["features"].shape == (f["n"], 7) and f["values"].shape == (f["n"],)
    assert f["greedy"] == int(np.argmax(f["values"])) and f["worst"] == int(np.argmin(f["values"]))
    assert f["gap"] == f["values"].max() - f["values"].min()
    assert f["intended"] in range(f["n"]) and f["student_q"].shape == (f["n"],)
    assert (f["left"], f["total"], f["episode"], f["step"]) == (300, 300, 0, 0)
    assert [c[0] for c in recorder.calls] == ["begin", "last step", "end"] * 2
    assert recorder.calls[2][1] == r["episodes"]["score"][0]
    with pytest.raises(ValueError, match="valid only during"):
        recorder.kept.gap  # noqa: B018


class Alternate(ltt.Teacher):
    """Advises at every other decision and records what after_decision says was executed."""

    def __init__(self):
        super().__init__()
        self.asked = []    # (greedy, intended, advised) at each should_advise
        self.decided = []  # (action, advised) at each after_decision

    def should_advise(self, context):
        advise = len(self.asked) % 2 == 1
        self.asked.append((context.greedy, context.intended, advise))
        return advise

    def after_decision(self, action, advised):
        self.decided.append((action, advised))


def test_after_decision_names_the_executed_action():
    teacher = Alternate()
    r = ltt.run_trial(teacher=teacher, intention=True,
                      **dict(PACMAN, budget=25, protocol=dict(episodes=2, eval_every=1,
                                                              eval_games=2)))
    # one after_decision for each decision shown, none in the evaluation games
    assert len(teacher.decided) == len(teacher.asked) == 50
    assert r["advice_used"] == 25 == sum(advised for _, advised in teacher.decided)
    for (greedy, intended, advise), (action, advised) in zip(teacher.asked, teacher.decided):
        assert advised == advise
        assert action == (greedy if advise else intended)


def test_sparse_acting_features_are_refused_with_a_clear_error(grid_acting):
    class ReadsFeatures(ltt.Teacher):
        def should_advise(self, context):
            return context.acting_features.sum() > 0

    with pytest.raises(ValueError, match="sparse"):
        ltt.run_trial(teacher=ReadsFeatures(), **grid(grid_acting))


class Boom(RuntimeError):
    pass


def test_an_exception_in_a_python_teacher_leaves_run_trial_as_itself():
    class Raises(ltt.Teacher):
        def should_advise(self, context):
            if context.episode_step == 3:
                raise Boom("from should_advise")
            return False

    with pytest.raises(Boom, match="from should_advise"):
        ltt.run_trial(teacher=Raises(), **PACMAN)


def test_a_teacher_without_should_advise_is_refused():
    with pytest.raises(ValueError, match="should_advise"):
        ltt.run_trial(teacher=type("Empty", (ltt.Teacher,), {})(), **PACMAN)


def test_a_python_teacher_may_draw_from_the_trials_stream():
    class Coin(ltt.Teacher):
        def should_advise(self, context):
            return context.random() < 0.05

    a = ltt.run_trial(teacher=Coin(), **PACMAN)
    b = ltt.run_trial(teacher=Coin(), **PACMAN)
    # spread over many episodes, where early advising spends it all in the first ones
    assert (a["episodes"]["advice"] > 0).sum() > 3
    assert np.array_equal(a["episodes"], b["episodes"])
