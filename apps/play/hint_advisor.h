// The teacher of one game, watching a player's states: the teacher decides WHEN to hint,
// the acting policy WHAT (its greedy move), and each hint spends one piece of the game's
// budget; states without a hint cost nothing. The game is one episode of an AdvisingSession,
// the same one the advised students of training runs go through. The player's intention is unknown
// to the teacher, except for teachers that need it (mistake, predictive): for them the move the
// player's current key makes is the intention.
#pragma once

#include <memory>
#include <optional>

#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/teach/advising_session.h"
#include "play/play_config.h"

namespace ltt::play {

class HintAdvisor {
 public:
  // config.advising() must hold; the teacher's randomness comes from `seed`.
  HintAdvisor(const PlayConfig& config, std::uint64_t seed);

  // Shows the teacher `state` (not over); `intended` is the move the player's key makes
  // there, or nullopt when it makes none. Returns the hint, if the teacher gives one.
  std::optional<Move> Consider(const GameState& state, std::optional<Move> intended);
  // After each step of the game: `executed` is the move the player's command made (none
  // when Pac-Man stood still), told to the teacher when it saw the state.
  void AfterStep(std::optional<Move> executed, double reward, bool game_over);
  // Once, when the game ends (or is abandoned).
  void EndGame(double score);

  const Budget& budget() const { return session_.budget(); }

 private:
  const Game& game_;
  std::unique_ptr<Teacher> teacher_;
  std::unique_ptr<FeatureSet> features_;
  ActingPolicy acting_;
  Budget budget_;
  AdvisingSession session_;
  Rng rng_;
  Observation obs_;
};

}  // namespace ltt::play
