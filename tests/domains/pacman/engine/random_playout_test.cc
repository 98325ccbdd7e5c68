// Whole-simulator invariants, checked at every step of many seeded random games.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "ltt/domains/pacman/engine/state_string.h"

namespace ltt {
namespace {

// Every state the engine makes prints and parses back to itself: ParseState's checks are never
// stricter than the game (the game-over flag and the eat multiplier are not in the string).
void CheckRoundTrip(const Maze& maze, const GameState& s) {
  const std::string text = FormatState(maze, s);
  GameState back;
  try {
    back = ParseState(maze, text);
  } catch (const Error& e) {
    FAIL() << "the engine made a state ParseState refuses: " << e.what() << "\n" << text;
  }
  back.game_over = s.game_over;
  back.ghost_eat_multiplier = s.ghost_eat_multiplier;
  ASSERT_EQ(back, s) << text;
}

void CheckGame(const Game& game, const GhostController& ghosts, PacmanController& pacman,
               const GameSeeds& seeds) {
  const Maze& maze = game.maze();
  Rng engine(seeds.engine), ghost_rng(seeds.ghosts), pac_rng(seeds.pacman);
  GameState s = game.NewGame();
  CheckRoundTrip(maze, s);
  while (!s.game_over) {
    const GameState before = s;
    const GameState copy = s;
    ASSERT_EQ(copy, s);
    const GhostCommands commands = ghosts.Decide(game, s, ghost_rng);
    for (std::size_t g = 0; g < kNumGhosts; ++g)
      if (!game.NeedsDecision(s.ghosts[g])) {
        ASSERT_EQ(commands[g], Move::kNeutral);
      }
    const StepEvents ev = game.Step(s, pacman.Decide(game, s, pac_rng), commands, engine);
    ASSERT_NO_FATAL_FAILURE(CheckRoundTrip(maze, s));
    // score never falls and is the sum of the rewards
    ASSERT_GE(s.score, before.score);
    ASSERT_EQ(ev.reward, s.score - before.score);
    // pills never come back
    for (int k = 0; k < maze.num_pills(); ++k)
      if (!before.pills.test(k)) {
        ASSERT_FALSE(s.pills.test(k));
      }
    ASSERT_EQ(s.power_pills & ~before.power_pills, 0);
    // everyone on a valid node
    ASSERT_GE(s.pacman_node, 0);
    ASSERT_LT(s.pacman_node, maze.num_nodes());
    ASSERT_NE(s.pacman_node, maze.lair());
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      const GhostState& now = s.ghosts[g];
      const GhostState& was = before.ghosts[g];
      ASSERT_GE(now.node, 0);
      ASSERT_LT(now.node, maze.num_nodes());
      ASSERT_EQ(now.in_lair(), now.node == maze.lair());
      // ghosts never reverse, except all together on a power pill
      // (a ghost eaten or sent home by a capture and released in the same step is back on the
      // ghost start with no last move: that is no move along the maze)
      const bool moved_outside = !was.in_lair() && now.node != was.node &&
                                 now.node != maze.lair() && IsDirection(now.last_move) &&
                                 !ev.caught;
      if (moved_outside && IsDirection(was.last_move) && !ev.power_pill_eaten) {
        ASSERT_NE(now.last_move, Opposite(was.last_move)) << FormatState(maze, before);
      }
      if (moved_outside) {
        ASSERT_EQ(maze.distance(was.node, now.node), 1);
      }
    }
    ASSERT_EQ(s.total_time, before.total_time + 1);
    ASSERT_LE(s.level_time, game.rules().level_limit);
  }
}

TEST(RandomPlayoutTest, InvariantsHoldEveryStep) {
  const Game game(Maze::A());
  StandardGhosts standard;
  RandomGhosts random;
  RandomLegalPacman random_legal;
  RandomEnumPacman random_enum;
  FirstLegalPacman first_legal;
  for (std::uint64_t g = 0; g < 20; ++g) {
    CheckGame(game, standard, random_legal, GameSeeds::For(3, g));
    CheckGame(game, random, random_enum, GameSeeds::For(4, g));
    CheckGame(game, standard, first_legal, GameSeeds::For(5, g));
  }
  const Game human(Maze::A(), Rules::HumanStudy());
  for (std::uint64_t g = 0; g < 5; ++g)
    CheckGame(human, standard, random_enum, GameSeeds::For(6, g));
  // the edges of the rules: the level restarts after a capture, ghosts leave the lair at once
  Rules edge;
  edge.lives = 3;
  edge.initial_lair_times = {1, 1, 2, 3};
  edge.common_lair_time = 1;
  const Game edgy(Maze::A(), edge);
  for (std::uint64_t g = 0; g < 10; ++g) {
    CheckGame(edgy, standard, random_legal, GameSeeds::For(7, g));
    CheckGame(edgy, random, random_enum, GameSeeds::For(8, g));
  }
}

TEST(RandomPlayoutTest, StepCapEndsTheGame) {
  Rules rules;
  rules.level_limit = 25;
  const Game game(Maze::A(), rules);
  StandardGhosts ghosts;
  FirstLegalPacman pacman;
  const GameOutcome out = PlayGame(game, ghosts, pacman, GameSeeds::For(1, 0));
  EXPECT_EQ(out.length, 25);  // ghosts are still in the lair: no capture possible
  EXPECT_EQ(out.end, GameEnd::kTimeLimit);
}

TEST(RandomPlayoutTest, SameSeedSameGame) {
  const Game game(Maze::A());
  StandardGhosts ghosts;
  for (std::uint64_t g = 0; g < 10; ++g) {
    RandomLegalPacman a, b;
    const GameOutcome x = PlayGame(game, ghosts, a, GameSeeds::For(77, g));
    const GameOutcome y = PlayGame(game, ghosts, b, GameSeeds::For(77, g));
    EXPECT_EQ(x.score, y.score);
    EXPECT_EQ(x.length, y.length);
  }
  RandomLegalPacman c, d;
  int differ = 0;
  for (std::uint64_t g = 0; g < 10; ++g)
    differ += PlayGame(game, ghosts, c, GameSeeds::For(77, g)).length !=
              PlayGame(game, ghosts, d, GameSeeds::For(78, g)).length;
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace ltt
