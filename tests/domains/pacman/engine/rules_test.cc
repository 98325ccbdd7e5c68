// One engine rule per test (the reference engine's step, game.h), on tiny mazes written inline.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/engine/state_string.h"

namespace ltt {
namespace {

// Nodes: row 1 is 0..8 (x 1..9), row 2 is 9..13 (x 1, 3, 5, 7, 9), row 3 is 14..22
// (x 1..9, each with a pill), lair 23. Junctions: 2, 4, 6 (top) and 16, 18, 20 (bottom).
// The ghost start is 4; the power pill is on 13.
constexpr const char* kLadder =
    "###########\n"
    "#P___G____#\n"
    "#_#_#_#_#o#\n"
    "#.........#\n"
    "###########\n"
    "L##########\n";

class RulesTest : public ::testing::Test {
 protected:
  Game game{Maze::Parse(kLadder, "ladder.maze")};
  Rng rng{1};
  GhostCommands none{Move::kNeutral, Move::kNeutral, Move::kNeutral, Move::kNeutral};

  // A new game with Pac-Man standing still on `node`, whose pill (if any) is gone.
  GameState StartAt(int node) {
    GameState s = game.NewGame();
    s.pacman_node = node;
    s.pacman_last_move = Move::kNeutral;
    if (game.maze().pill_index(node) >= 0) s.pills.reset(game.maze().pill_index(node));
    return s;
  }
  // Puts ghost g outside the lair.
  static void Place(GameState& s, int g, int node, Move last, int edible = 0) {
    GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    ghost.node = static_cast<std::int16_t>(node);
    ghost.last_move = last;
    ghost.lair_time = 0;
    ghost.edible_time = static_cast<std::int16_t>(edible);
  }
};

TEST_F(RulesTest, MazeLayoutIsWhatTheTestsAssume) {
  const Maze& m = game.maze();
  EXPECT_EQ(m.num_nodes(), 24);
  EXPECT_EQ(m.NodeAt(9, 2), 13);
  EXPECT_EQ(m.power_pill_index(13), 0);
  EXPECT_EQ(m.pill_node(0), 14);
  EXPECT_EQ(m.ghost_start(), 4);
  EXPECT_EQ(m.lair(), 23);
  EXPECT_TRUE(m.is_junction(2) && m.is_junction(4) && m.is_junction(18));
  EXPECT_EQ(m.distance(14, 16), 2);
}

TEST_F(RulesTest, IllegalCommandKeepsGoingElseStays) {
  GameState s = StartAt(1);
  s.pacman_last_move = Move::kRight;
  game.Step(s, Move::kUp, none, rng);  // UP is a wall: keep going RIGHT
  EXPECT_EQ(s.pacman_node, 2);
  EXPECT_EQ(s.pacman_last_move, Move::kRight);
  s.pacman_node = 0;
  s.pacman_last_move = Move::kLeft;
  game.Step(s, Move::kUp, none, rng);  // neither UP nor LEFT exists at the corner: stay
  EXPECT_EQ(s.pacman_node, 0);
  EXPECT_EQ(s.pacman_last_move, Move::kNeutral);
  game.Step(s, Move::kNeutral, none, rng);
  EXPECT_EQ(s.pacman_node, 0);
  game.Step(s, Move::kRight, none, rng);
  EXPECT_EQ(s.pacman_node, 1);
  game.Step(s, Move::kLeft, none, rng);  // Pac-Man may reverse freely
  EXPECT_EQ(s.pacman_node, 0);
}

TEST_F(RulesTest, GhostsIgnoreReverseCommands) {
  GameState s = StartAt(14);
  Place(s, 0, 7, Move::kRight);
  GhostCommands reverse = none;
  reverse[0] = Move::kLeft;
  game.Step(s, Move::kNeutral, reverse, rng);
  EXPECT_EQ(s.ghosts[0].node, 8);  // kept going
  EXPECT_EQ(s.ghosts[0].last_move, Move::kRight);
  // at the corner the only non-reverse move is forced, whatever the command
  game.Step(s, Move::kNeutral, reverse, rng);
  EXPECT_EQ(s.ghosts[0].node, 13);
  EXPECT_EQ(s.ghosts[0].last_move, Move::kDown);
}

TEST_F(RulesTest, GhostTakesLegalNonReverseCommandAtJunction) {
  GameState s = StartAt(14);
  Place(s, 0, 5, Move::kLeft);
  GhostCommands down = none;
  down[0] = Move::kDown;
  game.Step(s, Move::kNeutral, none, rng);  // no command: keep going
  EXPECT_EQ(s.ghosts[0].node, 4);
  game.Step(s, Move::kNeutral, down, rng);
  EXPECT_EQ(s.ghosts[0].node, 11);
  EXPECT_EQ(s.ghosts[0].last_move, Move::kDown);
}

TEST_F(RulesTest, PowerPillReversesGhostsAndMakesThemEdible) {
  GameState s = StartAt(8);
  s.pacman_last_move = Move::kRight;
  Place(s, 0, 16, Move::kRight);
  const StepEvents ev = game.Step(s, Move::kDown, none, rng);  // onto the power pill at 13
  EXPECT_TRUE(ev.power_pill_eaten);
  EXPECT_EQ(ev.reward, 50);
  EXPECT_EQ(s.ghosts[0].last_move, Move::kLeft);
  EXPECT_EQ(s.ghosts[0].node, 15);
  EXPECT_EQ(s.ghosts[0].edible_time, 199);  // 200, minus one at the end of the step
  EXPECT_EQ(s.ghosts[1].edible_time, 0);    // ghosts in the lair are not made edible
  EXPECT_FALSE(s.power_pill_present(0));
}

TEST_F(RulesTest, EdibleGhostsMoveEveryOtherStep) {
  GameState s = StartAt(1);
  Place(s, 0, 15, Move::kRight, /*edible=*/10);  // even: stays
  game.Step(s, Move::kNeutral, none, rng);
  EXPECT_EQ(s.ghosts[0].node, 15);
  EXPECT_EQ(s.ghosts[0].edible_time, 9);
  game.Step(s, Move::kNeutral, none, rng);  // odd: moves
  EXPECT_EQ(s.ghosts[0].node, 16);
  EXPECT_EQ(s.ghosts[0].edible_time, 8);
}

TEST_F(RulesTest, EatDistanceIsTwoByShortestPath) {
  GameState far = StartAt(14);
  Place(far, 0, 17, Move::kRight);  // moves to 18: distance 4
  EXPECT_FALSE(game.Step(far, Move::kNeutral, none, rng).caught);
  GameState three = StartAt(14);
  Place(three, 0, 18, Move::kLeft);  // moves to 17: distance 3
  EXPECT_FALSE(game.Step(three, Move::kNeutral, none, rng).caught);
  GameState two = StartAt(14);
  Place(two, 0, 17, Move::kLeft);  // moves to 16: distance 2
  const StepEvents ev = game.Step(two, Move::kNeutral, none, rng);
  EXPECT_TRUE(ev.caught);
  EXPECT_TRUE(ev.game_over);
  EXPECT_TRUE(two.game_over);
}

TEST_F(RulesTest, EatingAnEdibleGhostSendsItToTheLair) {
  GameState s = StartAt(14);
  Place(s, 0, 17, Move::kLeft, /*edible=*/9);  // odd: moves to 16, distance 2
  const StepEvents ev = game.Step(s, Move::kNeutral, none, rng);
  EXPECT_EQ(ev.ghosts_eaten, 1);
  EXPECT_EQ(ev.reward, 200);
  EXPECT_FALSE(s.game_over);
  EXPECT_EQ(s.ghosts[0].node, game.maze().lair());
  EXPECT_EQ(s.ghosts[0].lair_time, 39);  // 40, minus one in the same step
  EXPECT_EQ(s.ghosts[0].edible_time, 0);
  EXPECT_EQ(s.ghosts[0].last_move, Move::kNeutral);
}

TEST_F(RulesTest, CaptureEndsTheContactCheck) {
  GameState s = StartAt(14);
  Place(s, 0, 16, Move::kLeft);                 // moves to 15: catches Pac-Man
  Place(s, 1, 17, Move::kLeft, /*edible=*/9);   // moves to 16: would be eaten
  Place(s, 2, 5, Move::kRight, /*edible=*/11);  // far away, edible
  const StepEvents ev = game.Step(s, Move::kNeutral, none, rng);
  EXPECT_TRUE(ev.caught);
  EXPECT_EQ(ev.ghosts_eaten, 0);
  EXPECT_EQ(s.ghosts[1].node, 16);
  EXPECT_EQ(s.ghosts[1].edible_time, 9);  // not eaten, and no decrement after a capture
  EXPECT_EQ(s.ghosts[2].edible_time, 11);
}

TEST_F(RulesTest, LairReleaseTiming) {
  GameState s = StartAt(14);
  for (int t = 1; t < 40; ++t) game.Step(s, Move::kNeutral, none, rng);
  EXPECT_EQ(s.ghosts[0].lair_time, 1);
  EXPECT_EQ(s.ghosts[0].node, game.maze().lair());
  game.Step(s, Move::kNeutral, none, rng);  // step 40: BLINKY appears, does not move yet
  EXPECT_EQ(s.ghosts[0].lair_time, 0);
  EXPECT_EQ(s.ghosts[0].node, game.maze().ghost_start());
  EXPECT_EQ(s.ghosts[0].last_move, Move::kNeutral);
  EXPECT_EQ(s.ghosts[1].lair_time, 20);
  EXPECT_TRUE(game.NeedsDecision(s.ghosts[0]));
  GhostCommands right = none;
  right[0] = Move::kRight;
  game.Step(s, Move::kNeutral, right, rng);  // step 41: its first move, on its command
  EXPECT_EQ(s.ghosts[0].node, 5);
  EXPECT_EQ(s.ghosts[0].last_move, Move::kRight);
}

TEST_F(RulesTest, LevelEndBonusIsPaidOnTheCaptureStep) {
  Rules rules;
  rules.level_limit = 10;
  Game short_game(game.maze_ptr(), rules);
  GameState s = StartAt(14);  // 8 pills and the power pill left: bonus 0.5 * (80 + 50)
  s.total_time = s.level_time = 9;
  Place(s, 0, 16, Move::kLeft);
  const StepEvents ev = short_game.Step(s, Move::kNeutral, none, rng);
  EXPECT_TRUE(ev.caught);
  EXPECT_TRUE(ev.time_limit);
  EXPECT_TRUE(s.game_over);
  EXPECT_EQ(s.score, 65);
  EXPECT_EQ(ev.reward, 65);
}

TEST_F(RulesTest, ClearingTheLevelEndsTheGame) {
  GameState s = StartAt(15);
  for (int k = 1; k < game.maze().num_pills(); ++k) s.pills.reset(k);
  s.power_pills = 0;
  s.pacman_last_move = Move::kLeft;
  const StepEvents ev = game.Step(s, Move::kLeft, none, rng);  // onto 14, the last pill
  EXPECT_TRUE(ev.level_cleared);
  EXPECT_TRUE(s.game_over);
  EXPECT_EQ(ev.reward, 10);
}

TEST_F(RulesTest, SteppingAFinishedGameChangesNothing) {
  GameState s = StartAt(1);
  s.game_over = true;
  const GameState before = s;
  game.Step(s, Move::kRight, none, rng);
  EXPECT_EQ(s, before);
}

TEST(RulesPresetTest, PaperAndHumanStudy) {
  const Rules paper = Rules::Named("paper");
  EXPECT_EQ(paper.level_limit, 2000);
  EXPECT_EQ(paper.move_enumeration_size, 5);
  EXPECT_EQ(paper.lives, 1);
  EXPECT_FALSE(paper.ghost_score_doubles);
  const Rules human = Rules::Named("human-study");
  EXPECT_EQ(human.level_limit, 5000);
  EXPECT_EQ(human.move_enumeration_size, 12);
  EXPECT_THROW(Rules::Named("arcade"), Error);
  Rules bad;
  bad.lives = 0;
  EXPECT_THROW(bad.Validate(), Error);
}

}  // namespace
}  // namespace ltt
