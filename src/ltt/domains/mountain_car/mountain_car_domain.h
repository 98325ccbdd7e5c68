// Mountain Car as Zimmer, Viappiani & Weng (2014) ran it, as a registered domain: one view,
// "tiles" (their seeded tile coding crossed with the action), students that start from
// their Sarsa(lambda) settings, and their teacher reward: -1 for each student step and, when
// the student reaches the goal, a bonus of 500 - 0.9 * steps kept within [50, 500].
#pragma once

#include "ltt/domains/mountain_car/mountain_car_environment.h"
#include "ltt/learn/domain.h"

namespace ltt {

class MountainCarDomain final : public Domain {
 public:
  explicit MountainCarDomain(MountainCarTiling tiling = {});
  std::string name() const override { return "mountain-car"; }
  const std::vector<ViewInfo>& views() const override { return views_; }
  std::string default_view() const override { return "tiles"; }
  int episode_limit() const override;
  std::unique_ptr<Environment> MakeEnvironment(
      const std::vector<std::string>& views) const override;
  LearnerParams StudentParams(const std::string& algorithm) const override;
  ValueForm StudentValueForm(const std::string& view) const override;
  double ZimmerStepReward(double student_reward) const override { return student_reward; }
  double ZimmerEpisodeReward(double score, const double* recent_mean) const override;

  const MountainCarTiling& tiling() const { return tiling_; }

 private:
  MountainCarTiling tiling_;
  std::vector<ViewInfo> views_;
};

}  // namespace ltt
