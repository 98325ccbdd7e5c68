// Q-Teaching (Fachantidis, Taylor & Vlahavas, Algorithm 1): a teacher that learns when to
// advise from the acting policy's own values. The algorithm's lines, and where they are:
//
//   3-4    a teaching episode is one student's training (teaching_run.h: TrainTeacher)
//   6      a* = argmax_a Q_Sigma(s, a)                        (the advised student)
//   7-11   a^ = argmin_a Q_Sigma(s, a) (off-student), or the action the student announced
//          (on-student)                                        (AdviceReward)
//   12     a_T from the teaching state s_T (teaching_state.h), epsilon-greedy while
//          training                                            (ShouldAdvise)
//   13-17  on advice the student executes a*                  (advised_student.h)
//   19     Q_Sigma stays frozen unless update_acting is set   (acting_policy.h)
//   20-24  r_T = Q_Sigma(s, a*) - Q_Sigma(s, a^) on advice, 0 otherwise
//   25     Q_T(s, a_T) += alpha [r_T + gamma max_a' Q_T(s', a') - Q_T(s, a_T)]: the
//          afterstate value (afterstate_value.h, the default) or a linear action value
//          (linear_teaching_value.h, the paper's reading), per config.value_form
//   27     the episode ends when the budget runs out or at the student's horizon episode H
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

 private:
  // r_T of advising now: Q_Sigma(a*) - Q_Sigma(a^)
  double AdviceReward(const AdviceContext& c) const;
  bool DecideAfterstate(const AdviceContext& c, Rng& rng);

  std::vector<double> state_;  // x, sized once to state_size()
  AfterstateValue afterstate_;
  bool training_ = false;
  double epsilon_ = 0.0;
  bool started_ = false, ended_ = false;
  bool advised_last_ = false;
};

}  // namespace ltt
