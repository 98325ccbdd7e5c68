#include "play/greedy_agent.h"

namespace ltt::play {

GreedyAgent::GreedyAgent(const Policy& policy, const Game& game)
    : game_(game),
      features_(MakeFeatureSet(policy.features, game.maze_ptr())),
      q_(static_cast<int>(policy.weights.size())) {
  q_.SetWeights(policy.bias, policy.weights);
}

Move GreedyAgent::Choose(const GameState& state) {
  const MoveList& legal = game_.LegalMoves(state);
  obs_.Reset(legal.size(), features_->size());
  features_->ExtractAll(state, legal, obs_.mutable_rows());
  int best = 0;
  double best_q = q_.Value(obs_.features(0));
  for (int i = 1; i < legal.size(); ++i) {
    const double v = q_.Value(obs_.features(i));
    if (v > best_q) {
      best_q = v;
      best = i;
    }
  }
  return legal[best];
}

}  // namespace ltt::play
