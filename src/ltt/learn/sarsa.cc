#include "ltt/learn/sarsa.h"

#include "ltt/learn/learner_entry.h"

namespace ltt {

void Sarsa::StartEpisode(const Observation& first, bool test, Rng& rng) {
  pending_ = false;
  delta1_ = 0.0;
  Learner::StartEpisode(first, test, rng);
}

void Sarsa::AfterStep(double reward, const Observation* next, Rng& rng) {
  const double alpha = params_.alpha, gamma = params_.gamma, lambda = params_.lambda;
  const double q_sa = q_values_[static_cast<std::size_t>(executed_)];
  // complete the previous transition, bootstrapping on the action executed here
  // then decay traces (one pass for both), and accumulate this state's executed features
  if (pending_)
    q_.UpdateThenDecay(alpha * (delta1_ + gamma * q_sa), gamma * lambda);
  else
    q_.DecayTraces(gamma * lambda);
  q_.AddTraces(current_.row(executed_));
  // td error so far; its bootstrap comes with the next executed action
  delta1_ = reward - q_sa;
  if (next != nullptr) Evaluate(*next, rng);
  if (test_) return;
  if (next == nullptr)
    q_.Update(alpha * delta1_);  // terminal: no bootstrap
  else
    pending_ = true;
}

LearnerEntry SarsaEntry() {
  return LinearLearnerEntry<Sarsa>("sarsa", "Sarsa(lambda), linear, accumulating traces", 0.9);
}

}  // namespace ltt
