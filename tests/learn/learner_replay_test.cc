// Both recorded learner trajectories replayed through engine + features + learner:
// every choice and every recorded weight must match exactly.
#include "ltt/domains/pacman/learner_replay.h"

#include <gtest/gtest.h>

#include "reference.h"

namespace ltt {
namespace {

void Replay(const std::string& file, long expected_steps) {
  const std::string path = testing::ReferenceFile("learner-trajectories/" + file);
  const LearnerTrajectory t = ReadLearnerTrajectory(path);
  ASSERT_EQ(t.episodes.size(), 3u);
  const Game game(Maze::A());
  const LearnerReplayResult r = ReplayLearner(game, t, path);
  for (const auto& m : r.mismatches) ADD_FAILURE() << m;
  EXPECT_EQ(r.steps, expected_steps);
  EXPECT_GT(r.weight_checks, 30);
}

TEST(LearnerReplayTest, SarsaCustom) { Replay("sarsa-custom.txt", 1075); }

TEST(LearnerReplayTest, QLambdaCustom) { Replay("qlambda-custom.txt", 890); }

}  // namespace
}  // namespace ltt
