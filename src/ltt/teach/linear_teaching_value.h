// Q_T linear in the teaching state x (teaching_state.h), learned by Watkins's Q(lambda)
// (q_lambda.h) over the two teaching actions {0 no-advise, 1 advise}:
//
//   separate: Q_T(x, a) = w_a . [x, 1]                 one independent block per action
//   shared:   Q_T(x, 0) = v . [x, 1],
//             Q_T(x, 1) = v . [x, 1] + u . [x, 1]       a shared value and the advantage of
//                                                      advising, learned directly
//
// A decision completes the previous teaching transition with the reward it earned and
// chooses the next action epsilon-greedily (training) or greedily (frozen).
#pragma once

#include <span>

#include "ltt/core/rng.h"
#include "ltt/learn/observation.h"
#include "ltt/learn/q_lambda.h"
#include "ltt/teach/teaching_config.h"

namespace ltt {

class LinearTeachingValue {
 public:
  explicit LinearTeachingValue(const LearnedTeacherConfig& config);

  QLambda& learner() { return learner_; }
  const QLambda& learner() const { return learner_; }
  void SetTraining(bool training, double epsilon);
  void Begin() { started_ = false; }
  bool started() const { return started_; }

  // The teaching action (true: advise) for x, after completing the previous transition
  // with `reward` (none at the session's first decision).
  bool Decide(std::span<const double> x, double reward, Rng& rng);
  // The session ended: the last transition is terminal.
  void End(double reward);

 private:
  int state_size_;
  bool shared_;
  bool training_ = false;
  bool started_ = false;
  QLambda learner_;
  Observation obs_;
};

}  // namespace ltt
