// What is kept of one played game for a human study: per step the state the player saw,
// the key they held, the move made, the hint given (if any) and whether it was followed;
// per game its score, length, hints, condition and player. A game becomes one trial record
// of the results store (arm = condition) plus one artifact with its steps, so `ltt stats`
// and `ltt export` read human games as they read experiment trials (docs/human-study.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ltt/domains/pacman/engine/move.h"
#include "ltt/store/records.h"

namespace ltt::play {

struct StepRecord {
  int step = 0;
  std::string state;  // the state string before the step (ltt/domains/pacman/engine/state_string.h)
  Move key = Move::kNeutral;   // the player's key (an agent's chosen move)
  Move move = Move::kNeutral;  // the command given to the engine (the hint under obey)
  std::optional<Move> hint;    // the hint given in this state
  bool followed = false;       // for a hint: the key was the hinted move while it was shown
};

struct GameRecord {
  std::string condition;  // the arm
  std::string teacher, mode, player, student, rules;
  std::uint64_t seed = 0;
  int score = 0, length = 0, budget = 0, hints = 0, hints_followed = 0;
  std::string ending;     // caught, level cleared, time limit, or why it was abandoned
  bool complete = false;  // the game ended by its rules (not abandoned)
  double seconds = 0.0;   // wall time from the first step to the end
  int step_ms = 0;
  std::vector<StepRecord> steps;
};

// The trial record of a game (trial index given by the store).
TrialRecord ToTrialRecord(const GameRecord& game, int trial);
// The artifact that holds a game's steps, and its text: a header line, then one
// tab-separated line per step: step, key, move, hint ("-" for none), followed (1, 0, or "-"
// without a hint), state string.
std::string StepsArtifactName(const std::string& arm, int trial);
std::string StepsText(const GameRecord& game);
// Parses StepsText back (for tests and analysis tools); throws ltt::Error on a bad line.
std::vector<StepRecord> ParseStepsText(const std::string& text);
inline constexpr const char* kStepsArtifactPrefix = "play/steps/";

}  // namespace ltt::play
