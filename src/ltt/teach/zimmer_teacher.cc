#include "ltt/teach/zimmer_teacher.h"

#include <algorithm>

#include "ltt/core/check.h"
#include "ltt/teach/teaching_state.h"

namespace ltt {
namespace {

ZimmerTilesShape TilesShape(const LearnedTeacherConfig& c) {
  ZimmerTilesShape s;
  if (!c.tiled()) return s;  // the linear forms hold the smallest tiling
  s.state_features = c.acting_features;
  s.state_sparse = c.acting_sparse;
  s.tilings = c.tilings;
  s.actions = kMaxActions;
  s.episode_bins = c.episode_bins;
  s.episodes = c.horizon;
  s.advice_bins = c.advice_bins;
  s.budget = c.budget;
  s.seed = c.tiling_seed;
  return s;
}

}  // namespace

ZimmerTeacher::ZimmerTeacher(const LearnedTeacherConfig& config)
    : LearnedTeacher(config),
      state_(static_cast<std::size_t>(config_.tiled() ? 0 : config_.state_size()), 0.0),
      tiles_(TilesShape(config_)),
      // Zimmer's alpha is shared by the tilings: each active tile steps alpha / tilings
      sarsa_(tiles_.num_weights(), config_.params.alpha / config_.tilings, config_.params.gamma,
             config_.params.lambda) {
  for (auto& a : active_) a.resize(static_cast<std::size_t>(tiles_.max_active()));
  if (config_.tiled()) UseOtherForm(&sarsa_);
}

void ZimmerTeacher::SetTraining(bool training, double epsilon) {
  training_ = training;
  if (config_.tiled()) {
    epsilon_ = training ? config_.params.epsilon : 0.0;
  } else {
    epsilon_ = training ? epsilon : 0.0;
    linear_.SetTraining(training, epsilon);
  }
}

void ZimmerTeacher::BeginSession() {
  started_ = ended_ = false;
  advised_last_ = false;
  pending_reward_ = 0.0;
  session_return_ = 0.0;
  recent_count_ = recent_next_ = 0;
  episode_ = -1;
  advice_this_episode_ = 0;
  linear_.Begin();
}

// Chooses the teaching action (advise only if `may_advise`), epsilon-greedy when `rng` is
// given, and completes the previous Sarsa transition with the reward gathered since.
bool ZimmerTeacher::DecideTiled(const AdviceContext& c, bool may_advise, Rng* rng) {
  if (c.student_episode != episode_) {
    episode_ = c.student_episode;
    advice_this_episode_ = 0;
  }
  const FeatureRow state = c.acting.row(c.values.best);
  const int intended = c.acting.action(c.intended.value_or(c.values.best));
  const int actions = may_advise ? 2 : 1;
  double q[2] = {0.0, 0.0};
  active_count_[0] =
      tiles_.Active(state, intended, c.student_episode, advice_this_episode_, 0, active_[0]);
  if (actions == 2) {
    // advising's features are no-advise's one block on (ZimmerStateTiles' layout): copied,
    // not binned again
    active_count_[1] = active_count_[0];
    for (std::size_t i = 0; i < static_cast<std::size_t>(active_count_[0]); ++i)
      active_[1][i] = {active_[0][i].index + tiles_.block_size(), active_[0][i].value};
  }
  for (int a = 0; a < actions; ++a) {
    const auto k = static_cast<std::size_t>(a);
    q[k] = sarsa_.Value({active_[k].data(), static_cast<std::size_t>(active_count_[k])});
  }
  bool advise = may_advise && q[1] > q[0];  // ties: keep the budget
  if (may_advise && rng && epsilon_ > 0 && rng->Uniform() < epsilon_) advise = rng->Below(2) == 1;
  if (training_) {
    const auto k = static_cast<std::size_t>(advise ? 1 : 0);
    const std::span<const ActiveFeature> chosen{active_[k].data(),
                                                static_cast<std::size_t>(active_count_[k])};
    if (!started_)
      sarsa_.Start(chosen);
    else
      sarsa_.Step(pending_reward_, chosen, q[k]);
  }
  pending_reward_ = 0.0;
  started_ = true;
  if (advise) ++advice_this_episode_;
  return advise;
}

bool ZimmerTeacher::ShouldAdvise(const AdviceContext& c, Rng& rng) {
  if (ended_) return false;
  bool advise = false;
  if (config_.tiled()) {
    advise = DecideTiled(c, c.budget_left > 0, &rng);
  } else {
    BuildTeachingState(config_, advised_last_, c, state_);
    advise = linear_.Decide(state_, pending_reward_, rng);
    pending_reward_ = 0.0;  // the progress reward comes with the student's steps
    started_ = true;
  }
  advised_last_ = advise;
  return advise;
}

void ZimmerTeacher::ObserveDecision(const AdviceContext& c) {
  if (ended_ || !config_.tiled()) return;
  DecideTiled(c, /*may_advise=*/false, nullptr);
  advised_last_ = false;
}

void ZimmerTeacher::AfterStudentStep(double reward, bool /*episode_end*/) {
  if (started_ && !ended_) AddReward(domain_ ? domain_->ZimmerStepReward(reward) : reward / 100.0);
}

void ZimmerTeacher::EndStudentEpisode(double score) {
  if (ended_) return;
  if (started_) {
    // summed oldest first, as the scores came
    double mean = 0.0;
    for (int i = recent_count_; i > 0; --i)
      mean += recent_scores_[static_cast<std::size_t>((recent_next_ - i + kRecent) % kRecent)];
    if (recent_count_ > 0) mean /= static_cast<double>(recent_count_);
    const double* recent = recent_count_ > 0 ? &mean : nullptr;
    if (domain_)
      AddReward(domain_->ZimmerEpisodeReward(score, recent));
    else if (recent)
      AddReward(std::max(0.0, (score - mean) / 100.0));
  }
  recent_scores_[static_cast<std::size_t>(recent_next_)] = score;
  recent_next_ = (recent_next_ + 1) % kRecent;
  recent_count_ = std::min(recent_count_ + 1, kRecent);
}

void ZimmerTeacher::EndSession() {
  if (started_ && !ended_) {
    if (!config_.tiled())
      linear_.End(pending_reward_);
    else if (training_)
      sarsa_.End(pending_reward_);
  }
  ended_ = true;
}

}  // namespace ltt
