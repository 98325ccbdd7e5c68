#include "ltt/learn/q_lambda.h"

#include "ltt/learn/learner_entry.h"

namespace ltt {

void QLambda::AfterStep(double reward, const Observation* next, Rng& rng) {
  const double gamma = params_.gamma;
  // cut traces after a non-greedy action (by index), else decay them
  if (executed_ != best_)
    q_.ClearTraces();
  else
    q_.DecayTraces(gamma * params_.lambda);
  q_.AddTraces(current_.row(executed_));
  // td error, bootstrapping on the next state's maximum (cached before this update)
  double delta = reward - q_values_[static_cast<std::size_t>(executed_)];
  if (next != nullptr) {
    Evaluate(*next, rng);
    delta += gamma * q_values_[static_cast<std::size_t>(best_)];
  }
  if (!test_) q_.Update(params_.alpha * delta);
}

LearnerEntry QLambdaEntry() {
  return LinearLearnerEntry<QLambda>(
      "q", "Watkins Q(lambda), linear: traces cut after exploratory moves", 0.7);
}

}  // namespace ltt
