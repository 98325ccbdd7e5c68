// A student wrapped by a teacher: the Agent that teaching runs drive.
// Its AdvisingSession asks the teacher and spends the budget; at each decision the teacher
// sees, this shows it the state under the acting policy's features (computed only then), the
// acting values and, only when the student announces it, the intended action. Advice is the
// acting policy's greedy action, always legal and always executed; it replaces the student's
// move, so Sarsa bootstraps on it and Q(lambda) cuts its traces. Test episodes are never
// advised.
#pragma once

#include <optional>
#include <vector>

#include "ltt/learn/agent.h"
#include "ltt/teach/advising_session.h"

namespace ltt {

class AdvisedStudent final : public Agent {
 public:
  // Throws ltt::Error when the teacher needs the intention and it is not announced.
  AdvisedStudent(Learner& student, int student_view, ActingPolicy& acting, Teacher& teacher,
                 Budget& budget, bool intention_known);

  // The index of the training episode about to start (for the teacher's context).
  void set_episode(int episode) { episode_ = episode; }
  // Stop consulting the teacher from now on (a teacher-training session ended).
  void StopTeaching();
  // When set, the acting policy's gap at every training decision is appended to `gaps`,
  // also once the budget is spent (the teacher is then not consulted; `ltt gaps`).
  void set_gap_record(std::vector<double>* gaps) { gaps_ = gaps; }

  void StartEpisode(Environment& env, bool test, Rng& rng) override;
  int Act(Environment& env, Rng& rng) override;
  void AfterStep(Environment& env, double reward, Rng& rng) override;
  void EndEpisode(Environment& env, bool test) override;

  int advice_this_episode() const { return session_.advice_this_episode(); }
  // The 0-based training episode in which the last piece of advice was spent, if it was.
  std::optional<int> budget_finish_episode() const { return session_.budget_finish_episode(); }
  const Budget& budget() const { return session_.budget(); }

 private:
  Learner& student_;
  int view_;
  ActingPolicy& acting_;
  AdvisingSession session_;
  Observation obs_, acting_obs_;
  int episode_ = 0;
  bool test_ = false;
  // the last consulted transition, for the optional Q_Sigma updates
  bool acting_pending_ = false;
  int acting_action_ = 0;
  double acting_reward_ = 0.0;
  Observation acting_prev_;
  std::optional<int> finish_episode_;
  std::vector<double>* gaps_ = nullptr;
};

}  // namespace ltt
