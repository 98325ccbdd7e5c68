// The gridworld's student (tabular Sarsa(lambda), alpha 0.1, epsilon 0.1, gamma 0.95,
// lambda 0.9, Q starting at 0 without bias) learns to reach the goal, and neither its
// learning loop nor an advised one allocates once warm.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "ltt/domains/gridworld/advice_map_teacher.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/domains/gridworld/value_iteration.h"
#include "ltt/learn/agent.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/importance_advising.h"

namespace ltt {
namespace {

TEST(GridworldLearningTest, TheStudentsParameters) {
  const LearnerParams p = GridworldStudentParams();
  EXPECT_EQ(p.alpha, 0.1);
  EXPECT_EQ(p.epsilon, 0.1);
  EXPECT_EQ(p.gamma, 0.95);
  EXPECT_EQ(p.lambda, 0.9);
  EXPECT_NO_THROW(p.Validate());
  const ValueForm form = GridworldValueForm();
  EXPECT_FALSE(form.bias);
  EXPECT_EQ(form.initial_weight, 0.0);
  GridworldEnvironment env;
  auto learner = MakeGridworldStudent(env);
  EXPECT_EQ(learner->algorithm(), "sarsa");
  EXPECT_EQ(learner->q().size(), 400);
  env.Reset(0);
  Observation obs;
  env.Observe(0, obs);
  for (int a = 0; a < 4; ++a) EXPECT_EQ(learner->q().Value(obs.row(a)), 0.0);
}

double MeanScore(const std::vector<EpisodeResult>& episodes, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) sum += episodes[i].score;
  return sum / static_cast<double>(to - from);
}

// Untrained and greedy, the student never learns within the game and ties go to the first
// action, up: it bumps the top border until the step limit (-100). Training online it learns
// within its first episodes; after 300 it reaches the goal almost every time.
TEST(GridworldLearningTest, SarsaLearnsToReachTheGoal) {
  GridworldEnvironment env;
  auto learner = MakeGridworldStudent(env);
  Student student(*learner, 0);
  Rng rng(11);
  TrainingProtocol protocol;
  protocol.episodes = 300;
  protocol.eval_every = 300;
  protocol.eval_games = 20;
  const TrainingResult r = Train(env, student, protocol, RunSeeds{5}, rng);
  ASSERT_EQ(r.curve.size(), 2u);
  EXPECT_LT(r.curve.front().mean_score, -90.0);
  EXPECT_GT(r.curve.back().mean_score, 60.0);  // the best route scores 83 before slips
  const double first = MeanScore(r.training, 0, 20), last = MeanScore(r.training, 280, 300);
  EXPECT_GT(last, first + 20.0);
  EXPECT_GT(last, 50.0);
  const EvaluationStats greedy = Evaluate(env, *learner, 0, 100, 3);
  EXPECT_GT(greedy.mean, 60.0);
  EXPECT_TRUE(learner->q().AllFinite());
}

TEST(GridworldLearningTest, LearningAllocatesNothingOnceWarm) {
  GridworldEnvironment env;
  for (int view : {GridworldEnvironment::kTableView, GridworldEnvironment::kCoordsView}) {
    auto learner =
        MakeLearner("sarsa", env.ViewSize(view), GridworldStudentParams(), GridworldValueForm());
    Student student(*learner, view);
    Rng rng(3);
    RunEpisode(env, student, false, 1, rng);  // warm: storage grows to its size once
    const long before = testing::AllocationCount();
    for (std::uint64_t e = 2; e < 12; ++e) RunEpisode(env, student, false, e, rng);
    EXPECT_EQ(testing::AllocationCount() - before, 0) << "view " << view;
  }
}

TEST(GridworldLearningTest, AdvisingAllocatesNothingOnceWarm) {
  GridworldEnvironment env;
  auto learner = MakeGridworldStudent(env);
  ActingPolicy acting = MakeGridworldActingPolicy();
  ThresholdOptions every;
  every.threshold = 0;
  ImportanceAdvising inner(every);
  AdviceMapTeacher teacher(inner, env);
  Budget budget(1000000);
  AdvisedStudent advised(*learner, 0, acting, teacher, budget, false);
  Rng rng(3);
  RunEpisode(env, advised, false, 1, rng);
  const long before = testing::AllocationCount();
  for (std::uint64_t e = 2; e < 12; ++e) RunEpisode(env, advised, false, e, rng);
  EXPECT_EQ(testing::AllocationCount() - before, 0);
  EXPECT_GT(budget.used(), 100);
  EXPECT_EQ(teacher.total(), budget.used());
}

}  // namespace
}  // namespace ltt
