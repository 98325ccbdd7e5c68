// Expected Sarsa(0) (van Seijen, van Hasselt, Whiteson & Wiering 2009), linear: the target
// averages the next state's Q-values under the learner's own epsilon-greedy policy instead
// of using the one action taken next,
//   delta = r + gamma * ((1 - eps) max_a Q(s', a) + eps * mean_a Q(s', a)) - Q(s, a),
// so it needs no delayed update: a step is learned as soon as its reward is known. What is
// learned is always the executed action, which is the advised one when a teacher overrode
// the learner's choice. One-step: lambda is not used.
#pragma once

#include <string_view>

#include "ltt/learn/learner.h"
#include "ltt/registry/registry.h"

namespace ltt::examples {

class ExpectedSarsa final : public Learner {
 public:
  ExpectedSarsa(int num_features, LearnerParams params, ValueForm form = {})
      : Learner(num_features, params, form) {}
  std::string_view algorithm() const override { return "expected-sarsa"; }
  void AfterStep(double reward, const Observation* next, Rng& rng) override;

 private:
  // The expected value of the cached Q-values under the epsilon-greedy policy.
  double ExpectedValue() const;
};

// The registry's entry: algorithm name "expected-sarsa".
LearnerEntry ExpectedSarsaEntry();

}  // namespace ltt::examples
