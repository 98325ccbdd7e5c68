// Every recorded reference engine step, replayed with exact state-string equality.
#include "ltt/domains/pacman/engine/engine_replay.h"

#include <gtest/gtest.h>

#include "reference.h"

namespace ltt {
namespace {

TEST(EngineReplayTest, EveryReferenceStepMatches) {
  const Game game(Maze::A());
  const auto runs = ReadEngineTrajectories(testing::ReferenceFile("engine-trajectories.txt"));
  ASSERT_EQ(runs.size(), 3u);
  const EngineReplayResult result = ReplayEngine(game, runs);
  if (result.mismatch) {
    const ReplayMismatch& m = *result.mismatch;
    FAIL() << m.trajectory << " step " << m.step << " (line " << m.line << ")\nexpected "
           << m.expected << " over=" << m.expected_game_over << "\nactual   " << m.actual
           << " over=" << m.actual_game_over;
  }
  EXPECT_EQ(result.steps_matched, 927);
}

TEST(EngineReplayTest, ADeliberateMismatchIsReported) {
  const Game game(Maze::A());
  auto runs = ReadEngineTrajectories(testing::ReferenceFile("engine-trajectories.txt"));
  runs[0].steps[4].pacman = Opposite(runs[0].steps[4].pacman);
  const EngineReplayResult result = ReplayEngine(game, runs);
  ASSERT_TRUE(result.mismatch.has_value());
  EXPECT_EQ(result.mismatch->step, 5);
  EXPECT_EQ(result.steps_matched, 4);
}

}  // namespace
}  // namespace ltt
