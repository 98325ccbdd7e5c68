#include "play/hint_advisor.h"

#include "ltt/core/check.h"

namespace ltt::play {
namespace {

ActingPolicy MakeActing(const Policy& p) {
  LinearQ q(static_cast<int>(p.weights.size()));
  q.SetWeights(p.bias, p.weights);
  return ActingPolicy(std::move(q), 0, p.params.gamma);
}

}  // namespace

HintAdvisor::HintAdvisor(const PlayConfig& config, std::uint64_t seed)
    : game_(*config.game),
      teacher_(
          MakeTeacher(config.teacher, config.learned_teacher ? &*config.learned_teacher : nullptr)),
      features_(MakeFeatureSet(config.acting->features, config.game->maze_ptr())),
      acting_(MakeActing(*config.acting)),
      budget_(config.budget),
      // a player announces no intention; for a teacher that needs one, the key's move is it
      session_(*teacher_, budget_, teacher_->needs_intention()),
      rng_(seed) {
  LTT_CHECK(config.advising());
  session_.BeginEpisode(0, /*evaluation=*/false);
}

std::optional<Move> HintAdvisor::Consider(const GameState& state, std::optional<Move> intended) {
  if (state.game_over || session_.NextDecision() == AdvisingSession::Role::kNone)
    return std::nullopt;
  const MoveList& legal = game_.LegalMoves(state);
  obs_.Reset(legal.size(), features_->size());
  for (int i = 0; i < legal.size(); ++i) obs_.set_action(i, Index(legal[i]));
  features_->ExtractAll(state, legal, obs_.mutable_rows());
  const ActingValues values = acting_.Evaluate(obs_);
  std::optional<int> intended_index;
  if (session_.intention_known() && intended) {
    const int i = legal.IndexOf(*intended);
    if (i >= 0) intended_index = i;
  }
  if (!session_.Decide(obs_, values, intended_index, {}, rng_)) return std::nullopt;
  return MoveFromIndex(obs_.action(values.best));
}

void HintAdvisor::AfterStep(std::optional<Move> executed, double reward, bool game_over) {
  if (executed) {
    for (int i = 0; i < obs_.num_actions(); ++i)
      if (obs_.action(i) == Index(*executed)) session_.Executed(i);
  }
  session_.AfterStep(reward, game_over);
}

void HintAdvisor::EndGame(double score) {
  session_.EndEpisode(score);
  session_.Stop();
}

}  // namespace ltt::play
