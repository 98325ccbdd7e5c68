// Learner trajectory files (reference recording format: "# alg=... features=...", then
// EPISODE k START / STEP ... / EPISODE k END blocks and a FINAL weights line) and their
// replay through engine + features + learner, including the recorded advice-like
// overrides (every decision with t mod 5 = 4 and more than one legal move executes the
// legal move after the learner's choice, cyclically).
#pragma once

#include <string>
#include <vector>

#include "ltt/domains/pacman/engine/game.h"

namespace ltt {

struct LearnerStep {
  int line = 0;
  int t = 0;
  Move choice = Move::kNeutral, taken = Move::kNeutral;
  bool override_flag = false;
  GhostCommands ghosts{};
  int score = 0, pacman = 0;
  std::vector<double> weights;  // empty when the line has none
};

struct LearnerEpisode {
  int index = 0;
  std::string start_state;
  std::vector<LearnerStep> steps;
};

struct LearnerTrajectory {
  std::string algorithm, features;
  std::vector<LearnerEpisode> episodes;
  std::vector<double> final_weights;
  int final_line = 0;
};

LearnerTrajectory ReadLearnerTrajectory(const std::string& path);

struct LearnerReplayResult {
  long steps = 0;
  long weight_checks = 0;
  std::vector<std::string> mismatches;  // every one, in order
};

LearnerReplayResult ReplayLearner(const Game& game, const LearnerTrajectory& trajectory,
                                  const std::string& source);

}  // namespace ltt
