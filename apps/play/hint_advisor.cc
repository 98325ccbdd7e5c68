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
      rng_(seed) {
  LTT_CHECK(config.advising());
  if (!budget_.exhausted()) teacher_->BeginStudentEpisode(0);
}

std::optional<Move> HintAdvisor::Consider(const GameState& state, std::optional<Move> intended) {
  consulted_ = false;
  if (budget_.exhausted() || session_ended_ || state.game_over) return std::nullopt;
  const MoveList& legal = game_.LegalMoves(state);
  obs_.Reset(legal.size(), features_->size());
  for (int i = 0; i < legal.size(); ++i) obs_.set_action(i, Index(legal[i]));
  features_->ExtractAll(state, legal, obs_.mutable_rows());
  const ActingValues values = acting_.Evaluate(obs_);
  std::optional<int> intended_index;
  if (teacher_->needs_intention() && intended) {
    const int i = legal.IndexOf(*intended);
    if (i >= 0) intended_index = i;
  }
  const AdviceContext context{obs_, values, intended_index, budget_.remaining(), budget_.total(),
                              0,    step_};
  ++step_;
  consulted_ = episode_consulted_ = true;
  if (!teacher_->ShouldAdvise(context, rng_)) return std::nullopt;
  budget_.Spend();
  return MoveFromIndex(obs_.action(values.best));
}

void HintAdvisor::AfterStep(double reward, bool game_over) {
  if (!consulted_) return;
  consulted_ = false;
  teacher_->AfterStudentStep(reward, game_over);
  if (budget_.exhausted() && !session_ended_) {
    teacher_->EndSession();
    session_ended_ = true;
  }
}

void HintAdvisor::EndGame(double score) {
  if (episode_consulted_) teacher_->EndStudentEpisode(score);
  if (!session_ended_) {
    teacher_->EndSession();
    session_ended_ = true;
  }
}

}  // namespace ltt::play
