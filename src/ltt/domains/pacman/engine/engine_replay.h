// Engine trajectory files (the reference recording format: TRAJECTORY / START / STEP / END
// lines) and their replay against this engine with exact state-string comparison.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ltt/domains/pacman/engine/game.h"

namespace ltt {

struct EngineStep {
  int line = 0;  // in the file, for messages
  Move pacman = Move::kNeutral;
  GhostCommands ghosts{};
  std::string expected_state;
  bool expected_game_over = false;
};

struct EngineTrajectory {
  std::string title;
  std::string start_state;
  std::vector<EngineStep> steps;
};

// Throws ltt::Error as "file:line: what" on malformed input.
std::vector<EngineTrajectory> ReadEngineTrajectories(const std::string& path);

struct ReplayMismatch {
  std::string trajectory;
  int step = 0;  // 1-based within the trajectory
  int line = 0;
  std::string expected, actual;
  bool expected_game_over = false, actual_game_over = false;
};

struct EngineReplayResult {
  long steps_matched = 0;
  std::optional<ReplayMismatch> mismatch;  // the first one; replay stops there
};

EngineReplayResult ReplayEngine(const Game& game, const std::vector<EngineTrajectory>& runs);

}  // namespace ltt
