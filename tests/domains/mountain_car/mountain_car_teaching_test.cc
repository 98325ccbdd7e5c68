// The teaching layer needs nothing of Pac-Man: a tile-coded Mountain Car student trained
// alone becomes the acting policy, and the heuristic teachers advise a new student through
// the same AdvisedStudent, with Q-gaps in this domain's units. Advice makes the early
// episodes shorter, as it should with a teacher that knows the way.
#include <gtest/gtest.h>

#include <memory>

#include "ltt/domains/mountain_car/mountain_car_student.h"
#include "ltt/learn/training.h"
#include "ltt/teach/acting_policy.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/early_advising.h"
#include "ltt/teach/importance_advising.h"

namespace ltt {
namespace {

// An acting policy: Zimmer's student after 300 episodes alone.
std::unique_ptr<Learner> TrainedStudent() {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  Student student(*learner, 0);
  Rng rng(21);
  TrainingProtocol protocol;
  protocol.episodes = 300;
  protocol.eval_every = 0;
  Train(env, student, protocol, RunSeeds{8}, rng);
  return learner;
}

ActingPolicy TrainedActingPolicy() { return ActingPolicy(TrainedStudent()->q(), 0, 1.0); }

TEST(MountainCarTeachingTest, TheActingPolicyClimbsOut) {
  MountainCarEnvironment env;
  auto learner = TrainedStudent();
  const EvaluationStats greedy = Evaluate(env, *learner, 0, 1, 3);
  EXPECT_GT(greedy.mean, -200.0);  // reaches the goal in under 200 steps
}

struct Outcome {
  double first_episodes_mean_length = 0;  // over the first 20 training episodes
  int advice_used = 0;
};

Outcome TrainWith(Teacher* teacher, int budget_size) {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  ActingPolicy acting = TrainedActingPolicy();
  Budget budget(budget_size);
  Rng rng(4);
  TrainingProtocol protocol;
  protocol.episodes = 20;
  protocol.eval_every = 0;
  std::unique_ptr<Agent> agent;
  if (teacher != nullptr)
    agent = std::make_unique<AdvisedStudent>(*learner, 0, acting, *teacher, budget, false);
  else
    agent = std::make_unique<Student>(*learner, 0);
  const TrainingResult r = Train(env, *agent, protocol, RunSeeds{9}, rng);
  Outcome o;
  for (const EpisodeResult& e : r.training) o.first_episodes_mean_length += e.length;
  o.first_episodes_mean_length /= static_cast<double>(r.training.size());
  o.advice_used = budget_size - budget.remaining();
  return o;
}

// 400 pieces of advice guide the first episodes to the goal (about 120 steps each); the
// student alone times out (500 steps) in all of its first 20 episodes.
TEST(MountainCarTeachingTest, EarlyAdvisingSpendsItsBudgetAndShortensTheFirstEpisodes) {
  const Outcome alone = TrainWith(nullptr, 0);
  EarlyAdvising early;
  const Outcome advised = TrainWith(&early, 400);
  EXPECT_EQ(alone.first_episodes_mean_length, 500.0);
  EXPECT_EQ(advised.advice_used, 400);
  EXPECT_LT(advised.first_episodes_mean_length, alone.first_episodes_mean_length);
}

TEST(MountainCarTeachingTest, ImportanceAdvisingAdvisesOnlyWhereTheGapIsLarge) {
  ThresholdOptions huge;
  huge.threshold = 1e9;  // no Q-gap of this domain is that large
  ImportanceAdvising never(huge);
  EXPECT_EQ(TrainWith(&never, 100).advice_used, 0);
  ThresholdOptions zero;
  zero.threshold = 0;  // every state whose actions differ at all
  ImportanceAdvising always(zero);
  EXPECT_EQ(TrainWith(&always, 100).advice_used, 100);
}

}  // namespace
}  // namespace ltt
