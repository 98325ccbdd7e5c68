// The advised student on the real game: the budget, test episodes, intention, and that
// advice is what gets executed.
#include "ltt/teach/advised_student.h"

#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/teach/early_advising.h"
#include "ltt/teach/importance_advising.h"

namespace ltt {
namespace {

// Advises at random with probability p and counts its calls.
class CountingTeacher final : public Teacher {
 public:
  explicit CountingTeacher(double p, bool needs = false) : p_(p), needs_(needs) {}
  std::string name() const override { return "counting"; }
  bool needs_intention() const override { return needs_; }
  bool ShouldAdvise(const AdviceContext& c, Rng& rng) override {
    ++calls;
    last_budget = c.budget_left;
    EXPECT_EQ(c.intended.has_value(), needs_);
    return rng.Uniform() < p_;
  }
  void EndSession() override { ++sessions_ended; }
  int calls = 0, last_budget = -1, sessions_ended = 0;

 private:
  double p_;
  bool needs_;
};

class AdvisedStudentTest : public ::testing::Test {
 protected:
  std::shared_ptr<const Game> game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env{game, std::make_shared<StandardGhosts>(), {"depth", "custom"}};
  std::unique_ptr<Learner> student = MakeLearner("sarsa", 16, LearnerParams::Defaults("sarsa"));
  ActingPolicy acting{ActingQ(), 1};
  Rng rng{3};

  static LinearQ ActingQ() {
    LinearQ q(7);
    q.SetWeights(1000.0, {74.0, 36.0, 28.0, 33.0, 147.0, 57.0, 144.0});
    return q;
  }
};

TEST_F(AdvisedStudentTest, BudgetIsNeverExceededAndSpentOnlyOnAdvice) {
  CountingTeacher teacher(0.3);
  Budget budget(40);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, false);
  int advice = 0;
  for (int e = 0; e < 5; ++e) {
    advised.set_episode(e);
    RunEpisode(env, advised, false, DeriveSeed(1, static_cast<std::uint64_t>(e)), rng);
    advice += advised.advice_this_episode();
    ASSERT_GE(budget.remaining(), 0);
  }
  EXPECT_EQ(advice, budget.used());
  EXPECT_EQ(budget.used(), 40);
  EXPECT_GT(teacher.calls, 40);       // it was asked more often than it advised
  EXPECT_EQ(teacher.last_budget, 1);  // never asked with nothing left
  EXPECT_EQ(teacher.sessions_ended, 1);
  ASSERT_TRUE(advised.budget_finish_episode().has_value());
}

TEST_F(AdvisedStudentTest, ZeroBudgetNeverConsultsTheTeacher) {
  CountingTeacher teacher(1.0);
  Budget budget(0);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, false);
  RunEpisode(env, advised, false, 5, rng);
  EXPECT_EQ(teacher.calls, 0);
  EXPECT_EQ(budget.used(), 0);
}

TEST_F(AdvisedStudentTest, TestEpisodesAreNeverAdvised) {
  CountingTeacher teacher(1.0);
  Budget budget(1000);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, false);
  const auto before = student->q().AllWeights();
  RunEpisode(env, advised, /*test=*/true, 5, rng);
  EXPECT_EQ(teacher.calls, 0);
  EXPECT_EQ(budget.used(), 0);
  EXPECT_EQ(student->q().AllWeights(), before);
}

TEST_F(AdvisedStudentTest, IntentionIsShownOnlyWhenAnnounced) {
  CountingTeacher needs(0.5, /*needs=*/true);
  Budget budget(1000);
  EXPECT_THROW(AdvisedStudent(*student, 0, acting, needs, budget, /*intention_known=*/false),
               Error);
  AdvisedStudent advised(*student, 0, acting, needs, budget, true);
  RunEpisode(env, advised, false, 5, rng);  // CountingTeacher checks intended is present
  ThresholdOptions o;
  MistakeCorrecting mistake(o);
  try {
    AdvisedStudent refused(*student, 0, acting, mistake, budget, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs the student's intended action"), std::string::npos);
  }
}

TEST_F(AdvisedStudentTest, AdviceIsTheActingPolicysGreedyMoveAndIsExecuted) {
  EarlyAdvising teacher;
  Budget budget(1000);
  AdvisedStudent advised(*student, 0, acting, teacher, budget, false);
  env.Reset(9);
  advised.set_episode(0);
  advised.StartEpisode(env, false, rng);
  Observation acting_obs;
  for (int t = 0; t < 50 && !env.terminal(); ++t) {
    env.Observe(1, acting_obs);
    const ActingValues v = acting.Evaluate(acting_obs);
    const int action = advised.Act(env, rng);
    EXPECT_EQ(action, acting_obs.action(v.best));
    EXPECT_EQ(student->executed(), v.best);
    advised.AfterStep(env, env.Step(action), rng);
  }
  EXPECT_GT(budget.used(), 0);
}

}  // namespace
}  // namespace ltt
