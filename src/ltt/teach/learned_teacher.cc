#include "ltt/teach/learned_teacher.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/error.h"

namespace ltt {

TeacherKind ParseTeacherKind(const std::string& name) {
  if (name == "qteach-off") return TeacherKind::kQTeachOff;
  if (name == "qteach-on") return TeacherKind::kQTeachOn;
  if (name == "zimmer") return TeacherKind::kZimmer;
  throw Error("learned teacher '" + name + "': expected qteach-off, qteach-on or zimmer");
}

std::string TeacherKindName(TeacherKind kind) {
  switch (kind) {
    case TeacherKind::kQTeachOff:
      return "qteach-off";
    case TeacherKind::kQTeachOn:
      return "qteach-on";
    case TeacherKind::kZimmer:
      return "zimmer";
  }
  return "?";
}

void LearnedTeacherConfig::Validate() const {
  if (budget < 1) throw Error("teacher budget " + std::to_string(budget) + ": expected >= 1");
  if (horizon < 1) throw Error("teacher horizon " + std::to_string(horizon) + ": expected >= 1");
  if (!(gap_scale >= 0.0) || !std::isfinite(gap_scale))
    throw Error("teacher gap scale " + std::to_string(gap_scale) +
                ": expected 0 (no gap feature) or a positive number");
  if (acting_state && (acting_features < 1 || acting_features > kMaxActingFeatures))
    throw Error("acting features " + std::to_string(acting_features) + ": expected 1.." +
                std::to_string(kMaxActingFeatures));
  if ((kind == TeacherKind::kQTeachOn || kind == TeacherKind::kZimmer) && !intention_known)
    throw Error(TeacherKindName(kind) +
                " needs the student's intended action: use intention known");
  params.Validate();
}

namespace {

// checked before any storage is sized from it
const LearnedTeacherConfig& Validated(const LearnedTeacherConfig& config) {
  config.Validate();
  return config;
}

}  // namespace

LearnedTeacher::LearnedTeacher(const LearnedTeacherConfig& config)
    : config_(Validated(config)),
      state_(static_cast<std::size_t>(config_.state_size()), 0.0),
      learner_(config_.num_weights(), config_.params) {}

void LearnedTeacher::SetTraining(bool training, double epsilon) {
  training_ = training;
  LearnerParams p = learner_.params();
  p.epsilon = training ? epsilon : 0.0;
  // the learner keeps its weights; only the exploration rate changes
  QLambda fresh(config_.num_weights(), p);
  const auto weights = learner_.q().weights();
  fresh.q().SetWeights(learner_.q().bias(), {weights.begin(), weights.end()});
  learner_ = std::move(fresh);
}

void LearnedTeacher::BeginSession() {
  started_ = ended_ = false;
  advised_last_ = false;
  pending_reward_ = 0.0;
  recent_count_ = recent_next_ = 0;
}

void LearnedTeacher::BuildTeachingObservation(const AdviceContext& c) {
  const int n = config_.state_size();
  const int block = n + 1;
  teaching_obs_.Reset(2, 2 * block);
  // x: f1, f2, f3, (f4), phi_Sigma(s, a*)
  std::vector<double>& x = state_;
  std::fill(x.begin(), x.end(), 0.0);
  std::size_t k = 0;
  x[k++] = advised_last_ ? 1.0 : 0.0;
  if (config_.budget_feature) x[k++] = static_cast<double>(c.budget_left) / config_.budget;
  x[k++] = std::min(1.0, static_cast<double>(c.student_episode) / config_.horizon);
  if (config_.intention_known) x[k++] = c.intended && *c.intended != c.values.best ? 1.0 : 0.0;
  if (config_.gap_scale > 0) {
    x[k++] = c.values.gap / config_.gap_scale;
    if (config_.intention_known) {
      const int intended = c.intended.value_or(c.values.best);
      x[k++] = (c.values.q[static_cast<std::size_t>(c.values.best)] -
                c.values.q[static_cast<std::size_t>(intended)]) /
               config_.gap_scale;
    }
  }
  if (config_.acting_state) {
    const auto phi = c.acting.features(c.values.best);
    for (std::size_t i = 0; i < phi.size() && k < static_cast<std::size_t>(n); ++i) x[k++] = phi[i];
  }
  for (int a = 0; a < 2; ++a) {
    teaching_obs_.set_action(a, a);
    auto row = teaching_obs_.mutable_features(a);
    std::fill(row.begin(), row.end(), 0.0);
    // separate values: each action its own block; shared value: block 0 for both, and
    // block 1 (the advantage of advising) for the advise action too
    for (int b = config_.shared_value ? 0 : a; b <= a; ++b) {
      for (int i = 0; i < n; ++i)
        row[static_cast<std::size_t>(b * block + i)] = x[static_cast<std::size_t>(i)];
      row[static_cast<std::size_t>(b * block + n)] = 1.0;  // the block's own bias
    }
  }
}

bool LearnedTeacher::ShouldAdvise(const AdviceContext& c, Rng& rng) {
  if (ended_) return false;
  BuildTeachingObservation(c);
  // complete the previous teaching transition (or begin the session's first one)
  if (!started_) {
    learner_.StartEpisode(teaching_obs_, /*test=*/!training_, rng);
    started_ = true;
  } else {
    learner_.AfterStep(pending_reward_, &teaching_obs_, rng);
  }
  pending_reward_ = 0.0;
  const bool advise = learner_.executed() == 1;
  advised_last_ = advise;
  if (advise && config_.kind != TeacherKind::kZimmer) {
    // Q-Teaching: how much better the advised action is than the baseline action
    int baseline = c.values.worst;
    if (config_.kind == TeacherKind::kQTeachOn) baseline = c.intended.value_or(c.values.worst);
    pending_reward_ = c.values.q[static_cast<std::size_t>(c.values.best)] -
                      c.values.q[static_cast<std::size_t>(baseline)];
  }
  return advise;
}

void LearnedTeacher::AfterStudentStep(double reward, bool /*episode_end*/) {
  if (config_.kind == TeacherKind::kZimmer && started_ && !ended_)
    pending_reward_ += domain_ ? domain_->ZimmerStepReward(reward) : reward / 100.0;
}

void LearnedTeacher::EndStudentEpisode(double score) {
  if (config_.kind != TeacherKind::kZimmer || ended_) return;
  if (started_) {
    // summed oldest first, as the scores came
    double mean = 0.0;
    for (int i = recent_count_; i > 0; --i)
      mean += recent_scores_[static_cast<std::size_t>((recent_next_ - i + kRecent) % kRecent)];
    if (recent_count_ > 0) mean /= static_cast<double>(recent_count_);
    const double* recent = recent_count_ > 0 ? &mean : nullptr;
    if (domain_)
      pending_reward_ += domain_->ZimmerEpisodeReward(score, recent);
    else if (recent)
      pending_reward_ += std::max(0.0, (score - mean) / 100.0);
  }
  recent_scores_[static_cast<std::size_t>(recent_next_)] = score;
  recent_next_ = (recent_next_ + 1) % kRecent;
  recent_count_ = std::min(recent_count_ + 1, kRecent);
}

void LearnedTeacher::EndSession() {
  if (started_ && !ended_) {
    Rng unused(0);  // a terminal step draws nothing
    learner_.AfterStep(pending_reward_, nullptr, unused);
  }
  ended_ = true;
}

}  // namespace ltt
