// Linear learners over action-specific features. A learner sees
// observations and rewards, never the game.
//
// The protocol mirrors the reference code, whose update is delayed by one step so that
// advice can replace the move a learner chose:
//   StartEpisode(first observation)      evaluates it and picks the intended action
//   chosen() / greedy()                  the intended (epsilon-greedy) and greedy indices
//   Override(i)                          advice: the executed action becomes i
//   AfterStep(reward, next or nullptr)   learns from the executed action, evaluates next
// Q-values are cached at evaluation and never recomputed after a weight change.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "ltt/core/rng.h"
#include "ltt/learn/linear_q.h"
#include "ltt/learn/observation.h"

namespace ltt {

// Hyper-parameters of every learner; each algorithm reads the ones it uses.
struct LearnerParams {
  double alpha = 0.001;            // step size of the values
  double epsilon = 0.05;           // exploration probability while training
  double gamma = 0.999;            // discount (Sarsa, Q); unused by R-learning
  double lambda = 0.9;             // trace decay (0.9 for Sarsa, 0.7 for Q in the reference)
  double beta = 0.0001;            // step size of the average reward (R-learning)
  bool rho_on_greedy_only = true;  // R-learning adapts rho only after greedy actions

  // The parameters a registered algorithm starts from (the reference code's for "sarsa",
  // "q" and "r"); throws naming the known algorithms for any other name.
  static LearnerParams Defaults(const std::string& algorithm);
  // Throws ltt::Error naming the first parameter out of range.
  void Validate() const;
};

class Learner {
 public:
  Learner(int num_features, LearnerParams params, ValueForm form = {})
      : q_(num_features, form), params_(params) {}
  virtual ~Learner() = default;

  virtual std::string_view algorithm() const = 0;  // "sarsa", "q" or "r"

  // Begins an episode. In test mode the learner is greedy and never learns.
  virtual void StartEpisode(const Observation& first, bool test, Rng& rng);
  // Completes the step taken with executed(); `next` is nullptr when the episode ended.
  virtual void AfterStep(double reward, const Observation* next, Rng& rng) = 0;

  int chosen() const { return chosen_; }      // the learner's own (intended) choice
  int greedy() const { return best_; }        // first maximum of the cached Q-values
  int executed() const { return executed_; }  // chosen, unless overridden
  void Override(int index) {
    LTT_DCHECK(index >= 0 && index < current_.num_actions());
    executed_ = index;
  }
  double cached_q(int index) const { return q_values_[static_cast<std::size_t>(index)]; }
  // The cached Q-values of the current state's legal actions, in observation order.
  std::span<const double> cached_qs() const {
    return {q_values_.data(), static_cast<std::size_t>(current_.num_actions())};
  }
  const Observation& current() const { return current_; }
  bool test_mode() const { return test_; }

  // The one-step TD error of a greedy evaluation step, r + gamma max Q(s', .) - Q(s, a) (0 for
  // the next value at an episode end): evaluate's mean |TD-error %|, for model selection.
  virtual double TdError(double reward, double q_sa, double next_max, bool terminal) const;

  LinearQ& q() { return q_; }
  const LinearQ& q() const { return q_; }
  const LearnerParams& params() const { return params_; }
  // The average-reward estimate (R-learning; 0 for the others).
  virtual double rho() const { return 0.0; }
  virtual void set_rho(double /*rho*/) {}

 protected:
  // Copies the observation, caches its Q-values, and picks best and chosen (evaluate()).
  void Evaluate(const Observation& obs, Rng& rng);

  LinearQ q_;
  LearnerParams params_;
  Observation current_;
  std::array<double, kMaxActions> q_values_{};
  int best_ = 0, chosen_ = 0, executed_ = 0;
  bool test_ = false;
};

}  // namespace ltt
