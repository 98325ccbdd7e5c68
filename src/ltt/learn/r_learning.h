// R-learning, average-reward control (Schwartz 1993; Sutton & Barto 1998 §6.7), with the
// linear action-specific representation. Not in the reference code (docs/decisions.md,
// "Learners").
//   delta = r - rho + max_a' Q(s', a') - Q(s, a)        (bootstrap 0 at game over)
//   w    += alpha * delta * e                           (e = f(s, a) when lambda = 0)
//   rho  += beta * (r - rho + max_a' Q(s', a') - max_a Q(s, a))   after greedy actions
// rho persists across episodes and is not adapted on the transition into game over. Defaults: alpha
// 0.001, epsilon 0.05, lambda 0, beta 0.0001.
#pragma once

#include "ltt/learn/learner.h"

namespace ltt {

class RLearning final : public Learner {
 public:
  RLearning(int num_features, LearnerParams params, ValueForm form = {})
      : Learner(num_features, params, form) {}
  std::string_view algorithm() const override { return "r"; }
  void AfterStep(double reward, const Observation* next, Rng& rng) override;
  double TdError(double reward, double q_sa, double next_max, bool terminal) const override;
  double rho() const override { return rho_; }
  void set_rho(double rho) override { rho_ = rho; }

 private:
  double rho_ = 0.0;
};

}  // namespace ltt
