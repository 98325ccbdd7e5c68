// The teacher's acting policy Q_Sigma: what to advise. A frozen linear Q-function over its
// own feature view; advice is its greedy action (first maximum). It also gives the
// importance gap max_a Q - min_a Q used by the heuristics (the paper's state importance).
// Optional: one-step Q-learning updates of Q_Sigma during teaching (off by default: every
// method shares one frozen acting policy).
#pragma once

#include <array>

#include "ltt/learn/linear_q.h"
#include "ltt/learn/observation.h"

namespace ltt {

struct ActingValues {
  int num_actions = 0;
  std::array<double, kMaxActions> q{};
  int best = 0;    // first maximum
  int worst = 0;   // first minimum
  double gap = 0;  // q[best] - q[worst]
};

class ActingPolicy {
 public:
  ActingPolicy(LinearQ q, int view, double gamma = 0.999)
      : q_(std::move(q)), view_(view), gamma_(gamma) {}

  int view() const { return view_; }
  const LinearQ& q() const { return q_; }
  ActingValues Evaluate(const Observation& obs) const;

  // Off by default: a one-step Q-learning update of Q_Sigma on an observed transition.
  void set_learning(bool on, double alpha = 0.001) {
    learning_ = on;
    alpha_ = alpha;
  }
  bool learning() const { return learning_; }
  void Learn(const Observation& obs, int action, double reward, const Observation* next);

 private:
  LinearQ q_;
  int view_;
  double gamma_;
  bool learning_ = false;
  double alpha_ = 0.001;
};

}  // namespace ltt
