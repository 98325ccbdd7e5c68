// The fast feature sets (src/ltt/domains/pacman/features) against the straightforward node-by-node
// code they replaced (simple_features.h), on every legal move of every state of many seeded random
// games, with exact equality (the depth features with both of their bit counts); and the ghost
// distance index against Maze::ghost_distance on every triple.
#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

#include "ltt/domains/pacman/engine/ghost_distance_index.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "ltt/domains/pacman/engine/state_string.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"
#include "simple_features.h"

namespace ltt {
namespace {

// A walker that keeps its direction for a while: it roams farther than random-legal, eats
// power pills and so reaches states with edible ghosts.
class RoamingPacman final : public PacmanController {
 public:
  Move Decide(const Game& game, const GameState& state, Rng& rng) override {
    const MoveList& legal = game.LegalMoves(state);
    if (legal.Contains(state.pacman_last_move) && rng.Uniform() < 0.9)
      return state.pacman_last_move;
    return legal[static_cast<int>(rng.Below(static_cast<std::uint32_t>(legal.size())))];
  }
};

struct Coverage {
  long states = 0, pairs = 0, edible_states = 0, outside_ghost_states = 0;
};

class Comparison {
 public:
  explicit Comparison(std::shared_ptr<const Maze> maze)
      : maze_(std::move(maze)),
        depth_(maze_),
        portable_depth_(maze_),
        custom_(maze_),
        simple_depth_(maze_),
        simple_custom_(maze_) {
    // the depth features with either bit count: the processor's instruction where it has
    // one (depth_) and the portable count (portable_depth_)
    portable_depth_.UsePortableBitCount();
  }

  // Every legal move of `s`, one at a time and all at once, in both sets.
  void Check(const GameState& s, Coverage& coverage) {
    const MoveList& legal = maze_->legal(s.pacman_node);
    ++coverage.states;
    bool edible = false, outside = false;
    for (const GhostState& g : s.ghosts) {
      edible |= g.edible() && !g.in_lair();
      outside |= !g.in_lair();
    }
    coverage.edible_states += edible;
    coverage.outside_ghost_states += outside;
    const std::pair<FeatureSet*, FeatureSet*> pairs[] = {
        {&depth_, &simple_depth_}, {&portable_depth_, &simple_depth_}, {&custom_, &simple_custom_}};
    for (const auto& [fast, simple] : pairs) {
      const auto n = static_cast<std::size_t>(fast->size());
      // different fillers, so an unwritten value cannot pass
      std::vector<double> fast_all(n * static_cast<std::size_t>(legal.size()), -1.0);
      std::vector<double> simple_all(fast_all.size(), -2.0);
      fast->ExtractAll(s, legal, fast_all);
      simple->ExtractAll(s, legal, simple_all);
      ASSERT_EQ(fast_all, simple_all)
          << fast->name() << " ExtractAll, state " << FormatState(*maze_, s);
      for (Move m : legal) {
        std::vector<double> one(n, -1.0), expected(n, -2.0);
        fast->Extract(s, m, one);
        simple->Extract(s, m, expected);
        ASSERT_EQ(one, expected) << fast->name() << " move " << MoveName(m) << ", state "
                                 << FormatState(*maze_, s);
        ++coverage.pairs;
      }
    }
  }

