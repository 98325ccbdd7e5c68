// Q-Teaching (Fachantidis, Taylor & Vlahavas, Algorithm 1): a teacher that learns when to
// advise from the acting policy's own values. At each decision of the student's training,
// while budget is left:
//
//   observe the teaching state s_T (teaching_state.h)                     (lines 5-6)
//   a_T = argmax_a Q_T(s_T, a), epsilon-greedy while training             (line 7)
//   if a_T = advise: the student executes a* = argmax Q_Sigma(s, .)       (lines 8-10)
//   r_T = Q_Sigma(s, a*) - Q_Sigma(s, a^) on advice, 0 otherwise          (line 11)
//         a^ = argmin Q_Sigma (off-student) or the announced intention (on-student)
//   update Q_T with (s_T, a_T, r_T, s_T')                                 (line 12)
//
// A session is one student's training; the teacher's episode ends when the budget runs out
// or at the horizon H. Q_T is the afterstate value (afterstate_value.h, the default) or a
// linear action value (linear_teaching_value.h, the paper's reading), per
// config.value_form.
#pragma once

#include <vector>

#include "ltt/teach/afterstate_value.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/linear_teaching_value.h"

namespace ltt {

class QTeaching final : public LearnedTeacher {
 public:
  explicit QTeaching(const LearnedTeacherConfig& config);

  void SetTraining(bool training, double epsilon) override;
  void BeginSession() override;
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;
  void EndSession() override;

  double bias() const override;
  std::span<const double> weights() const override;
  void SetWeights(double bias, std::span<const double> weights) override;
  bool AllFinite() const override;
  QLambda& q_learner() override;

 private:
  // r_T of advising now: Q_Sigma(a*) - Q_Sigma(a^)
  double AdviceReward(const AdviceContext& c) const;
  bool DecideAfterstate(const AdviceContext& c, Rng& rng);

  std::vector<double> state_;  // x, sized once to state_size()
  LinearTeachingValue linear_;
  AfterstateValue afterstate_;
  bool training_ = false;
  double epsilon_ = 0.0;
  bool started_ = false, ended_ = false;
  bool advised_last_ = false;
};

}  // namespace ltt
