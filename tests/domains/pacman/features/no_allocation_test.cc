// Extraction allocates nothing once a feature set is built: neither feature extraction on
// many states nor a whole Sarsa learning loop through PacmanEnvironment and Student. This
// binary counts heap allocations (allocation_counter.h).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "allocation_counter.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"

namespace ltt {
namespace {

using testing::AllocationCount;

// States of a few seeded games, collected before anything is counted.
std::vector<GameState> SomeStates(const Game& game) {
  std::vector<GameState> states;
  StandardGhosts ghosts;
  RandomLegalPacman random;
  FirstLegalPacman first;
  for (std::uint64_t g = 0; g < 30; ++g) {
    PacmanController& pacman = g % 3 == 0 ? static_cast<PacmanController&>(first) : random;
    const GameSeeds seeds = GameSeeds::For(41, g);
    Rng engine(seeds.engine), ghost_rng(seeds.ghosts), pacman_rng(seeds.pacman);
    GameState s = game.NewGame();
    while (!s.game_over) {
      states.push_back(s);
      const Move move = pacman.Decide(game, s, pacman_rng);
      game.Step(s, move, ghosts.Decide(game, s, ghost_rng), engine);
    }
  }
  return states;
}

// Where a test allocation goes, so the compiler cannot leave it out.
std::vector<int>* volatile sink = nullptr;

TEST(NoAllocationTest, AllocationsAreCounted) {
  const long before = AllocationCount();
  sink = new std::vector<int>(100);
  delete sink;
  EXPECT_EQ(AllocationCount() - before, 2);
}

TEST(NoAllocationTest, ExtractingEveryMoveOfManyStates) {
  const Game game(Maze::A());
  const std::vector<GameState> states = SomeStates(game);
  ASSERT_GT(states.size(), 2000u);
  DepthFeatures depth(game.maze_ptr());
  CustomFeatures custom(game.maze_ptr());
  std::array<double, 4 * DepthFeatures::kSize> rows{};
  auto extract_all = [&](const GameState& s) {
    const MoveList& legal = game.LegalMoves(s);
    for (FeatureSet* set : {static_cast<FeatureSet*>(&depth), static_cast<FeatureSet*>(&custom)}) {
      const auto n = static_cast<std::size_t>(set->size());
      set->ExtractAll(s, legal,
                      std::span<double>(rows).first(n * static_cast<std::size_t>(legal.size())));
      for (Move m : legal) set->Extract(s, m, std::span<double>(rows).first(n));
    }
  };
  extract_all(states.front());  // warm-up
  const long before = AllocationCount();
  for (const GameState& s : states) extract_all(s);
  EXPECT_EQ(AllocationCount() - before, 0)
      << "allocations while extracting " << states.size() << " states";
}

TEST(NoAllocationTest, SarsaLearningThroughTheEnvironment) {
  auto game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {"depth", "custom"});
  std::vector<std::unique_ptr<Learner>> learners;
  std::vector<Student> students;
  for (int view = 0; view < 2; ++view)
    learners.push_back(MakeLearner("sarsa", env.ViewSize(view), LearnerParams::Defaults("sarsa")));
  for (int view = 0; view < 2; ++view)
    students.emplace_back(*learners[static_cast<std::size_t>(view)], view);
  Rng rng(3);
  for (Student& student : students) RunEpisode(env, student, /*test=*/false, 1, rng);  // warm-up
  const long before = AllocationCount();
  long steps = 0;
  for (std::uint64_t e = 0; e < 40; ++e)
    for (Student& student : students)
      steps += RunEpisode(env, student, /*test=*/e % 4 == 3, DeriveSeed(7, e), rng).length;
  EXPECT_EQ(AllocationCount() - before, 0) << "allocations in " << steps << " learning steps";
  EXPECT_GT(steps, 2000);
}

}  // namespace
}  // namespace ltt