 private:
  std::shared_ptr<const Maze> maze_;
  DepthFeatures depth_, portable_depth_;
  CustomFeatures custom_;
  testing::SimpleDepthFeatures simple_depth_;
  testing::SimpleCustomFeatures simple_custom_;
};

void PlayAndCompare(const Game& game, const GhostController& ghosts, PacmanController& pacman,
                    const GameSeeds& seeds, Comparison& comparison, Coverage& coverage) {
  Rng engine(seeds.engine), ghost_rng(seeds.ghosts), pacman_rng(seeds.pacman);
  GameState s = game.NewGame();
  while (!s.game_over) {
    comparison.Check(s, coverage);
    if (::testing::Test::HasFatalFailure()) return;
    const Move move = pacman.Decide(game, s, pacman_rng);
    const GhostCommands commands = ghosts.Decide(game, s, ghost_rng);
    game.Step(s, move, commands, engine);
  }
}

TEST(FastFeaturesTest, EqualTheSimpleCodeOnRandomGames) {
  const Game game(Maze::A());
  StandardGhosts ghosts;
  Comparison comparison(game.maze_ptr());
  Coverage coverage;
  RandomLegalPacman random;
  for (std::uint64_t g = 0; g < 200; ++g) {
    PlayAndCompare(game, ghosts, random, GameSeeds::For(17, g), comparison, coverage);
    if (HasFatalFailure()) return;
  }
  FirstLegalPacman first;
  for (std::uint64_t g = 0; g < 5; ++g) {
    PlayAndCompare(game, ghosts, first, GameSeeds::For(23, g), comparison, coverage);
    if (HasFatalFailure()) return;
  }
  RoamingPacman roaming;
  for (std::uint64_t g = 0; g < 40; ++g) {
    PlayAndCompare(game, ghosts, roaming, GameSeeds::For(29, g), comparison, coverage);
    if (HasFatalFailure()) return;
  }
  // the interesting cases did occur
  EXPECT_GT(coverage.states, 20000);
  EXPECT_GT(coverage.edible_states, 1000);
  EXPECT_GT(coverage.outside_ghost_states, 10000);
  RecordProperty("states", static_cast<int>(coverage.states));
  RecordProperty("pairs", static_cast<int>(coverage.pairs));
}

// A small maze with corners, a four-way junction and a wrapping row: the tables are built
// from any maze, not just maze A.
constexpr const char* kSmallMaze =
    "@name small\n"
    "#########\n"
    "#P.._...#\n"
    "#.##_##.#\n"
    "#o..G..o#\n"
    "#.##_##.#\n"
    "_..._..._\n"
    "#########\n"
    "L########\n";

TEST(FastFeaturesTest, EqualTheSimpleCodeOnAnotherMaze) {
  const Game game(Maze::Parse(kSmallMaze, "small.maze"));
  StandardGhosts ghosts;
  Comparison comparison(game.maze_ptr());
  Coverage coverage;
  RoamingPacman roaming;
  RandomLegalPacman random;
  for (std::uint64_t g = 0; g < 100; ++g) {
    PlayAndCompare(game, ghosts, g % 2 ? static_cast<PacmanController&>(roaming) : random,
                   GameSeeds::For(31, g), comparison, coverage);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(coverage.states, 1000);
}

// Where the processor has POPCNT the depth features count with it (the comparisons above
// then cover both counts); UsePortableBitCount switches to the portable one.
TEST(FastFeaturesTest, DepthFeaturesCountWithTheInstructionWhereThereIsOne) {
  DepthFeatures depth(Maze::A());
#if defined(__x86_64__)
  __builtin_cpu_init();
  EXPECT_EQ(depth.counts_with_instruction(), __builtin_cpu_supports("popcnt") != 0);
#endif
  depth.UsePortableBitCount();
  EXPECT_FALSE(depth.counts_with_instruction());
}

TEST(GhostDistanceIndexTest, EqualsTheMazeOnEveryTriple) {
  for (const auto& maze : {Maze::A(), Maze::Parse(kSmallMaze, "small.maze")}) {
    const GhostDistanceIndex index(*maze);
    for (int a = 0; a < maze->num_nodes(); ++a) {
      for (int li = 0; li <= 5; ++li) {
        const Move last = li == 5 ? Move::kPause : MoveFromIndex(li);
        const GhostDistanceIndex::Origin origin = index.From(a, last);
        for (int b = 0; b < maze->num_nodes(); ++b) {
          if (maze->legal(b).empty()) continue;  // the lair is never a target
          ASSERT_EQ(index.Distance(origin, b), maze->ghost_distance(a, b, last))
              << maze->name() << ": " << a << " " << MoveName(last) << " " << b;
        }
      }
    }
  }
}

}  // namespace
}  // namespace ltt
