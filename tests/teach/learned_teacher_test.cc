// Q-Teaching's reward, the teaching state, and where sessions end.
#include "ltt/teach/learned_teacher.h"

#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/teaching_run.h"

// its own namespace: a unity build compiles this file with the other tests of its folder
namespace ltt::learned_teacher_test {
namespace {

struct Scripted {
  Observation acting;
  ActingValues values;
  Scripted() {
    acting.Reset(3, 7);
    for (int a = 0; a < 3; ++a) {
      acting.set_action(a, a);
      auto row = acting.mutable_features(a);
      for (int k = 0; k < 7; ++k) row[static_cast<std::size_t>(k)] = 0.1 * (a + 1);
    }
    values.num_actions = 3;
    values.q = {50.0, 80.0, 20.0, 0.0};
    values.best = 1;
    values.worst = 2;
    values.gap = 60.0;
  }
  AdviceContext Context(std::optional<int> intended) const {
    return AdviceContext{acting, values, intended, 500, 1000, 100, 3};
  }
};

// A teacher whose Q_T makes `advise` (or not) the greedy teaching action.
std::unique_ptr<LearnedTeacher> Forced(TeacherKind kind, bool intention, bool advise) {
  LearnedTeacherConfig c;
  c.kind = kind;
  c.intention_known = intention;
  std::unique_ptr<LearnedTeacher> t = MakeLearnedTeacher(c);
  std::vector<double> w(static_cast<std::size_t>(c.num_weights()), 0.0);
  const int block = c.state_size() + 1;
  w[static_cast<std::size_t>((advise ? 1 : 0) * block + c.state_size())] =
      10.0;  // that action's bias
  t->q_learner().q().SetWeights(0.0, w);
  t->SetTraining(false, 0.0);
  t->BeginSession();
  return t;
}

Rng rng(2);

TEST(LearnedTeacherTest, OffStudentRewardIsTheGap) {
  const std::unique_ptr<LearnedTeacher> t_owner = Forced(TeacherKind::kQTeachOff, false, true);
  LearnedTeacher& t = *t_owner;
  const Scripted s;
  EXPECT_FALSE(t.needs_intention());
  EXPECT_TRUE(t.ShouldAdvise(s.Context(std::nullopt), rng));
  EXPECT_DOUBLE_EQ(t.pending_reward(), 60.0);  // Q(a*) - min Q
}

TEST(LearnedTeacherTest, OnStudentRewardComparesWithTheIntention) {
  const std::unique_ptr<LearnedTeacher> t_owner = Forced(TeacherKind::kQTeachOn, true, true);
  LearnedTeacher& t = *t_owner;
  const Scripted s;
  EXPECT_TRUE(t.needs_intention());
  EXPECT_TRUE(t.ShouldAdvise(s.Context(0), rng));
  EXPECT_DOUBLE_EQ(t.pending_reward(), 30.0);  // Q(a*) - Q(intended)
  EXPECT_TRUE(t.ShouldAdvise(s.Context(1), rng));
  EXPECT_DOUBLE_EQ(t.pending_reward(), 0.0);  // the student intended a* already
}

TEST(LearnedTeacherTest, NoAdviceEarnsNothing) {
  const std::unique_ptr<LearnedTeacher> t_owner = Forced(TeacherKind::kQTeachOff, false, false);
  LearnedTeacher& t = *t_owner;
  const Scripted s;
  EXPECT_FALSE(t.ShouldAdvise(s.Context(std::nullopt), rng));
  EXPECT_DOUBLE_EQ(t.pending_reward(), 0.0);
}

TEST(LearnedTeacherTest, ZimmerRewardIsScaledStudentRewardPlusImprovementBonus) {
  const std::unique_ptr<LearnedTeacher> t_owner = Forced(TeacherKind::kZimmer, true, false);
  LearnedTeacher& t = *t_owner;
  const Scripted s;
  t.ShouldAdvise(s.Context(0), rng);
  t.AfterStudentStep(50.0, false);
  EXPECT_DOUBLE_EQ(t.pending_reward(), 0.5);
  t.EndStudentEpisode(1000.0);  // first episode: no bonus
  EXPECT_DOUBLE_EQ(t.pending_reward(), 0.5);
  t.ShouldAdvise(s.Context(0), rng);
  t.EndStudentEpisode(1300.0);  // 300 above the mean of the previous episodes
  EXPECT_DOUBLE_EQ(t.pending_reward(), 3.0);
}

TEST(LearnedTeacherTest, ZimmerBonusComparesWithTheLastTenEpisodesOnly) {
  const std::unique_ptr<LearnedTeacher> t_owner = Forced(TeacherKind::kZimmer, true, false);
  LearnedTeacher& t = *t_owner;
  const Scripted s;
  // two poor episodes, then ten at 1000: the two have left the window by the 13th
  for (int e = 0; e < 12; ++e) {
    t.ShouldAdvise(s.Context(0), rng);
    t.EndStudentEpisode(e < 2 ? 0.0 : 1000.0);
  }
  t.ShouldAdvise(s.Context(0), rng);
  t.EndStudentEpisode(1500.0);
  EXPECT_DOUBLE_EQ(t.pending_reward(), 5.0);  // (1500 - 1000) / 100, not (1500 - 833) / 100
}

// The weight on one teaching-state feature of the advise block, read back through Q_T:
// with every other weight zero, Q_T(advise) is exactly that feature's value.
double AdviseFeature(LearnedTeacherConfig c, int index, const AdviceContext& context) {
  const std::unique_ptr<LearnedTeacher> t_owner = MakeLearnedTeacher(c);
  LearnedTeacher& t = *t_owner;
  std::vector<double> w(static_cast<std::size_t>(c.num_weights()), 0.0);
  w[static_cast<std::size_t>(c.state_size() + 1 + index)] = 1.0;
  t.q_learner().q().SetWeights(0.0, w);
  t.SetTraining(false, 0.0);
  t.BeginSession();
  t.ShouldAdvise(context, rng);
  return t.q_learner().cached_q(1);
}

TEST(LearnedTeacherTest, GapFeatureAddsTheScaledGapAndTheMistakeSize) {
  const Scripted s;
  LearnedTeacherConfig c;
  EXPECT_EQ(c.state_size(), 3 + 7);  // the paper's state: f1, f2, f3, phi_Sigma
  c.gap_scale = 100.0;
  EXPECT_EQ(c.state_size(), 3 + 1 + 7);
  EXPECT_DOUBLE_EQ(AdviseFeature(c, 3, s.Context(std::nullopt)), 0.6);  // gap 60 / 100
  c.intention_known = true;                                             // f4, gap, mistake
  EXPECT_EQ(c.state_size(), 4 + 2 + 7);
  // the student intends action 0 (Q 50): advice would gain 80 - 50
  EXPECT_DOUBLE_EQ(AdviseFeature(c, 4, s.Context(0)), 0.6);
  EXPECT_DOUBLE_EQ(AdviseFeature(c, 5, s.Context(0)), 0.3);
  EXPECT_DOUBLE_EQ(AdviseFeature(c, 5, s.Context(1)), 0.0);  // it intends the best move
  c.acting_state = false;
  EXPECT_EQ(c.state_size(), 4 + 2);
  c.budget_feature = false;  // f1, f3, f4, gap, mistake
  EXPECT_EQ(c.state_size(), 3 + 2);
  EXPECT_DOUBLE_EQ(AdviseFeature(c, 1, s.Context(0)), 0.2);  // f3: episode 100 / H 500
  c.gap_scale = -1.0;
  EXPECT_THROW(c.Validate(), Error);
}

TEST(LearnedTeacherTest, SharedValueGivesBothActionsTheValueBlock) {
  // weight 1 on the first feature (f1 = 0 here) and 2 on the bias of block 0, 5 on the bias
  // of block 1: separate values give no-advise 2 and advise 5; the shared form gives
  // no-advise V = 2 and advise V + A = 7
  for (const bool shared : {false, true}) {
    LearnedTeacherConfig c;
    c.value_form = shared ? TeachingValueForm::kShared : TeachingValueForm::kSeparate;
    const std::unique_ptr<LearnedTeacher> t_owner = MakeLearnedTeacher(c);
    LearnedTeacher& t = *t_owner;
    std::vector<double> w(static_cast<std::size_t>(c.num_weights()), 0.0);
    const int block = c.state_size() + 1;
    w[static_cast<std::size_t>(block - 1)] = 2.0;
    w[static_cast<std::size_t>(2 * block - 1)] = 5.0;
    t.q_learner().q().SetWeights(0.0, w);
    t.SetTraining(false, 0.0);
    t.BeginSession();
    const Scripted s;
    EXPECT_TRUE(t.ShouldAdvise(s.Context(std::nullopt), rng));
    EXPECT_DOUBLE_EQ(t.q_learner().cached_q(0), 2.0);
    EXPECT_DOUBLE_EQ(t.q_learner().cached_q(1), shared ? 7.0 : 5.0);
  }
}

TEST(LearnedTeacherTest, ConfigurationsThatNeedIntentionAreRefused) {
  LearnedTeacherConfig c;
  c.kind = TeacherKind::kQTeachOn;
  c.intention_known = false;
  EXPECT_THROW(MakeLearnedTeacher(c), Error);
  c.kind = TeacherKind::kZimmer;
  EXPECT_THROW(MakeLearnedTeacher(c), Error);
}

class SessionTest : public ::testing::Test {
 protected:
  std::shared_ptr<const Game> game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env{game, std::make_shared<StandardGhosts>(), {"depth", "custom"}};
  ActingPolicy acting{ActingQ(), 1};
  static LinearQ ActingQ() {
    LinearQ q(7);
    q.SetWeights(1000.0, {74.0, 36.0, 28.0, 33.0, 147.0, 57.0, 144.0});
    return q;
  }
  TeacherTrainingResult Train(TeacherKind kind, int budget, int horizon, int sessions) {
    LearnedTeacherConfig c;
    c.kind = kind;
    c.intention_known = kind != TeacherKind::kQTeachOff;
    c.budget = budget;
    c.horizon = horizon;
    const std::unique_ptr<LearnedTeacher> teacher_owner = MakeLearnedTeacher(c);
    LearnedTeacher& teacher = *teacher_owner;
    TeacherTrainingSetup setup;
    setup.sessions = sessions;
    setup.budget = budget;
    setup.horizon = horizon;
    setup.zimmer_span = horizon;
    setup.intention_known = c.intention_known;
    return TrainTeacher(
        env, [] { return MakeLearner("sarsa", 16, LearnerParams::Defaults("sarsa")); }, 0, acting,
        teacher, setup, 11);
  }
};

TEST_F(SessionTest, QTeachingSessionEndsWhenTheBudgetRunsOut) {
  const TeacherTrainingResult r = Train(TeacherKind::kQTeachOff, 30, 1000, 3);
  ASSERT_EQ(r.session_episodes.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT(r.session_episodes[k], 1000);
    EXPECT_EQ(r.budget_finish[k], r.session_episodes[k]);  // it ended in that episode
  }
}

TEST_F(SessionTest, QTeachingSessionEndsAtTheHorizon) {
  const TeacherTrainingResult r = Train(TeacherKind::kQTeachOn, 1000000, 3, 2);
  for (int episodes : r.session_episodes) EXPECT_EQ(episodes, 3);
  EXPECT_DOUBLE_EQ(r.mean_session_episodes, 3.0);
}

TEST_F(SessionTest, ZimmerSessionSpansTheWholeRun) {
  const TeacherTrainingResult r = Train(TeacherKind::kZimmer, 20, 4, 2);
  for (int episodes : r.session_episodes) EXPECT_EQ(episodes, 4);
}

// Zimmer's reward is the student's later progress: the episodes after the budget ran out
// still reach the teacher (their scores are its reward), and the session lasts the span.
class CountingZimmer final : public Teacher {
 public:
  std::string name() const override { return "counting"; }
  bool observes_whole_run() const override { return true; }
  bool ShouldAdvise(const AdviceContext&, Rng&) override { return true; }
  void AfterStudentStep(double, bool) override { ++steps; }
  void EndStudentEpisode(double) override { ++episodes; }
  void EndSession() override { ++sessions_ended; }
  int steps = 0, episodes = 0, sessions_ended = 0;
};

TEST_F(SessionTest, ATeacherThatObservesTheWholeRunSeesEpisodesAfterTheBudget) {
  auto student = MakeLearner("sarsa", 16, LearnerParams::Defaults("sarsa"));
  CountingZimmer teacher;
  Budget budget(5);  // spent within the first episode
  AdvisedStudent advised(*student, 0, acting, teacher, budget, true);
  Rng r(3);
  long steps = 0;
  for (int e = 0; e < 3; ++e) {
    advised.set_episode(e);
    steps += RunEpisode(env, advised, false, 100 + static_cast<std::uint64_t>(e), r).length;
  }
  EXPECT_TRUE(budget.exhausted());
  EXPECT_EQ(teacher.episodes, 3);
  EXPECT_EQ(teacher.steps, steps);
  EXPECT_EQ(teacher.sessions_ended, 0);  // the session lasts until the run stops teaching
  advised.StopTeaching();
  EXPECT_EQ(teacher.sessions_ended, 1);
}

TEST_F(SessionTest, TrainingIsDeterministicAndLearns) {
  auto weights = [&] {
    LearnedTeacherConfig c;
    c.budget = 50;
    const std::unique_ptr<LearnedTeacher> teacher_owner = MakeLearnedTeacher(c);
    LearnedTeacher& teacher = *teacher_owner;
    TeacherTrainingSetup setup;
    setup.sessions = 2;
    setup.budget = 50;
    setup.horizon = 20;
    TrainTeacher(
        env, [] { return MakeLearner("sarsa", 16, LearnerParams::Defaults("sarsa")); }, 0, acting,
        teacher, setup, 5);
    return teacher.q_learner().q().AllWeights();
  };
  const auto a = weights(), b = weights();
  EXPECT_EQ(a, b);
  bool moved = false;
  for (double w : a) moved |= w != 0.0;
  EXPECT_TRUE(moved);
}

}  // namespace
}  // namespace ltt::learned_teacher_test
