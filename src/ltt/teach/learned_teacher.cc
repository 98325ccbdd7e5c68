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

TeachingValueForm ParseTeachingValueForm(const std::string& name) {
  if (name == "separate") return TeachingValueForm::kSeparate;
  if (name == "shared") return TeachingValueForm::kShared;
  if (name == "afterstate") return TeachingValueForm::kAfterstate;
  throw Error("teaching value form '" + name + "': expected separate, shared or afterstate");
}

std::string TeachingValueFormName(TeachingValueForm form) {
  switch (form) {
    case TeachingValueForm::kSeparate:
      return "separate";
    case TeachingValueForm::kShared:
      return "shared";
    case TeachingValueForm::kAfterstate:
      return "afterstate";
  }
  return "?";
}

void LearnedTeacherConfig::Validate() const {
  if (budget < 1) throw Error("teacher budget " + std::to_string(budget) + ": expected >= 1");
  if (budget_tiles < 0 || budget_tiles > kMaxBudgetTiles)
    throw Error("teacher budget tiles " + std::to_string(budget_tiles) + ": expected 0.." +
                std::to_string(kMaxBudgetTiles));
  if (horizon < 1) throw Error("teacher horizon " + std::to_string(horizon) + ": expected >= 1");
  if (!(gap_scale >= 0.0) || !std::isfinite(gap_scale))
    throw Error("teacher gap scale " + std::to_string(gap_scale) +
                ": expected 0 (no gap feature) or a positive number");
  if (acting_state && (acting_features < 1 || acting_features > kMaxActingFeatures))
    throw Error("acting features " + std::to_string(acting_features) + ": expected 1.." +
                std::to_string(kMaxActingFeatures));
  if (intention_one_hot && !intention_known)
    throw Error("the one-hot announced action (f4) needs the intention known");
  if (afterstate() && kind == TeacherKind::kZimmer)
    throw Error(
        "the afterstate value form needs a reward known when the teacher decides "
        "(Q-Teaching's); Zimmer's reward is the student's later progress: use separate or shared");
  if (afterstate() && budget_tiles < 1)
    throw Error("the afterstate value form needs budget tiles >= 1, got " +
                std::to_string(budget_tiles));
  if ((kind == TeacherKind::kQTeachOn || kind == TeacherKind::kZimmer) && !intention_known)
    throw Error(TeacherKindName(kind) +
                " needs the student's intended action: use intention known");
  params.Validate();
}

