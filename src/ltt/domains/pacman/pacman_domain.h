// Ms. Pac-Man (maze A, the standard ghosts) as a registered domain: its views are the
// paper's two feature sets, "depth" (the low-asymptote student's 16) and "custom" (the
// high-asymptote student's 7), and its one parameter the rule set.
#pragma once

#include "ltt/domains/pacman/engine/rules.h"
#include "ltt/learn/domain.h"

namespace ltt {

class PacmanDomain final : public Domain {
 public:
  explicit PacmanDomain(const Rules& rules = Rules::Paper());
  std::string name() const override { return "pacman"; }
  const std::vector<ViewInfo>& views() const override { return views_; }
  std::string default_view() const override { return "custom"; }
  int episode_limit() const override { return rules_.level_limit; }
  // the paper's low-asymptote student
  std::string default_student() const override { return "sarsa:depth"; }
  // the paper's acting policies, whatever the algorithm: alpha 0.001, epsilon 0.05,
  // gamma 0.999, no traces (docs/experiments.md)
  LearnerParams ActingParams(const std::string& algorithm) const override;
  // the reference's plain policy files: their weight count names the feature set (7 custom,
  // 16 depth)
  std::string PlainFileView(std::size_t weights) const override;
  // the rule set changes no feature set
  bool views_fixed() const override { return true; }
  std::unique_ptr<Environment> MakeEnvironment(
      const std::vector<std::string>& views) const override;
  // The reward of our Zimmer stand-in on Pac-Man: the student's score per step / 100, and
  // at an episode end its gain over the mean of the previous ten episodes / 100 (never
  // negative).
  double ZimmerStepReward(double student_reward) const override { return student_reward / 100; }
  double ZimmerEpisodeReward(double score, const double* recent_mean) const override;

  const Rules& rules() const { return rules_; }

 private:
  Rules rules_;
  std::vector<ViewInfo> views_;
};

}  // namespace ltt
