// Simple Pac-Man controllers for tests and baselines.
#pragma once

#include <memory>
#include <string>

#include "ltt/core/rng.h"
#include "ltt/domains/pacman/engine/game.h"

namespace ltt {

class PacmanController {
 public:
  virtual ~PacmanController() = default;
  virtual Move Decide(const Game& game, const GameState& state, Rng& rng) = 0;
};

// The first legal move in direction order: what a zero-weight greedy learner plays.
class FirstLegalPacman final : public PacmanController {
 public:
  Move Decide(const Game& game, const GameState& state, Rng& rng) override;
};

// A uniformly random legal move (reversal included).
class RandomLegalPacman final : public PacmanController {
 public:
  Move Decide(const Game& game, const GameState& state, Rng& rng) override;
};

// A uniformly random value of the whole move enumeration (the framework's example
// controller); the engine turns illegal values into "keep going, else stay".
class RandomEnumPacman final : public PacmanController {
 public:
  Move Decide(const Game& game, const GameState& state, Rng& rng) override;
};

// "first-legal", "random-legal" or "random-enum"; throws ltt::Error otherwise.
std::unique_ptr<PacmanController> MakePacmanController(const std::string& name);

}  // namespace ltt
