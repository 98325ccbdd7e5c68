// Sarsa(lambda) with the reference's delayed update: a transition is
// learned one step late, once the next executed action is known, so that an advised move
// is what Sarsa bootstraps on. Accumulating traces; defaults alpha 0.001, epsilon 0.05,
// gamma 0.999, lambda 0.9. Sutton & Barto (1998) §7.5.
#pragma once

#include "ltt/learn/learner.h"

namespace ltt {

class Sarsa final : public Learner {
 public:
  Sarsa(int num_features, LearnerParams params, ValueForm form = {})
      : Learner(num_features, params, form) {}
  std::string_view algorithm() const override { return "sarsa"; }
  void StartEpisode(const Observation& first, bool test, Rng& rng) override;
  void AfterStep(double reward, const Observation* next, Rng& rng) override;

 private:
  bool pending_ = false;  // a transition waits for its bootstrap action
  double delta1_ = 0.0;   // r - Q(s_prev, a_prev) of that transition
};

}  // namespace ltt
