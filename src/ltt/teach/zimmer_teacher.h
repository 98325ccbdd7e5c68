// Zimmer, Viappiani & Weng's teacher (2014, "Teacher-student framework: a reinforcement
// learning approach"): a teacher rewarded with the student's progress, not with the acting
// policy's values. Its teaching time step is the student's step, through the whole session
// (their 100 student episodes), also after the budget is spent, when "no advice" is the one
// action left. Reward: the domain's measure of progress (Domain::ZimmerStepReward and
// ZimmerEpisodeReward; on Mountain Car theirs: -1 a student step and 500 - 0.9 * steps,
// within [50, 500], at the goal; on Pac-Man our stand-in: the step reward / 100, plus at each
// episode end max(0, (G_e - mean of the previous 10 episodes' scores) / 100)).
//
// Two forms (config.value_form):
//   tiled (the default; theirs, from smile's Teacher.hpp, FeaturesImpl.hpp and
//     SarsaGradient.hpp): the tile-coded state of zimmer_state_tiles.h, Sarsa(lambda) with
//     replacing traces (sparse_sarsa.h), Q from 0, alpha 0.02 shared by 8 tilings, lambda
//     0.999, gamma 0.999, a constant epsilon 0.0001; each student step after the budget is
//     spent is a discounted teaching step of its own.
//   separate | shared: the paper's adaptation, linear in the teaching state of
//     teaching_state.h, Watkins Q(lambda), the rewards after the budget ran out summed into
//     one transition that ends the session.
#pragma once

#include <array>
#include <vector>

#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/linear_teaching_value.h"
#include "ltt/teach/sparse_sarsa.h"
#include "ltt/teach/zimmer_state_tiles.h"

namespace ltt {

class ZimmerTeacher final : public LearnedTeacher {
 public:
  explicit ZimmerTeacher(const LearnedTeacherConfig& config);

  // its reward is the student's progress, so it sees the episodes after the budget too
  bool observes_whole_run() const override { return true; }
  // the tiled form takes a teaching step at every student decision while it learns
  bool observes_decisions_after_budget() const override { return config_.tiled() && training_; }

  void SetTraining(bool training, double epsilon) override;
  void BeginSession() override;
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;
  void ObserveDecision(const AdviceContext& context) override;
  void AfterStudentStep(double reward, bool episode_end) override;
  void EndStudentEpisode(double score) override;
  void EndSession() override;

 private:
  bool DecideTiled(const AdviceContext& c, bool may_advise, Rng* rng);
  void AddReward(double r) {
    pending_reward_ += r;
    session_return_ += r;
  }

  bool training_ = false;
  double epsilon_ = 0.0;
  bool started_ = false, ended_ = false;
  bool advised_last_ = false;
  // the linear forms
  std::vector<double> state_;
  // the tiled form: the active features of each teaching action, written in place
  ZimmerStateTiles tiles_;
  SparseSarsa sarsa_;
  std::array<std::vector<ActiveFeature>, 2> active_;
  int active_count_[2] = {0, 0};
  int episode_ = -1, advice_this_episode_ = 0;
  // the session's last kRecent episode scores, a ring (no allocation per episode)
  static constexpr int kRecent = 10;
  std::array<double, kRecent> recent_scores_{};
  int recent_count_ = 0, recent_next_ = 0;  // scores held; slot the next one goes to
};

}  // namespace ltt