LearnedTeacherConfig DefaultTeachingConfig(TeacherKind kind) {
  LearnedTeacherConfig c;
  c.kind = kind;
  c.params = LearnedTeacherConfig::Defaults();
  if (kind == TeacherKind::kZimmer) return c;
  c.value_form = TeachingValueForm::kAfterstate;
  c.budget_tiles = 16;
  c.gap_scale = kAutoGapScale;
  c.params.alpha = 0.01;
  c.params.gamma = 0.9999;
  return c;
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
      // the form not in use is held at its smallest
      learner_(config_.afterstate() ? 2 : config_.num_weights(), config_.params),
      afterstate_(config_.budget, std::max(1, config_.afterstate() ? config_.budget_tiles : 1),
                  config_.afterstate() ? config_.state_size() : 0, config_.params.alpha,
                  config_.params.gamma, config_.params.lambda) {}

double LearnedTeacher::bias() const { return config_.afterstate() ? 0.0 : learner_.q().bias(); }

std::span<const double> LearnedTeacher::weights() const {
  return config_.afterstate() ? afterstate_.weights() : learner_.q().weights();
}

void LearnedTeacher::SetWeights(double bias, std::span<const double> weights) {
  if (config_.afterstate())
    afterstate_.SetWeights(weights);
  else
    learner_.q().SetWeights(bias, {weights.begin(), weights.end()});
}

bool LearnedTeacher::AllFinite() const {
  return config_.afterstate() ? afterstate_.AllFinite() : learner_.q().AllFinite();
}

void LearnedTeacher::SetTraining(bool training, double epsilon) {
  training_ = training;
  epsilon_ = training ? epsilon : 0.0;
  if (config_.afterstate()) return;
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
  afterstate_.Begin();
}

void LearnedTeacher::BuildTeachingState(const AdviceContext& c) {
  const int n = config_.state_size();
  // x: f1, f2, f3, (f4), (gap, mistake), phi_Sigma(s, a*)
  std::vector<double>& x = state_;
  std::fill(x.begin(), x.end(), 0.0);
  std::size_t k = 0;
  x[k++] = advised_last_ ? 1.0 : 0.0;
  if (config_.budget_size() > 0) {
    const double left = static_cast<double>(c.budget_left) / config_.budget;
    if (config_.budget_tiles == 0) {
      x[k++] = left;
    } else {
      // hat functions: the two knots around b / B share it by distance
      const double at = std::clamp(left, 0.0, 1.0) * config_.budget_tiles;
      const int low = std::min(static_cast<int>(at), config_.budget_tiles - 1);
      const double upper = at - low;
      x[k + static_cast<std::size_t>(low)] = 1.0 - upper;
      x[k + static_cast<std::size_t>(low) + 1] = upper;
      k += static_cast<std::size_t>(config_.budget_tiles) + 1;
    }
  }
  x[k++] = std::min(1.0, static_cast<double>(c.student_episode) / config_.horizon);
  if (config_.intention_known && config_.intention_one_hot) {
    if (c.intended) x[k + static_cast<std::size_t>(c.acting.action(*c.intended))] = 1.0;
    k += kMaxActions;
  } else if (config_.intention_known) {
    x[k++] = c.intended && *c.intended != c.values.best ? 1.0 : 0.0;
  }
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
}

void LearnedTeacher::BuildTeachingObservation() {
  const int n = config_.state_size();
  const int block = n + 1;
  teaching_obs_.Reset(2, 2 * block);
  const std::vector<double>& x = state_;
  const bool shared = config_.value_form == TeachingValueForm::kShared;
  for (int a = 0; a < 2; ++a) {
    teaching_obs_.set_action(a, a);
    auto row = teaching_obs_.mutable_features(a);
    std::fill(row.begin(), row.end(), 0.0);
    // separate values: each action its own block; shared value: block 0 for both, and
    // block 1 (the advantage of advising) for the advise action too
    for (int b = shared ? 0 : a; b <= a; ++b) {
      for (int i = 0; i < n; ++i)
        row[static_cast<std::size_t>(b * block + i)] = x[static_cast<std::size_t>(i)];
      row[static_cast<std::size_t>(b * block + n)] = 1.0;  // the block's own bias
    }
  }
}

double LearnedTeacher::AdviceReward(const AdviceContext& c) const {
  if (config_.kind == TeacherKind::kZimmer) return 0.0;
  // Q-Teaching: how much better the advised action is than the baseline action
  int baseline = c.values.worst;
  if (config_.kind == TeacherKind::kQTeachOn) baseline = c.intended.value_or(c.values.worst);
  return c.values.q[static_cast<std::size_t>(c.values.best)] -
         c.values.q[static_cast<std::size_t>(baseline)];
}

// Q_T(advise) = r_T + gamma W(b - 1, x), Q_T(no-advise) = gamma W(b, x); epsilon-greedy while
// training, and the previous afterstate learns from this state's greedy value.
bool LearnedTeacher::ShouldAdviseAfterstate(const AdviceContext& c, Rng& rng) {
  const double gamma = config_.params.gamma;
  const int b = c.budget_left;
  const double advise_value = AdviceReward(c) + gamma * afterstate_.Value(b - 1, state_);
  const double wait_value = gamma * afterstate_.Value(b, state_);
  const bool greedy = advise_value > wait_value;  // ties: keep the budget
  bool advise = greedy;
  if (training_ && epsilon_ > 0 && rng.Uniform() < epsilon_) advise = rng.Below(2) == 1;
  if (training_)
    afterstate_.Learn(std::max(advise_value, wait_value), advise ? b - 1 : b, state_,
                      advise != greedy);
  started_ = true;
  advised_last_ = advise;
  return advise;
}

bool LearnedTeacher::ShouldAdvise(const AdviceContext& c, Rng& rng) {
  if (ended_) return false;
  BuildTeachingState(c);
  if (config_.afterstate()) return ShouldAdviseAfterstate(c, rng);
  BuildTeachingObservation();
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
  if (advise) pending_reward_ = AdviceReward(c);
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
  if (config_.afterstate()) {
    if (started_ && !ended_ && training_) afterstate_.LearnTerminal();
  } else if (started_ && !ended_) {
    Rng unused(0);  // a terminal step draws nothing
    learner_.AfterStep(pending_reward_, nullptr, unused);
  }
  ended_ = true;
}

}  // namespace ltt
