// One short learning check: a custom-feature Sarsa student trained ~100 episodes scores
// far above the zero-weight learner's ~260.
#include <gtest/gtest.h>

#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"

namespace ltt {
namespace {

TEST(LearningCheckTest, CustomSarsaLearnsQuickly) {
  auto game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {"custom"});
  auto learner = MakeLearner("sarsa", 7, LearnerParams::Defaults("sarsa"));
  Student student(*learner, 0);
  Rng rng(RunSeeds{7}.Exploration());
  TrainingProtocol protocol;
  protocol.episodes = 100;
  protocol.eval_every = 0;
  Train(env, student, protocol, RunSeeds{7}, rng);
  const EvaluationStats stats = Evaluate(env, *learner, 0, 100, 99);
  EXPECT_GT(stats.mean, 1000.0) << "mean " << stats.mean;
}

}  // namespace
}  // namespace ltt
