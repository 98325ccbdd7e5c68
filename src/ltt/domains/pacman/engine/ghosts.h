// Ghost controllers. A controller commands only the ghosts that need a decision
// (Game::NeedsDecision); the others get NEUTRAL and follow their corridor.
// Randomness comes from the caller's Rng, separate from the game's own.
#pragma once

#include <memory>
#include <string>

#include "ltt/core/rng.h"
#include "ltt/domains/pacman/engine/game.h"

namespace ltt {

class GhostController {
 public:
  virtual ~GhostController() = default;
  virtual GhostCommands Decide(const Game& game, const GameState& state, Rng& rng) const = 0;
};

// The standard ghosts of the paper's experiments, as the reference framework plays them: a
// random enumeration value is always drawn first; then with probability 0.8 the ghost chases
// Pac-Man (flees when edible) greedily by shortest path, otherwise the random value stands.
class StandardGhosts final : public GhostController {
 public:
  explicit StandardGhosts(double chase_probability = 0.8) : chase_(chase_probability) {}
  GhostCommands Decide(const Game& game, const GameState& state, Rng& rng) const override;

 private:
  double chase_;
};

// Each deciding ghost gets a uniformly random value of the move enumeration.
class RandomGhosts final : public GhostController {
 public:
  GhostCommands Decide(const Game& game, const GameState& state, Rng& rng) const override;
};

// "standard" or "random"; throws ltt::Error otherwise.
std::unique_ptr<GhostController> MakeGhostController(const std::string& name);

}  // namespace ltt
