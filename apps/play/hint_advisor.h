// The teacher of one game, watching a player's states: the teacher decides WHEN to hint,
// the acting policy WHAT (its greedy move), and each hint spends one piece of the game's
// budget; states without a hint cost nothing. The player's intention is unknown to the
// teacher, except for teachers that need it (mistake, predictive): for them the move the
// player's current key makes is the intention.
#pragma once

#include <memory>
#include <optional>

#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/teach/budget.h"
#include "ltt/teach/teacher.h"
#include "play/play_config.h"

namespace ltt::play {

class HintAdvisor {
 public:
  // config.advising() must hold; the teacher's randomness comes from `seed`.
  HintAdvisor(const PlayConfig& config, std::uint64_t seed);

  // Shows the teacher `state` (not over); `intended` is the move the player's key makes
  // there, or nullopt when it makes none. Returns the hint, if the teacher gives one.
  std::optional<Move> Consider(const GameState& state, std::optional<Move> intended);
  // After the step that followed a consulted state.
  void AfterStep(double reward, bool game_over);
  // Once, when the game ends (or is abandoned).
  void EndGame(double score);

  const Budget& budget() const { return budget_; }

 private:
  const Game& game_;
  std::unique_ptr<Teacher> teacher_;
  std::unique_ptr<FeatureSet> features_;
  ActingPolicy acting_;
  Budget budget_;
  Rng rng_;
  Observation obs_;
  int step_ = 0;
  bool consulted_ = false, session_ended_ = false, episode_consulted_ = false;
};

}  // namespace ltt::play
