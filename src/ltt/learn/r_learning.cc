#include "ltt/learn/r_learning.h"

#include "ltt/learn/learner_entry.h"

namespace ltt {

void RLearning::AfterStep(double reward, const Observation* next, Rng& rng) {
  const bool greedy_step = executed_ == best_;
  const double q_sa = q_values_[static_cast<std::size_t>(executed_)];
  const double q_max = q_values_[static_cast<std::size_t>(best_)];
  // traces as in Watkins's Q(lambda), without discounting
  if (!greedy_step)
    q_.ClearTraces();
  else
    q_.DecayTraces(params_.lambda);
  q_.AddTraces(current_.row(executed_));
  // relative td error; no bootstrap at game over
  double next_max = 0.0;
  if (next != nullptr) {
    Evaluate(*next, rng);
    next_max = q_values_[static_cast<std::size_t>(best_)];
  }
  const double delta = reward - rho_ + next_max - q_sa;
  if (test_) return;
  q_.Update(params_.alpha * delta);
  // average reward, adapted only on non-exploratory steps unless configured otherwise, and
  // never on the transition into game over: its bootstrap of 0 is an artefact of the
  // episodic task and would drag rho towards -Q once per game
  if (next != nullptr && (greedy_step || !params_.rho_on_greedy_only))
    rho_ += params_.beta * (reward - rho_ + next_max - q_max);
}

double RLearning::TdError(double reward, double q_sa, double next_max, bool terminal) const {
  return reward - rho_ + (terminal ? 0.0 : next_max) - q_sa;
}

LearnerEntry RLearningEntry() {
  return LinearLearnerEntry<RLearning>(
      "r", "R-learning: average-reward, rho adapted after greedy moves", 0.0);
}

}  // namespace ltt
