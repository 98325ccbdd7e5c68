#include "expected_sarsa.h"

#include <memory>

namespace ltt::examples {

double ExpectedSarsa::ExpectedValue() const {
  // Learner::Evaluate explores uniformly over all actions (the greedy one included) with
  // probability epsilon, so the greedy action's weight is 1 - eps plus its uniform share
  double sum = 0.0;
  for (double q : cached_qs()) sum += q;
  const double mean = sum / static_cast<double>(current_.num_actions());
  const double eps = params_.epsilon;
  return (1.0 - eps) * q_values_[static_cast<std::size_t>(best_)] + eps * mean;
}

void ExpectedSarsa::AfterStep(double reward, const Observation* next, Rng& rng) {
  // the trace holds just the executed action's row: a one-step update of w along it
  q_.ClearTraces();
  q_.AddTraces(current_.row(executed_));
  double delta = reward - q_values_[static_cast<std::size_t>(executed_)];
  if (next != nullptr) {
    // evaluating the next state also picks its intended action (the run needs that even in
    // test mode), and the target reads the Q-values cached there
    Evaluate(*next, rng);
    delta += params_.gamma * ExpectedValue();
  }
  if (!test_) q_.Update(params_.alpha * delta);
}

LearnerEntry ExpectedSarsaEntry() {
  return {"expected-sarsa",
          "Expected Sarsa(0), linear: the target averages the epsilon-greedy policy",
          [](int num_features, const LearnerParams& params, ValueForm form) {
            return std::make_unique<ExpectedSarsa>(num_features, params, form);
          }};
}

}  // namespace ltt::examples
