// Score distributions against the reference framework's, measured on it:
// first-legal Pac-Man ~ 260 and random-legal ~ 40 over 2000 games with standard ghosts.
// The tolerance is four standard errors of the difference of two 2000-game means
// (ours and the reference's, whose SD we take to equal ours), plus 1 for the rounding of
// the published figure.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ltt/core/summary.h"
#include "ltt/domains/pacman/engine/playout.h"

namespace ltt {
namespace {

Summary Scores(PacmanController& pacman, int games, std::uint64_t seed) {
  const Game game(Maze::A());
  StandardGhosts ghosts;
  std::vector<double> scores;
  for (int g = 0; g < games; ++g)
    scores.push_back(
        PlayGame(game, ghosts, pacman, GameSeeds::For(seed, static_cast<std::uint64_t>(g))).score);
  return Summarize(scores);
}

double Tolerance(const Summary& s) {
  return 4.0 * std::sqrt(2.0) * s.sd / std::sqrt(static_cast<double>(s.count)) + 1.0;
}

TEST(ScoreDistributionTest, FirstLegalScoresAbout260) {
  FirstLegalPacman pacman;
  const Summary s = Scores(pacman, 2000, 2024);
  EXPECT_NEAR(s.mean, 260.0, Tolerance(s)) << "sd " << s.sd;
}

TEST(ScoreDistributionTest, RandomLegalScoresAbout40) {
  RandomLegalPacman pacman;
  const Summary s = Scores(pacman, 2000, 2025);
  EXPECT_NEAR(s.mean, 40.0, Tolerance(s)) << "sd " << s.sd;
}

TEST(ScoreDistributionTest, RandomEnumScoresAbout88) {
  RandomEnumPacman pacman;
  const Summary s = Scores(pacman, 2000, 2026);
  EXPECT_NEAR(s.mean, 88.0, Tolerance(s)) << "sd " << s.sd;
}

}  // namespace
}  // namespace ltt
