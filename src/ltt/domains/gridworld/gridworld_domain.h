// The paper's 10 x 10 gridworld (its constrained-exploitation example; docs/gridworld.md) as
// a registered domain: views "table" (one-hot cell x action, a Q-table) and "coords"
// (dense), tabular Sarsa(lambda) students, one parameter, the slip probability.
#pragma once

#include "ltt/learn/domain.h"

namespace ltt {

class GridworldDomain final : public Domain {
 public:
  explicit GridworldDomain(double slip);
  std::string name() const override { return "gridworld"; }
  const std::vector<ViewInfo>& views() const override { return views_; }
  std::string default_view() const override { return "table"; }
  int episode_limit() const override;
  std::unique_ptr<Environment> MakeEnvironment(
      const std::vector<std::string>& views) const override;
  LearnerParams StudentParams(const std::string& algorithm) const override;
  ValueForm StudentValueForm(const std::string& view) const override;
  // Zimmer's teacher here: the student's own rewards (-1 a step, +100 at the goal, -100 at
  // the damaging cell) are its progress; an episode's end adds nothing more.
  double ZimmerStepReward(double student_reward) const override { return student_reward; }
  double ZimmerEpisodeReward(double /*score*/, const double* /*recent*/) const override {
    return 0.0;
  }

 private:
  double slip_;
  std::vector<ViewInfo> views_;
};

}  // namespace ltt
