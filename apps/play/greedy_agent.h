// An agent that plays a saved policy greedily (the first move of highest Q), as `ltt watch`
// and evaluations do, so a person can watch it in the browser.
#pragma once

#include <memory>

#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/learn/linear_q.h"
#include "ltt/learn/policy_file.h"

namespace ltt::play {

class GreedyAgent {
 public:
  GreedyAgent(const Policy& policy, const Game& game);
  // The agent's move in `state` (not over).
  Move Choose(const GameState& state);

 private:
  const Game& game_;
  std::unique_ptr<FeatureSet> features_;
  LinearQ q_;
  Observation obs_;
};

}  // namespace ltt::play
