#include "ltt/teach/linear_teaching_value.h"

#include <algorithm>

namespace ltt {

LinearTeachingValue::LinearTeachingValue(const LearnedTeacherConfig& config)
    : state_size_(config.state_size()),
      shared_(config.value_form == TeachingValueForm::kShared),
      learner_(2 * (config.state_size() + 1), config.params) {}

void LinearTeachingValue::SetTraining(bool training, double epsilon) {
  training_ = training;
  LearnerParams p = learner_.params();
  p.epsilon = training ? epsilon : 0.0;
  // the learner keeps its weights; only the exploration rate changes
  QLambda fresh(learner_.q().size(), p);
  const auto weights = learner_.q().weights();
  fresh.q().SetWeights(learner_.q().bias(), {weights.begin(), weights.end()});
  learner_ = std::move(fresh);
}

bool LinearTeachingValue::Decide(std::span<const double> x, double reward, Rng& rng) {
  const int n = state_size_;
  const int block = n + 1;
  obs_.Reset(2, 2 * block);
  for (int a = 0; a < 2; ++a) {
    obs_.set_action(a, a);
    auto row = obs_.mutable_features(a);
    std::fill(row.begin(), row.end(), 0.0);
    // separate values: each action its own block; shared value: block 0 for both, and
    // block 1 (the advantage of advising) for the advise action too
    for (int b = shared_ ? 0 : a; b <= a; ++b) {
      const int first = b * block;
      for (int i = 0; i < n; ++i) {
        const int feature = first + i;
        row[static_cast<std::size_t>(feature)] = x[static_cast<std::size_t>(i)];
      }
      const int bias = first + n;
      row[static_cast<std::size_t>(bias)] = 1.0;  // the block's own bias
    }
  }
  if (!started_) {
    learner_.StartEpisode(obs_, /*test=*/!training_, rng);
    started_ = true;
  } else {
    learner_.AfterStep(reward, &obs_, rng);
  }
  return learner_.executed() == 1;
}

void LinearTeachingValue::End(double reward) {
  if (!started_) return;
  Rng unused(0);  // a terminal step draws nothing
  learner_.AfterStep(reward, nullptr, unused);
  started_ = false;
}

}  // namespace ltt
