// The features' worked example (the initial state, move RIGHT) and properties that need no
// reference.
#include <gtest/gtest.h>

#include <vector>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"

namespace ltt {
namespace {

TEST(FeatureRulesTest, InitialStateMoveRight) {
  const Game game(Maze::A());
  const GameState s = game.NewGame();
  DepthFeatures depth(game.maze_ptr());
  CustomFeatures custom(game.maze_ptr());
  std::vector<double> d(16), c(7);
  depth.Extract(s, Move::kRight, d);
  custom.Extract(s, Move::kRight, c);
  const std::vector<double> expected_depth = {
      1 / 220.0, 6 / 220.0, 9 / 220.0, 18 / 220.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(d, expected_depth);
  const std::vector<double> expected_custom = {192 / 200.0, 180 / 200.0, 168 / 200.0, 156 / 200.0,
                                               1.0,         0.0,         0.0};
  EXPECT_EQ(c, expected_custom);
  // the maze is mirror-symmetric here: LEFT gives the same vectors
  std::vector<double> d_left(16), c_left(7);
  depth.Extract(s, Move::kLeft, d_left);
  custom.Extract(s, Move::kLeft, c_left);
  EXPECT_EQ(d_left, d);
  EXPECT_EQ(c_left, c);
}

TEST(FeatureRulesTest, ValuesStayInRangeAlongAGame) {
  const Game game(Maze::A());
  DepthFeatures depth(game.maze_ptr());
  CustomFeatures custom(game.maze_ptr());
  GameState s = game.NewGame();
  Rng rng(5);
  GhostCommands none{};
  none.fill(Move::kNeutral);
  std::vector<double> d(16), c(7);
  for (int t = 0; t < 400 && !s.game_over; ++t) {
    for (Move m : game.LegalMoves(s)) {
      depth.Extract(s, m, d);
      custom.Extract(s, m, c);
      for (double v : d) {
        ASSERT_GE(v, 0.0);
        ASSERT_LE(v, 2.0);
      }
      for (double v : c) {
        ASSERT_GE(v, 0.0);
        ASSERT_LE(v, 1.0);
      }
    }
    const MoveList& legal = game.LegalMoves(s);
    game.Step(s, legal[static_cast<int>(rng.Below(static_cast<std::uint32_t>(legal.size())))], none,
              rng);
  }
}

TEST(FeatureRulesTest, FactoryNamesAndSizes) {
  EXPECT_EQ(MakeFeatureSet("depth", Maze::A())->size(), 16);
  EXPECT_EQ(MakeFeatureSet("custom", Maze::A())->size(), 7);
  EXPECT_EQ(FeatureSetSize("custom"), 7);
  EXPECT_THROW(MakeFeatureSet("pixels", Maze::A()), Error);
}

}  // namespace
}  // namespace ltt
