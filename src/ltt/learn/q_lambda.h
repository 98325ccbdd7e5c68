// Watkins's Q(lambda) (the reference "Q" learner): traces are cut whenever the executed action
// was not the greedy one (exploration or advice). Accumulating traces; defaults alpha
// 0.001, epsilon 0.05, gamma 0.999, lambda 0.7; lambda 0 is one-step Q-learning.
// Sutton & Barto (1998) §7.6.
#pragma once

#include "ltt/learn/learner.h"

namespace ltt {

class QLambda final : public Learner {
 public:
  QLambda(int num_features, LearnerParams params, ValueForm form = {})
      : Learner(num_features, params, form) {}
  std::string_view algorithm() const override { return "q"; }
  void AfterStep(double reward, const Observation* next, Rng& rng) override;
};

}  // namespace ltt
